// A renderer loads its materials on several threads at once (Mitsuba builds a scene's BSDFs in
// parallel). The first OpenCL platform query of a process is not safe to make from several threads
// with the ICD loader here: before device discovery was serialised this test failed 5 runs of 5
// (a thread saw no platform; with Backend::kAuto it would silently take the C++ path). Each ctest entry is a fresh
// process, so this test makes the process's first OpenCL calls.
#include "btfcut/evaluator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

namespace btf {
namespace {

TEST(ConcurrentLoad, EveryThreadGetsTheOpenCLDeviceAndTheSameValues) {
  const std::string path = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF";
  constexpr int kThreads = 6;
  std::vector<std::vector<float>> values(kThreads);
  std::vector<std::string> errors(kThreads);
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ++ready;
      while (ready < kThreads) std::this_thread::yield();  // start the loads together
      try {
        eval::Options o;
        o.backend = eval::Backend::kOpenCL;  // an error, not a silent fallback, when no device is seen
        eval::Material m = eval::Material::Load(path, o);
        const std::vector<eval::Query> queries = {{0.3f, 0.6f, 1.0f, 0.4f, 2.0f, 0.7f},
                                                  {0.8f, 0.1f, 4.0f, 1.1f, 0.5f, 0.2f}};
        values[t].resize(queries.size() * m.Channels());
        m.Evaluate(queries, values[t]);
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    ASSERT_EQ(values[t].size(), values[0].size());
    for (std::size_t k = 0; k < values[t].size(); ++k) {
      EXPECT_TRUE(std::isfinite(values[t][k]));
      EXPECT_EQ(values[t][k], values[0][k]) << "thread " << t << " value " << k;  // same program, same device
    }
  }
}

}  // namespace
}  // namespace btf
