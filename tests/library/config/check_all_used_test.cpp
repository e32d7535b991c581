// Tests of CheckAllUsed(): a typo'd attribute, an unknown element, stray text, and unread values
// inside included files are reported at their file:line with the names the code asked for.
#include "config_test_files.h"

#include <gtest/gtest.h>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::ConfigFiles;
using testing::Contains;
using testing::TestMarkers;

const std::string kPreprocessor = Config(
    "  <Preprocessor>\n"                        // 3
    "    <Input gama=\"2.2\" type=\"ubo\"/>\n"  // 4
    "    <Output path=\"x\"/>\n"                // 5
    "  </Preprocessor>\n");

TEST(ConfigCheckAllUsed, TypoInAttributeIsReportedWithKnownNames) {
  const Document document = Document::Parse(kPreprocessor, "p.xml", TestMarkers());
  const Node tool = document.Tool("Preprocessor");
  const Node input = tool.RequiredChild("Input");
  EXPECT_DOUBLE_EQ(input.Get<double>("gamma", 1.0), 1.0);  // the typo makes the fallback win...
  EXPECT_EQ(input.Get<std::string>("type"), "ubo");
  tool.RequiredChild("Output").Get<std::string>("path");
  // ...which is exactly what CheckAllUsed exists to catch.
  EXPECT_EQ(ConfigErrorOf([&] { document.Root().CheckAllUsed(); }).message,
            "p.xml:4: unknown attribute 'gama' of <Input> (known here: gamma, type)");
}

TEST(ConfigCheckAllUsed, UnknownElementIsReported) {
  const Document document = Document::Parse(kPreprocessor, "p.xml", TestMarkers());
  const Node tool = document.Tool("Preprocessor");
  tool.Child("Threads");  // asked for, absent: still a known name
  const Node input = tool.RequiredChild("Input");
  input.Get<std::string>("gama");
  input.Get<std::string>("type");
  EXPECT_EQ(ConfigErrorOf([&] { tool.CheckAllUsed(); }).message,
            "p.xml:5: unknown element <Output> in <Preprocessor> (known here: Input, Threads)");
}

TEST(ConfigCheckAllUsed, UnreadToolIsAnUnknownElementOfTheRoot) {
  const Document document = Document::Parse(Config("  <Preprocessor/>\n  <Resampler/>\n"), "r.xml", TestMarkers());
  document.Tool("Preprocessor");
  EXPECT_EQ(ConfigErrorOf([&] { document.Root().CheckAllUsed(); }).message,
            "r.xml:4: unknown element <Resampler> in <BTFCut> (known here: Preprocessor)");
}

TEST(ConfigCheckAllUsed, NothingReadSaysSo) {
  const Document document = Document::Parse(Config("  <Tool a=\"1\"/>\n"), "n.xml", TestMarkers());
  EXPECT_EQ(ConfigErrorOf([&] { document.Tool("Tool").CheckAllUsed(); }).message,
            "n.xml:3: unknown attribute 'a' of <Tool> (no attributes are read here)");
}

TEST(ConfigCheckAllUsed, UnreadTextIsReported) {
  const Document document = Document::Parse(Config("  <Window size=\"3\">oops</Window>\n"), "w.xml", TestMarkers());
  document.Root().Child("Window").Get<int>("size");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { document.Root().CheckAllUsed(); }).message,
                       "w.xml:3: unexpected text 'oops' in <Window>"));
}

TEST(ConfigCheckAllUsed, UnreadAttributeOfIncludedFileNamesThatFile) {
  ConfigFiles files;
  const std::string part = files.Write("part.xml", "<Window\n  size=\"3\"\n  sise=\"4\"/>\n");
  const std::string main = files.Write("main.xml", Config("  <Window src=\"part.xml\"/>\n"));
  const Document document = Document::Load(main, TestMarkers());
  document.Root().Child("Window").Get<int>("size");
  EXPECT_EQ(ConfigErrorOf([&] { document.Root().CheckAllUsed(); }).message,
            part + ":3: unknown attribute 'sise' of <Window> (known here: size)");
}

TEST(ConfigCheckAllUsed, EverythingReadPasses) {
  const Document document = Document::Parse(kPreprocessor, "p.xml", TestMarkers());
  const Node tool = document.Tool("Preprocessor");
  for (const Node& child : tool.Children()) {
    for (const char* name : {"gama", "type", "path"}) child.Has(name);
  }
  EXPECT_NO_THROW(document.Root().CheckAllUsed());
}

}  // namespace
}  // namespace btf::config
