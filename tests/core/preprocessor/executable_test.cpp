// The `preprocessor` executable end to end with the bundled configs: exit code 0 with a valid
// tempBTF and a --report, 1 for bad input (nothing written), 2 for a bad command line.
#include "test_sets.h"

#include "btfcut/formats/temp_btf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <cstdlib>
#include <fstream>

namespace btf::preprocess::test {
namespace {

std::string Env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

// Runs the executable with `arguments` (already quoted); returns its exit code.
int Preprocessor(const std::string& arguments, const fs::path& dir) {
  const std::string command = fmt::format("'{}/preprocessor' {} --no-log-file > '{}/stdout.txt' 2> '{}/stderr.txt'",
                                          Env("BTFCUT_BIN_DIR"), arguments, dir.string(), dir.string());
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Config(const char* name) { return fmt::format("'{}/configs/{}'", Env("BTFCUT_DATA_DIR"), name); }

TEST(PreprocessorExecutable, ConvertsEachBundledLayout) {
  const fs::path dir = FreshDir();
  struct Case {
    const char* config;
    synth::Layout layout;
    synth::ImageFormat format;
    SampleType type;
  };
  for (const Case& c :
       {Case{"preprocess_ubo2003.xml", synth::Layout::kUbo2003, synth::ImageFormat::kJpeg, SampleType::kU8},
        Case{"preprocess_utia.xml", synth::Layout::kUtia, synth::ImageFormat::kPng, SampleType::kU8},
        Case{"preprocess_utia.xml", synth::Layout::kUtia, synth::ImageFormat::kExr, SampleType::kF16},
        Case{"preprocess_atrium_hdr.xml", synth::Layout::kAtrium, synth::ImageFormat::kHdr, SampleType::kF16}}) {
    const fs::path in = dir / fmt::format("{}-{}", c.config, static_cast<int>(c.format));
    WriteSet(TinyMaterial(c.layout, c.format), in);
    const fs::path out = in.string() + ".tempBTF";
    const fs::path report = in.string() + ".json";
    ASSERT_EQ(Preprocessor(fmt::format("--quiet {} '{}' '{}' --report '{}'", Config(c.config), in.string(),
                                       out.string(), report.string()),
                           dir),
              0)
        << c.config << ": " << ReadAll(dir / "stderr.txt").size() << " bytes on stderr";
    format::TempBtfReader reader(out.string());
    EXPECT_EQ(reader.Header().encoding.type, c.type) << c.config;
    EXPECT_EQ(reader.Header().views.size(), 4u);
    EXPECT_EQ(reader.Header().lights.size(), 5u);
    const nlohmann::json figures = nlohmann::json::parse(std::ifstream(report));
    EXPECT_EQ(figures["input"]["images"], 20) << figures.dump();
    EXPECT_GT(figures["speed"]["imagesPerSecond"].get<double>(), 0.0);
    EXPECT_GT(figures["memory"]["peakRssBytes"].get<double>(), 0.0);
  }
}

TEST(PreprocessorExecutable, BadInputExitsWithOneAndWritesNothing) {
  const fs::path dir = FreshDir();
  synth::Material material = TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg);
  material.defects.missing = {{1, 1}};
  WriteSet(material, dir / "in");
  const fs::path out = dir / "out" / "set.tempBTF";
  EXPECT_EQ(Preprocessor(fmt::format("--quiet {} '{}' '{}'", Config("preprocess_ubo2003.xml"), (dir / "in").string(),
                                     out.string()),
                         dir),
            1);
  EXPECT_TRUE(FilesUnder(dir / "out").empty());
  const std::vector<std::byte> err = ReadAll(dir / "stderr.txt");
  const std::string message(reinterpret_cast<const char*>(err.data()), err.size());
  EXPECT_NE(message.find("missing image"), std::string::npos) << message;
  // An empty input folder and a folder that does not exist are bad input too.
  fs::create_directories(dir / "empty");
  EXPECT_EQ(Preprocessor(fmt::format("--quiet {} '{}' '{}'", Config("preprocess_ubo2003.xml"), (dir / "empty").string(),
                                     out.string()),
                         dir),
            1);
  EXPECT_EQ(Preprocessor(fmt::format("--quiet {} '{}' '{}'", Config("preprocess_ubo2003.xml"),
                                     (dir / "nowhere").string(), out.string()),
                         dir),
            1);
  EXPECT_TRUE(FilesUnder(dir / "out").empty());
}

TEST(PreprocessorExecutable, ConfigTypoExitsWithOne) {
  const fs::path dir = FreshDir();
  WriteSet(TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg), dir / "in");
  std::ofstream(dir / "typo.xml") << R"(<BTFCut version="1.0"><Preprocessor>
    <Input layout="ubo2003" dir="BTFCUT_ARG1" gama="2.2"/><Output file="BTFCUT_ARG2"/>
  </Preprocessor></BTFCut>)";
  EXPECT_EQ(Preprocessor(fmt::format("--quiet '{}' '{}' '{}'", (dir / "typo.xml").string(), (dir / "in").string(),
                                     (dir / "o.tempBTF").string()),
                         dir),
            1);
  EXPECT_FALSE(fs::exists(dir / "o.tempBTF"));
}

TEST(PreprocessorExecutable, UsageErrorsExitWithTwo) {
  const fs::path dir = FreshDir();
  EXPECT_EQ(Preprocessor("", dir), 2);
  EXPECT_EQ(Preprocessor(fmt::format("--no-such-option {}", Config("preprocess_ubo2003.xml")), dir), 2);
  EXPECT_EQ(Preprocessor("--help", dir), 0);
}

}  // namespace
}  // namespace btf::preprocess::test
