// The common tool front end as users meet it, through a real config-driven tool (the synthesizer):
// --print-config with markers filled from the arguments, --log-file, --quiet, --report, exit codes.
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace btf {
namespace {

// A tiny material whose name embeds BTFCUT_ARG1 (the output folder), to see the markers at work.
std::string WriteMaterial(const test::TempDir& dir) {
  const std::string path = dir.File("tiny.xml");
  std::ofstream(path) << R"(<BTFCut version="1.0">
  <Material name="tiny-BTFCUT_ARG1" width="4" height="4" channels="3" seed="3">
    <Albedo pattern="noise" scale="2" colorA="0.2 0.3 0.4" colorB="0.6 0.5 0.4"/>
    <Output layout="utia" format="png"/>
    <Views><Ring elevation="0" count="1"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="45" count="2"/></Lights>
  </Material>
</BTFCut>
)";
  return path;
}

TEST(ToolFrontEnd, PrintConfigShowsTheEffectiveConfigWithArgumentsFilledIn) {
  test::TempDir dir;
  const std::string material = WriteMaterial(dir);
  const test::ToolResult r =
      test::RunTool("synthesizer", material + " " + dir.File("out") + " --print-config", dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("name=\"tiny-" + dir.File("out") + "\""), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("BTFCUT_ARG"), std::string::npos) << "every marker must be substituted";
  EXPECT_FALSE(std::filesystem::exists(dir.File("out"))) << "--print-config must not run the tool";
}

TEST(ToolFrontEnd, AMarkerWithoutItsArgumentIsAConfigErrorWithFileAndLine) {
  test::TempDir dir;
  const std::string material = WriteMaterial(dir);
  const test::ToolResult r = test::RunTool("synthesizer", material, dir.Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("tiny.xml:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("BTFCUT_ARG1"), std::string::npos) << r.err;
}

TEST(ToolFrontEnd, LogFileQuietAndReport) {
  test::TempDir dir;
  const std::string material = WriteMaterial(dir);
  const std::string log = dir.File("logs/synth.log");
  const std::string report = dir.File("report.json");
  const test::ToolResult r = test::RunTool(
      "synthesizer",
      material + " " + dir.File("out") + " --quiet --log-file " + log + " --log-level debug --report " + report,
      dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "") << "--quiet prints nothing but warnings and errors";
  const std::string logText = test::Slurp(log);
  EXPECT_NE(logText.find("[info]"), std::string::npos) << "the file keeps info lines even when the console is quiet";
  EXPECT_NE(logText.find("synthesizer"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::Slurp(report));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["tool"], "synthesizer");
  EXPECT_GE(j["wall_seconds"].get<double>(), 0.0);
}

TEST(ToolFrontEnd, HelpGoesToStdoutAndUsageErrorsExitWithTwo) {
  test::TempDir dir;
  const test::ToolResult help = test::RunTool("synthesizer", "--help", dir.Path().string());
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--log-level"), std::string::npos);
  EXPECT_NE(help.out.find("BTFCUT_ARG1"), std::string::npos) << "the marker convention is explained";
  EXPECT_EQ(test::RunTool("synthesizer", "", dir.Path().string()).exitCode, 2);
  EXPECT_EQ(test::RunTool("synthesizer", "x.xml --log-level loud", dir.Path().string()).exitCode, 2);
}

}  // namespace
}  // namespace btf
