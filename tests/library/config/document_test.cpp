// Tests of loading a config Document: the <BTFCut version="1.0"> root, malformed XML, locations,
// navigation (Tool, RequiredChild, duplicates), text, and the printed effective configuration.
#include "config_test_files.h"

#include <gtest/gtest.h>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::ConfigFiles;
using testing::Contains;
using testing::TestMarkers;

TEST(ConfigDocument, LoadsRootAndTool) {
  ConfigFiles files;
  const std::string path = files.Write("tool.xml", Config("  <Preprocessor threads=\"4\"/>\n"));
  const Document document = Document::Load(path, TestMarkers());
  EXPECT_EQ(document.Path(), path);
  EXPECT_EQ(document.Root().Name(), "BTFCut");
  const Node tool = document.Tool("Preprocessor");
  EXPECT_EQ(tool.Name(), "Preprocessor");
  EXPECT_EQ(tool.File(), path);
  EXPECT_EQ(tool.Line(), 3);
  EXPECT_EQ(tool.Where(), path + ":3");
  EXPECT_EQ(tool.Get<int>("threads"), 4);
  document.Root().CheckAllUsed();
}

TEST(ConfigDocument, MissingToolNamesTheRoot) {
  const Document document = Document::Parse(Config(""), "c.xml", TestMarkers());
  const auto error = ConfigErrorOf([&] { document.Tool("Resampler"); });
  EXPECT_EQ(error.message, "c.xml:2: <BTFCut> needs a child element <Resampler>");
}

TEST(ConfigDocument, RejectsWrongRootElement) {
  const auto error = ConfigErrorOf(
      [] { Document::Parse("<?xml version=\"1.0\"?>\n\n<Config version=\"1.0\"/>", "r.xml", TestMarkers()); });
  EXPECT_EQ(error.file, "r.xml");
  EXPECT_EQ(error.line, 3);
  EXPECT_TRUE(Contains(error.message, "root element is <Config>"));
  EXPECT_TRUE(Contains(error.message, "<BTFCut version=\"1.0\">"));
}

TEST(ConfigDocument, RejectsMissingOrWrongVersion) {
  auto error = ConfigErrorOf([] { Document::Parse("<BTFCut>\n</BTFCut>", "v.xml", TestMarkers()); });
  EXPECT_EQ(error.message, "v.xml:1: <BTFCut> needs version=\"1.0\"");
  error = ConfigErrorOf([] { Document::Parse("<BTFCut\n  version=\"2.0\"/>", "v.xml", TestMarkers()); });
  EXPECT_EQ(error.line, 2);
  EXPECT_TRUE(Contains(error.message, "unsupported config version \"2.0\""));
}

TEST(ConfigDocument, MalformedXmlNamesFileAndLine) {
  ConfigFiles files;
  const std::string path = files.Write("broken.xml", "<BTFCut version=\"1.0\">\n  <A>\n    <B>\n  </A>\n</BTFCut>\n");
  const auto error = ConfigErrorOf([&] { Document::Load(path, TestMarkers()); });
  EXPECT_EQ(error.file, path);
  EXPECT_EQ(error.line, 4);
  EXPECT_TRUE(Contains(error.message, "malformed XML"));
}

TEST(ConfigDocument, RejectsEmptyDocumentAndSecondRoot) {
  auto error = ConfigErrorOf([] { Document::Parse("", "empty.xml", TestMarkers()); });
  EXPECT_TRUE(Contains(error.message, "empty.xml:1: malformed XML"));
  error = ConfigErrorOf(
      [] { Document::Parse("<BTFCut version=\"1.0\"/>\n<BTFCut version=\"1.0\"/>", "two.xml", TestMarkers()); });
  EXPECT_EQ(error.line, 2);
  EXPECT_TRUE(Contains(error.message, "second root element"));
}

TEST(ConfigDocument, MissingTopLevelFileIsAnIoError) {
  ConfigFiles files;
  EXPECT_THROW(Document::Load(files.Path("absent.xml"), TestMarkers()), IoError);
}

TEST(ConfigDocument, ChildLookup) {
  const Document document =
      Document::Parse(Config("  <Tool>\n    <Stage n=\"1\"/>\n    <Stage n=\"2\"/>\n    <Window/>\n  </Tool>\n"),
                      "c.xml", TestMarkers());
  const Node tool = document.Tool("Tool");
  EXPECT_FALSE(tool.Child("Absent"));
  EXPECT_FALSE(tool.Child("Absent").Valid());
  EXPECT_TRUE(tool.Child("Window"));
  EXPECT_EQ(tool.RequiredChild("Window").Line(), 6);
  const std::vector<Node> stages = tool.Children("Stage");
  ASSERT_EQ(stages.size(), 2U);
  EXPECT_EQ(stages[1].Get<int>("n"), 2);
  EXPECT_EQ(tool.Children().size(), 3U);
  const auto error = ConfigErrorOf([&] { tool.Child("Stage"); });
  EXPECT_EQ(error.message, "c.xml:5: <Stage> may appear only once in <Tool> (first at c.xml:4)");
  EXPECT_EQ(ConfigErrorOf([&] { tool.RequiredChild("Absent"); }).message,
            "c.xml:3: <Tool> needs a child element <Absent>");
}

TEST(ConfigDocument, TextIsTrimmedAndRequired) {
  const Document document =
      Document::Parse(Config("  <Source>\n    BTFCUT_TEMP_DIR/a.onionBTF\n  </Source>\n  <Size> 11 </Size>\n"
                             "  <Empty/>\n  <Bad>eleven</Bad>\n"),
                      "t.xml", TestMarkers());
  const Node root = document.Root();
  EXPECT_EQ(root.Child("Source").Text(), "/scratch/tmp/a.onionBTF");
  EXPECT_EQ(root.Child("Size").TextAs<int>(), 11);
  EXPECT_EQ(ConfigErrorOf([&] { root.Child("Empty").Text(); }).message, "t.xml:7: <Empty> needs text content");
  EXPECT_EQ(ConfigErrorOf([&] { root.Child("Bad").TextAs<int>(); }).message,
            "t.xml:8: text of <Bad>: expected an integer, got 'eleven'");
}

TEST(ConfigDocument, FailLocatesTheElement) {
  const Document document = Document::Parse(Config("  <X/>\n"), "f.xml", TestMarkers());
  EXPECT_EQ(ConfigErrorOf([&] { document.Root().Child("X").Fail("is wrong"); }).message, "f.xml:3: is wrong");
}

TEST(ConfigDocument, EffectiveXmlIsMergedSubstitutedAndClean) {
  ConfigFiles files;
  files.Write("parts/window.xml", "<Window size=\"11\" stride=\"BTFCUT_ARG1\">\n  <Inner/>\n</Window>\n");
  const std::string path =
      files.Write("main.xml", Config("  <!-- a comment -->\n  <Tool out=\"BTFCUT_TEMP_DIR/x\">\n"
                                     "    <Window src=\"parts/window.xml\" size=\"5\"/>\n"
                                     "    <Target>\n      BTFCUT_DATA_DIR/t\n    </Target>\n  </Tool>\n"));
  const std::string xml = Document::Load(path, TestMarkers({"7"})).EffectiveXml();
  EXPECT_EQ(xml,
            "<?xml version=\"1.0\"?>\n"
            "<BTFCut version=\"1.0\">\n"
            "  <Tool out=\"/scratch/tmp/x\">\n"
            "    <Window size=\"5\" stride=\"7\">\n"
            "      <Inner />\n"
            "    </Window>\n"
            "    <Target>/opt/btfcut/data/t</Target>\n"
            "  </Tool>\n"
            "</BTFCut>\n");
  EXPECT_FALSE(Contains(xml, "src="));
  EXPECT_FALSE(Contains(xml, "BTFCUT_"));
  // The printed configuration is itself a valid config that loads to the same text.
  EXPECT_EQ(Document::Parse(xml, "effective.xml", TestMarkers()).EffectiveXml(), xml);
}

}  // namespace
}  // namespace btf::config
