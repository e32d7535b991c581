// A fresh folder per test (and process) under $BTFCUT_TEMP_DIR or the system temp dir, removed
// when the test ends so runs never see each other's files.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace btf::test {

class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("BTFCUT_TEMP_DIR");
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The pid keeps apart the processes ctest runs in parallel, which matters where a suite-level
    // fixture (no current test) makes its folder.
    std::string name =
        (info ? std::string(info->test_suite_name()) + "." + info->name() : "suite") + "." + std::to_string(getpid());
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    path_ = std::filesystem::path(base ? base : ::testing::TempDir()) / "tests" / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& Path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace btf::test
