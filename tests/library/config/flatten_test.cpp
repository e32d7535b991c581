// Tests of Node::Flatten, the config as key/value settings that derived fingerprints are built
// from: keys through includes, ids and positions, markers substituted, nothing marked used.
#include "config_test_files.h"

#include <gtest/gtest.h>

#include <map>

namespace btf::config {
namespace {

using testing::Config;
using testing::ConfigFiles;
using testing::TestMarkers;

std::map<std::string, std::string> AsMap(const std::vector<Setting>& settings) {
  std::map<std::string, std::string> m;
  for (const Setting& s : settings) EXPECT_TRUE(m.emplace(s.key, s.value).second) << "duplicate key " << s.key;
  return m;
}

TEST(ConfigFlatten, KeysNameElementsByIdNameOrPositionAndIncludesAreMerged) {
  ConfigFiles files;
  files.Write("units.xml", "<Pipeline root=\"A\">\n  <Unit id=\"u\" k=\"0.5\"/>\n</Pipeline>\n");
  const std::string main = files.Write(
      "main.xml", Config("  <Tool>\n    <Pipeline src=\"units.xml\" root=\"B\"/>\n    <Stage name=\"s1\" t=\"1\"/>\n"
                         "    <Out>BTFCUT_ARG1</Out>\n    <W v=\"1\"/>\n    <W v=\"2\"/>\n  </Tool>\n"));
  const Document document = Document::Load(main, TestMarkers({"out.codeBTF"}));
  const std::vector<Setting> settings = document.Tool("Tool").Flatten();
  const auto m = AsMap(settings);
  EXPECT_EQ(m.at("Tool/Pipeline@root"), "B");  // the including element's attribute wins
  EXPECT_EQ(m.at("Tool/Pipeline/Unit[id=u]@k"), "0.5");
  EXPECT_EQ(m.at("Tool/Stage[name=s1]@t"), "1");
  EXPECT_EQ(m.at("Tool/Out#text"), "out.codeBTF");  // markers substituted
  EXPECT_EQ(m.at("Tool/W[1]@v"), "1");
  EXPECT_EQ(m.at("Tool/W[2]@v"), "2");
  EXPECT_EQ(m.count("Tool/Pipeline@src"), 0u);  // consumed by the include
  // Each setting knows where it was written (the included attribute in its own file).
  for (const Setting& s : settings) {
    if (s.key == "Tool/Pipeline/Unit[id=u]@k") {
      EXPECT_EQ(s.where, files.Path("units.xml") + ":2");
    }
  }
}

TEST(ConfigFlatten, MarksNothingUsedSoTyposStillFail) {
  const Document document = Document::Parse(Config("<Tool><W gama=\"2\"/></Tool>"), "t.xml", TestMarkers());
  const Node tool = document.Tool("Tool");
  EXPECT_EQ(tool.Flatten().size(), 1u);
  tool.Child("W");
  EXPECT_THROW(tool.CheckAllUsed(), ConfigError);
}

TEST(ConfigFlatten, TwoElementsWithTheSameIdKeepTwoKeys) {
  const Document document =
      Document::Parse(Config("<Tool><N id=\"a\" v=\"1\"/><N id=\"a\" v=\"2\"/></Tool>"), "t.xml", TestMarkers());
  const auto m = AsMap(document.Tool("Tool").Flatten());
  EXPECT_EQ(m.at("Tool/N[id=a]@id"), "a");
  EXPECT_EQ(m.at("Tool/N[id=a]@v"), "1");
  EXPECT_EQ(m.at("Tool/N[id=a]@v~2"), "2");
}

}  // namespace
}  // namespace btf::config
