// Tests of XPath queries over the merged config: reaching into included files, relative and
// absolute paths, attribute results, usage marking, and malformed queries.
#include "config_test_files.h"

#include <gtest/gtest.h>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigErrorOf;
using testing::ConfigFiles;
using testing::Contains;
using testing::TestMarkers;

class ConfigXPath : public ::testing::Test {
 protected:
  void SetUp() override {
    stagesPath_ = files_.Write("pipelines/stages.xml",
                               "<Pipeline>\n"
                               "  <Stage name=\"init\" iterations=\"1\"/>\n"
                               "  <Stage name=\"refine\" iterations=\"20\"/>\n"
                               "</Pipeline>\n");
    mainPath_ = files_.Write("main.xml", Config("  <Compressor>\n"
                                                "    <Pipeline src=\"pipelines/stages.xml\"/>\n"
                                                "    <Debug level=\"2\"/>\n"
                                                "  </Compressor>\n"));
    document_ = Document::Load(mainPath_, TestMarkers());
  }
  ConfigFiles files_;
  std::string stagesPath_;
  std::string mainPath_;
  Document document_;
};

TEST_F(ConfigXPath, QueriesReachIntoIncludedFiles) {
  const std::vector<Node> stages = document_.Tool("Compressor").Select("Pipeline/Stage");
  ASSERT_EQ(stages.size(), 2U);
  EXPECT_EQ(stages[0].Get<std::string>("name"), "init");
  EXPECT_EQ(stages[1].Where(), stagesPath_ + ":3");

  const Node refine = document_.Root().SelectOne("/BTFCut/Compressor/Pipeline/Stage[@name='refine']");
  ASSERT_TRUE(refine);
  EXPECT_EQ(refine.Get<int>("iterations"), 20);
  EXPECT_EQ(document_.Root().Select("//Stage[@iterations > 5]").size(), 1U);
  EXPECT_FALSE(document_.Root().SelectOne("//Absent"));
}

TEST_F(ConfigXPath, AttributeResultsYieldTheirElement) {
  const std::vector<Node> hits = document_.Root().Select("//Stage/@name");
  ASSERT_EQ(hits.size(), 2U);
  EXPECT_EQ(hits[0].Name(), "Stage");
}

TEST_F(ConfigXPath, ResultsAndTheirAncestorsCountAsUsed) {
  for (const Node& stage : document_.Root().Select("//Stage")) {
    stage.Get<std::string>("name");
    stage.Get<int>("iterations");
  }
  // Compressor and Pipeline were only passed through; Debug was never reached.
  EXPECT_EQ(ConfigErrorOf([&] { document_.Root().CheckAllUsed(); }).message,
            mainPath_ + ":5: unknown element <Debug> in <Compressor> (known here: Pipeline)");
  document_.Root().SelectOne("Compressor/Debug/@level");
  EXPECT_NO_THROW(document_.Root().CheckAllUsed());
}

TEST_F(ConfigXPath, SelectOneMarksOnlyTheFirstMatch) {
  const Node first = document_.Root().SelectOne("//Stage");
  ASSERT_TRUE(first);
  EXPECT_EQ(first.Get<std::string>("name"), "init");
  first.Get<int>("iterations");
  document_.Root().SelectOne("//Debug/@level");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { document_.Root().CheckAllUsed(); }).message,
                       stagesPath_ + ":3: unknown element <Stage> in <Pipeline>"));
}

TEST_F(ConfigXPath, MalformedQueryIsAConfigError) {
  const auto error = ConfigErrorOf([&] { document_.Tool("Compressor").Select("Pipeline/[["); });
  EXPECT_EQ(error.line, 3);
  EXPECT_TRUE(Contains(error.message, "invalid XPath query 'Pipeline/[['"));
}

}  // namespace
}  // namespace btf::config
