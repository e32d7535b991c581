// Source loading: embedded sources, the $BTFCUT_OPENCL_DIR override, #include inlining (relative
// lookup, each file once, #line bookkeeping) and the errors for missing or disallowed includes.
#include "btfcut/opencl/source_loader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "btfcut/errors.h"

namespace btf::opencl {
namespace {

SourceReader MapReader(const std::map<std::string, std::string>& files) {
  return [files](const std::string& path) -> std::optional<std::string> {
    const auto found = files.find(path);
    if (found == files.end()) return std::nullopt;
    return found->second;
  };
}

TEST(SourceLoader, InlinesIncludesOnceWithLineDirectives) {
  const std::map<std::string, std::string> files{
      {"k/main.cl", "// main\n#include \"inc/b.h\"\n#include \"c.h\"\nkernel body\n"},
      {"k/inc/b.h", "b first\n  #  include \"c.h\"\nb last"},  // relative to k/inc/ first, then root
      {"c.h", "c body\n"},
  };
  const std::string text = ResolveIncludes("k/main.cl", MapReader(files));
  const std::string expected =
      "#line 1 \"k/main.cl\"\n"
      "// main\n"
      "#line 1 \"k/inc/b.h\"\n"
      "b first\n"
      "#line 1 \"c.h\"\n"
      "c body\n"
      "#line 3 \"k/inc/b.h\"\n"
      "b last\n"
      "#line 3 \"k/main.cl\"\n"
      "// #include \"c.h\" (already inlined above)\n"
      "kernel body\n";
  EXPECT_EQ(text, expected);
}

TEST(SourceLoader, PrefersTheIncludingFilesFolder) {
  const std::map<std::string, std::string> files{
      {"a/main.cl", "#include \"x.h\"\n#include \"../shared.h\"\n"},
      {"a/x.h", "local x\n"},
      {"x.h", "root x\n"},
      {"shared.h", "shared\n"},
  };
  const std::string text = ResolveIncludes("a/main.cl", MapReader(files));
  EXPECT_NE(text.find("local x"), std::string::npos);
  EXPECT_EQ(text.find("root x"), std::string::npos);
  EXPECT_NE(text.find("#line 1 \"shared.h\"\nshared\n"), std::string::npos) << text;
}

TEST(SourceLoader, BadIncludesFailWithFileAndLine) {
  const std::map<std::string, std::string> files{
      {"main.cl", "ok\n\n#include \"missing.h\"\n"},
      {"system.cl", "#include <stdio.h>\n"},
      {"escape.cl", "#include \"../../etc/passwd\"\n"},
  };
  try {
    ResolveIncludes("main.cl", MapReader(files));
    FAIL();
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("main.cl:3"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("missing.h"), std::string::npos) << error.what();
  }
  // <...> is the compiler's business (a shared header's C++ branch includes <cmath>).
  EXPECT_EQ(ResolveIncludes("system.cl", MapReader(files)), "#line 1 \"system.cl\"\n#include <stdio.h>\n");
  EXPECT_THROW(ResolveIncludes("escape.cl", MapReader(files)), DataError);
  EXPECT_THROW(ResolveIncludes("absent.cl", MapReader(files)), IoError);
}

TEST(SourceLoader, LoadsEmbeddedSourcesWithTheSharedHeaderInlined) {
  ASSERT_EQ(std::getenv(kSourceDirVariable), nullptr) << "unset $BTFCUT_OPENCL_DIR to test embedded sources";
  const std::string text = LoadSource("geometry/onion_slices_smoke.cl");
  EXPECT_EQ(text.rfind("#line 1 \"geometry/onion_slices_smoke.cl\"\n", 0), 0u);
  EXPECT_NE(text.find("#line 1 \"common/onion_slices.h\"\n"), std::string::npos);
  EXPECT_NE(text.find("BtfSphericalToOnionSlicesF"), std::string::npos);
  EXPECT_NE(text.find("__kernel void OnionSlicesSmoke"), std::string::npos);
  EXPECT_EQ(text.find("#include \"common/"), std::string::npos);
  EXPECT_NE(ReadSource("common/onion_slices.h").find("BTF_COMMON_ONION_SLICES_H"), std::string::npos);
  EXPECT_THROW(LoadSource("geometry/no_such_kernel.cl"), IoError);
}

TEST(SourceLoader, EnvironmentDirectoryOverridesEmbeddedSources) {
  const char* temp = std::getenv("BTFCUT_TEMP_DIR");
  const std::filesystem::path dir =
      std::filesystem::path(temp != nullptr ? temp : std::filesystem::temp_directory_path().string()) /
      "source_loader_test";
  std::filesystem::create_directories(dir / "geometry");
  std::ofstream(dir / "geometry/onion_slices_smoke.cl") << "#include \"local.h\"\ndisk version\n";
  std::ofstream(dir / "geometry/local.h") << "from disk\n";
  ASSERT_EQ(setenv(kSourceDirVariable, dir.c_str(), 1), 0);
  std::string text;
  try {
    text = LoadSource("geometry/onion_slices_smoke.cl");
  } catch (...) {
    unsetenv(kSourceDirVariable);
    throw;
  }
  EXPECT_THROW(LoadSource("common/onion_slices.h"), IoError);  // not in that directory: no fallback
  unsetenv(kSourceDirVariable);
  EXPECT_NE(text.find("disk version"), std::string::npos) << text;
  EXPECT_NE(text.find("#line 1 \"geometry/local.h\"\nfrom disk\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("OnionSlicesSmoke"), std::string::npos);
}

}  // namespace
}  // namespace btf::opencl
