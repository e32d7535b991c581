// Test helpers for the config tests: real XML files in a per-test temp folder, fixed markers,
// and catching a ConfigError to look at its message and location.
#pragma once

#include "btfcut/config/config.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace btf::config::testing {

// A fresh folder per test under $BTFCUT_TEMP_DIR (set by ctest) or GoogleTest's temp dir.
class ConfigFiles {
 public:
  ConfigFiles() {
    const char* base = std::getenv("BTFCUT_TEMP_DIR");
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(base != nullptr && *base != '\0' ? base : ::testing::TempDir()) / "config_test" /
           (std::string(test->test_suite_name()) + "." + test->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  // Writes `content` to dir/relative (creating folders) and returns the full path.
  std::string Write(const std::string& relative, const std::string& content) const {
    const std::filesystem::path path = dir_ / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
  }
  std::string Path(const std::string& relative) const { return (dir_ / relative).string(); }
  std::string Dir() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

inline Markers TestMarkers(std::vector<std::string> args = {}) {
  Markers markers;
  markers.dataDir = "/opt/btfcut/data";
  markers.tempDir = "/scratch/tmp";
  markers.workingDir = "/home/user/work";
  markers.args = std::move(args);
  return markers;
}

// Wraps tool content in the required root element.
inline std::string Config(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<BTFCut version=\"1.0\">\n" + body + "</BTFCut>\n";
}

// EXPECT_TRUE(Contains(text, part)) prints the whole text when the part is missing.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

struct CaughtError {
  std::string message;
  std::string file;
  int line = -1;
};

// Runs `body`, which must throw a ConfigError, and returns what it said.
template <typename Body>
CaughtError ConfigErrorOf(Body&& body) {
  try {
    body();
  } catch (const ConfigError& e) {
    return {e.what(), e.File(), e.Line()};
  }
  ADD_FAILURE() << "expected a ConfigError";
  return {};
}

}  // namespace btf::config::testing
