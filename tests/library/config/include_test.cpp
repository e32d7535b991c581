// Tests of config includes (<Element src="file.xml"/>): nesting, relative paths, attribute
// precedence, child order, and every include error located at the including file:line.
#include "config_test_files.h"

#include <gtest/gtest.h>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::ConfigFiles;
using testing::Contains;
using testing::TestMarkers;

TEST(ConfigInclude, NestedIncludesResolveRelativeToTheIncludingFile) {
  ConfigFiles files;
  // main.xml -> pipelines/full.xml -> stages/quant.xml (relative to pipelines/, not to main.xml)
  files.Write("pipelines/stages/quant.xml", "<Stage name=\"quantize\"\n       levels=\"8\"/>\n");
  const std::string pipeline = files.Write("pipelines/full.xml",
                                           "<Pipeline mode=\"full\">\n  <Stage name=\"init\"/>\n  "
                                           "<Stage src=\"stages/quant.xml\"/>\n</Pipeline>\n");
  const std::string main =
      files.Write("main.xml", Config("  <Compressor>\n    <Pipeline src=\"pipelines/full.xml\"/>\n  </Compressor>\n"));

  const Document document = Document::Load(main, TestMarkers());
  const Node pipelineNode = document.Tool("Compressor").RequiredChild("Pipeline");
  EXPECT_EQ(pipelineNode.Get<std::string>("mode"), "full");
  EXPECT_EQ(pipelineNode.Where(), main + ":4");  // the merged element stands where it was included
  const std::vector<Node> stages = pipelineNode.Children("Stage");
  ASSERT_EQ(stages.size(), 2U);
  EXPECT_EQ(stages[0].Get<std::string>("name"), "init");
  EXPECT_EQ(stages[0].Where(), pipeline + ":2");
  EXPECT_EQ(stages[1].Get<std::string>("name"), "quantize");
  EXPECT_EQ(stages[1].Get<int>("levels"), 8);
  EXPECT_EQ(stages[1].Where(), pipeline + ":3");  // the <Stage src=...> that included quant.xml
  // ...but its attributes keep their own file and line.
  EXPECT_EQ(ConfigErrorOf([&] { stages[1].GetInRange("levels", 1, 4); }).message,
            files.Path("pipelines/stages/quant.xml") +
                ":2: attribute 'levels' of <Stage>: expected a value in [1, 4], got '8'");
  document.Root().CheckAllUsed();  // `src` counts as used
}

TEST(ConfigInclude, IncludingAttributesWinAndChildrenFollowTheIncludedOnes) {
  ConfigFiles files;
  files.Write("window.xml", "<Window size=\"11\" overlap=\"2\">\n  <Weights kind=\"flat\"/>\n</Window>\n");
  const std::string main =
      files.Write("main.xml", Config("  <Window src=\"window.xml\" size=\"5\">\n    <Extra/>\n  </Window>\n"));
  const Document document = Document::Load(main, TestMarkers());
  const Node window = document.Root().Child("Window");
  EXPECT_EQ(window.Get<int>("size"), 5);
  EXPECT_EQ(window.Get<int>("overlap"), 2);
  EXPECT_FALSE(window.Has("src"));
  const std::vector<Node> children = window.Children();
  ASSERT_EQ(children.size(), 2U);
  EXPECT_EQ(children[0].Name(), "Weights");
  EXPECT_EQ(children[1].Name(), "Extra");
}

TEST(ConfigInclude, ErrorsInIncludedContentNameTheIncludedFile) {
  ConfigFiles files;
  const std::string included = files.Write("parts/input.xml", "<Input\n  gamma=\"2.2\"\n  scale=\"big\"/>\n");
  const std::string main = files.Write("main.xml", Config("  <Input src=\"parts/input.xml\"/>\n"));
  const Document document = Document::Load(main, TestMarkers());
  const Node input = document.Root().Child("Input");
  EXPECT_DOUBLE_EQ(input.Get<double>("gamma"), 2.2);
  const auto error = ConfigErrorOf([&] { input.Get<double>("scale"); });
  EXPECT_EQ(error.message, included + ":3: attribute 'scale' of <Input>: expected a number, got 'big'");
}

TEST(ConfigInclude, MalformedIncludedFileNamesItsOwnLine) {
  ConfigFiles files;
  const std::string included = files.Write("bad.xml", "<Input>\n\n  <Broken\n</Input>\n");
  const std::string main = files.Write("main.xml", Config("  <Input src=\"bad.xml\"/>\n"));
  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers()); });
  EXPECT_EQ(error.file, included);
  EXPECT_EQ(error.line, 4);
  EXPECT_TRUE(Contains(error.message, "malformed XML"));
}

TEST(ConfigInclude, RootNameMustMatchTheIncludingElement) {
  ConfigFiles files;
  files.Write("stages.xml", "<Stages/>\n");
  const std::string main = files.Write("main.xml", Config("  <Tool>\n    <Pipeline src=\"stages.xml\"/>\n  </Tool>\n"));
  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers()); });
  EXPECT_EQ(error.file, main);
  EXPECT_EQ(error.line, 4);
  EXPECT_TRUE(Contains(error.message, "is <Stages>"));
  EXPECT_TRUE(Contains(error.message, "needs <Pipeline>"));
}

TEST(ConfigInclude, MissingFileIsAnErrorAtTheInclude) {
  ConfigFiles files;
  const std::string main =
      files.Write("main.xml", Config("  <Tool>\n    <Pipeline\n      src=\"nope/p.xml\"/>\n  </Tool>\n"));
  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers()); });
  EXPECT_EQ(error.file, main);
  EXPECT_EQ(error.line, 5);  // the line of the src attribute itself
  EXPECT_TRUE(Contains(error.message, "<Pipeline src=\"nope/p.xml\">"));
  EXPECT_TRUE(Contains(error.message, files.Path("nope/p.xml") + "' does not exist"));
}

TEST(ConfigInclude, CyclesAreErrorsAtTheClosingInclude) {
  ConfigFiles files;
  const std::string a = files.Write("a.xml", "<Pipeline>\n  <Stage src=\"sub/b.xml\"/>\n</Pipeline>\n");
  const std::string b = files.Write("sub/b.xml", "<Stage>\n\n  <Pipeline src=\"../a.xml\"/>\n</Stage>\n");
  const std::string main = files.Write("main.xml", Config("  <Pipeline src=\"a.xml\"/>\n"));
  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers()); });
  EXPECT_EQ(error.file, b);
  EXPECT_EQ(error.line, 3);
  EXPECT_TRUE(Contains(error.message, "include cycle"));
}

TEST(ConfigInclude, SelfIncludeOfTheTopLevelFileIsACycle) {
  ConfigFiles files;
  const std::string main = files.Write("main.xml", "<BTFCut version=\"1.0\" src=\"main.xml\"/>\n");
  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers()); });
  EXPECT_EQ(error.line, 1);
  EXPECT_TRUE(Contains(error.message, "include cycle"));
}

TEST(ConfigInclude, TheSameFileMayBeIncludedTwice) {
  ConfigFiles files;
  files.Write("w.xml", "<Window size=\"3\"/>\n");
  const std::string main = files.Write("main.xml", Config("  <A>\n    <Window src=\"w.xml\"/>\n  </A>\n  <B>\n    "
                                                          "<Window src=\"w.xml\"/>\n  </B>\n"));
  const Document document = Document::Load(main, TestMarkers());
  EXPECT_EQ(document.Root().Child("A").Child("Window").Get<int>("size"), 3);
  EXPECT_EQ(document.Root().Child("B").Child("Window").Get<int>("size"), 3);
}

TEST(ConfigInclude, IncludePathsMayUseMarkers) {
  ConfigFiles files;
  files.Write("shared/stages.xml", "<Stages count=\"2\"/>\n");
  const std::string main = files.Write("main.xml", Config("  <Stages src=\"BTFCUT_ARG1/stages.xml\"/>\n"));
  const Document document = Document::Load(main, TestMarkers({files.Path("shared")}));
  EXPECT_EQ(document.Root().Child("Stages").Get<int>("count"), 2);

  const auto error = ConfigErrorOf([&] { Document::Load(main, TestMarkers()); });
  EXPECT_EQ(error.message, main +
                               ":3: <Stages src=\"BTFCUT_ARG1/stages.xml\">: marker BTFCUT_ARG1 "
                               "needs command-line argument 1, but none was given after the config file");
}

TEST(ConfigInclude, DuplicateAttributeInOneElementIsAnError) {
  const auto error =
      ConfigErrorOf([] { Document::Parse(Config("  <W a=\"1\"\n     a=\"2\"/>\n"), "d.xml", TestMarkers()); });
  EXPECT_EQ(error.message, "d.xml:4: duplicate attribute 'a' of <W>");
}

TEST(ConfigInclude, ParsedTextIncludesRelativeToItsName) {
  ConfigFiles files;
  files.Write("w.xml", "<Window size=\"9\"/>\n");
  const Document document =
      Document::Parse(Config("  <Window src=\"w.xml\"/>\n"), files.Path("generated.xml"), TestMarkers());
  EXPECT_EQ(document.Root().Child("Window").Get<int>("size"), 9);
}

}  // namespace
}  // namespace btf::config
