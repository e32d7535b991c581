// The progress bar counts every Advance() across threads and stays silent when disabled.
#include "btfcut/cli/progress.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace btf::cli {
namespace {

TEST(Progress, CountsEveryAdvanceFromEveryThread) {
  Progress::SetEnabled(false);
  Progress progress("test", 4000, "items");
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) progress.Advance();
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(progress.Done(), 4000u);
  progress.Finish();
  progress.Finish();  // idempotent
  Progress::SetEnabled(true);
}

TEST(Progress, DisabledDrawsNothing) {
  Progress::SetEnabled(false);
  ::testing::internal::CaptureStderr();
  {
    Progress progress("silent", 10);
    progress.Advance(10);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  Progress::SetEnabled(true);
}

TEST(Progress, FinishPrintsTheTotal) {
  Progress::SetEnabled(true);
  ::testing::internal::CaptureStderr();
  {
    Progress progress("work", 5, "texels");
    progress.Advance(5);
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("work"), std::string::npos) << err;
  EXPECT_NE(err.find("100.0%"), std::string::npos) << err;
  EXPECT_NE(err.find("5/5 texels"), std::string::npos) << err;
}

}  // namespace
}  // namespace btf::cli
