// Every installed tool (the list cmake/BtfcutInstall.cmake derives) answers --version with
// "<tool> <version> (git <revision>)", and the revision is a real commit of this checkout: a
// binary that reports a stale, made-up or missing revision fails here.
#include "btfcut/version.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace btf {
namespace {

std::vector<std::string> InstalledTools() {
  std::vector<std::string> tools;
  std::stringstream list(BTFCUT_TEST_INSTALLED_TOOLS);
  for (std::string tool; std::getline(list, tool, ',');) tools.push_back(tool);
  return tools;
}

bool IsGitCheckout(const std::string& dir) {
  const std::string command = "git -C '" + dir + "' rev-parse --show-toplevel > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

bool IsCommit(const std::string& dir, const std::string& hash) {
  const std::string command = "git -C '" + dir + "' cat-file -e '" + hash + "^{commit}' 2>/dev/null";
  return std::system(command.c_str()) == 0;
}

TEST(ToolVersion, TheListOfToolsHasTheChain) {
  const std::vector<std::string> tools = InstalledTools();
  for (const char* tool : {"synthesizer", "preprocessor", "resampler", "compressor", "btfinfo", "previewer"}) {
    EXPECT_NE(std::find(tools.begin(), tools.end(), tool), tools.end()) << tool << " is not installed";
  }
}

TEST(ToolVersion, EveryToolPrintsTheVersionAndTheRevisionItWasBuiltFrom) {
  test::TempDir dir;
  const std::regex line(R"(^(\S+) (\S+) \(git ([0-9a-f]{12}(-dirty)?|unknown)\)\n$)");
  const bool checkout = IsGitCheckout(BTFCUT_TEST_SOURCE_DIR);
  for (const std::string& tool : InstalledTools()) {
    SCOPED_TRACE(tool);
    const test::ToolResult r = test::RunTool(tool, "--version", dir.Path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, line)) << "'" << r.out << "'";
    const std::string name = m[1], version = m[2], revision = m[3];
    EXPECT_EQ(name, tool);
    EXPECT_EQ(version, BTFCUT_TEST_PROJECT_VERSION);
    EXPECT_EQ(revision, GitRevision()) << "the tool and the library linked here disagree";
    if (checkout) {
      const std::string hash = revision.substr(0, 12);
      EXPECT_NE(revision, "unknown") << "built in a git checkout, so the revision is known";
      EXPECT_TRUE(IsCommit(BTFCUT_TEST_SOURCE_DIR, hash)) << hash << " is no commit of " << BTFCUT_TEST_SOURCE_DIR;
    } else {
      EXPECT_EQ(revision, "unknown") << "no git checkout, yet a revision";
    }
  }
}

TEST(ToolVersion, VersionLineFormat) {
  EXPECT_EQ(VersionLine("btfinfo"), "btfinfo " + std::string(Version()) + " (git " + std::string(GitRevision()) + ")");
  EXPECT_EQ(Version(), BTFCUT_TEST_PROJECT_VERSION);
}

}  // namespace
}  // namespace btf
