// Tests of the predefined markers: every kind, argument numbering (ARG10 is not ARG1 + "0"),
// unknown markers and missing arguments with file:line, and Markers::FromEnvironment.
#include "config_test_files.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::ConfigFiles;
using testing::Contains;
using testing::TestMarkers;

std::string ValueOf(const std::string& value, std::vector<std::string> args = {}) {
  const Document document =
      Document::Parse(Config("  <V v=\"" + value + "\"/>\n"), "/etc/btf/m.xml", TestMarkers(std::move(args)));
  return document.Root().Child("V").Get<std::string>("v");
}

TEST(ConfigMarkers, AllKindsAreSubstituted) {
  EXPECT_EQ(ValueOf("BTFCUT_DATA_DIR/OpenCL"), "/opt/btfcut/data/OpenCL");
  EXPECT_EQ(ValueOf("BTFCUT_TEMP_DIR/Corduroy.codeBTF"), "/scratch/tmp/Corduroy.codeBTF");
  EXPECT_EQ(ValueOf("BTFCUT_WORKING_DIR"), "/home/user/work");
  EXPECT_EQ(ValueOf("BTFCUT_CONFIG_DIR/x"), "/etc/btf/x");
  EXPECT_EQ(ValueOf("BTFCUT_ARG1", {"Pulli"}), "Pulli");
  EXPECT_EQ(ValueOf("no markers here"), "no markers here");
  EXPECT_EQ(ValueOf("BTFCUT_TEMP_DIR/BTFCUT_ARG1_onionBTF/BTFCUT_ARG1.onionBTF", {"Corduroy"}),
            "/scratch/tmp/Corduroy_onionBTF/Corduroy.onionBTF");
  EXPECT_EQ(ValueOf("a-BTFCUT_ARG2-b", {"x", "y"}), "a-y-b");
}

TEST(ConfigMarkers, Argument10IsNotArgument1FollowedByZero) {
  std::vector<std::string> args;
  for (int i = 1; i <= 10; ++i) args.push_back("a" + std::to_string(i));
  EXPECT_EQ(ValueOf("BTFCUT_ARG10", args), "a10");
  EXPECT_EQ(ValueOf("BTFCUT_ARG1/BTFCUT_ARG10", args), "a1/a10");
  // With only one argument, ARG10 must be reported missing, not expand to "a10" via ARG1.
  const auto error = ConfigErrorOf([] { ValueOf("BTFCUT_ARG10", {"a1"}); });
  EXPECT_TRUE(Contains(error.message, "marker BTFCUT_ARG10 needs command-line argument 10, but only 1 was given"));
}

TEST(ConfigMarkers, ReplacementsAreNotScannedAgain) {
  EXPECT_EQ(ValueOf("BTFCUT_ARG1", {"BTFCUT_ARG2"}), "BTFCUT_ARG2");
}

TEST(ConfigMarkers, MarkersInTextAndInIncludedFiles) {
  ConfigFiles files;
  files.Write("part.xml", "<Part dir=\"BTFCUT_CONFIG_DIR\">BTFCUT_ARG2</Part>\n");
  const std::string main = files.Write("main.xml", Config("  <Part src=\"part.xml\"/>\n"));
  const Document document = Document::Load(main, TestMarkers({"one", "two"}));
  const Node part = document.Root().Child("Part");
  EXPECT_EQ(part.Text(), "two");
  // BTFCUT_CONFIG_DIR is the top-level file's folder, also inside included files.
  EXPECT_EQ(std::filesystem::path(part.Get<std::string>("dir")), std::filesystem::absolute(files.Dir()));
}

TEST(ConfigMarkers, UnknownMarkerIsAnErrorWithLocation) {
  const auto error = ConfigErrorOf([] {
    Document::Parse(Config("  <OpenCL\n    programsDir=\"BTFCUT_DATADIR/OpenCL\"/>\n"), "u.xml", TestMarkers());
  });
  EXPECT_EQ(error.file, "u.xml");
  EXPECT_EQ(error.line, 4);
  EXPECT_TRUE(Contains(error.message, "attribute 'programsDir' of <OpenCL>: unknown marker 'BTFCUT_DATADIR'"));
  EXPECT_TRUE(Contains(error.message, "known: BTFCUT_DATA_DIR"));
  // A known name that goes on is not that marker.
  EXPECT_TRUE(Contains(ConfigErrorOf([] { ValueOf("BTFCUT_TEMP_DIRECTORY"); }).message,
                       "unknown marker 'BTFCUT_TEMP_DIRECTORY'"));
  EXPECT_TRUE(Contains(ConfigErrorOf([] { ValueOf("BTFCUT_ARG"); }).message, "unknown marker 'BTFCUT_ARG'"));
  EXPECT_TRUE(Contains(ConfigErrorOf([] { ValueOf("BTFCUT_ARG1x", {"a"}); }).message, "unknown marker 'BTFCUT_ARG1x'"));
}

TEST(ConfigMarkers, MissingArgumentInTextNamesTheIncludedFile) {
  ConfigFiles files;
  const std::string part = files.Write("sub/source.xml", "<Source>\n\n  <Path>BTFCUT_ARG3</Path>\n</Source>\n");
  const std::string main = files.Write("main.xml", Config("  <Source src=\"sub/source.xml\"/>\n"));
  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers({"a", "b"})); });
  EXPECT_EQ(error.message, part +
                               ":3: text of <Path>: marker BTFCUT_ARG3 needs command-line argument 3, "
                               "but only 2 were given after the config file");
}

TEST(ConfigMarkers, ArgumentZeroAndHugeArgumentsAreRejected) {
  EXPECT_TRUE(Contains(ConfigErrorOf([] { ValueOf("BTFCUT_ARG99999999999999999999999", {"a"}); }).message,
                       "needs command-line argument 99999999999999999999999, but only 1 was given"));
  EXPECT_TRUE(Contains(ConfigErrorOf([] { ValueOf("BTFCUT_ARG0", {"a"}); }).message,
                       "arguments are numbered from BTFCUT_ARG1"));
}

// Sets an environment variable for one scope and restores it afterwards.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(ConfigMarkers, FromEnvironmentPrefersTheEnvironment) {
  const ScopedEnvironment data("BTFCUT_DATA_DIR", "/env/data");
  const ScopedEnvironment temp("BTFCUT_TEMP_DIR", "/env/temp");
  const Markers markers = Markers::FromEnvironment({"x", "y"});
  EXPECT_EQ(markers.dataDir, "/env/data");
  EXPECT_EQ(markers.tempDir, "/env/temp");
  EXPECT_EQ(markers.workingDir, std::filesystem::current_path().string());
  EXPECT_EQ(markers.args, (std::vector<std::string>{"x", "y"}));
}

TEST(ConfigMarkers, FromEnvironmentFallsBack) {
  const ScopedEnvironment data("BTFCUT_DATA_DIR", nullptr);
  const ScopedEnvironment temp("BTFCUT_TEMP_DIR", nullptr);
  {
    const ScopedEnvironment tmpdir("TMPDIR", "/var/scratch");
    const Markers markers = Markers::FromEnvironment({});
    EXPECT_EQ(markers.tempDir, "/var/scratch/btfcut");
    // The build tree's data/ exists while the tests run, so it is found without the variable.
    EXPECT_TRUE(std::filesystem::is_directory(markers.dataDir)) << markers.dataDir;
  }
  const ScopedEnvironment tmpdir("TMPDIR", nullptr);
  EXPECT_EQ(Markers::FromEnvironment({}).tempDir, "/tmp/btfcut");
}

}  // namespace
}  // namespace btf::config
