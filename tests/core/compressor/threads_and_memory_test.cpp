// The Compressor on several threads and under a memory budget (docs/compressor.md, "Threads" and
// "Memory"): neither may change a byte of the codeBTF. Blocks of 6 x 8 x 9 x 9 samples (11,664
// values at P4) are large enough that the comparisons, the descriptors and the refinement really
// run on the pool's workers (their thresholds: 65,536 values per call, 4 projection chunks).
#include "compress/compressor.h"

#include "btfcut/errors.h"
#include "btfcut/util/thread_pool.h"
#include "compress/pipeline.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {6, 8, 9, 9};

// The bundled default's shape: block units with the candidate index, refinement of leaves and
// scales, 5 % seed stage then the rest.
std::string IndexedBody() {
  return test::BlockHfm10Pipeline(0.97, " index=\"true\"") + R"(
<Stages>
  <Stage name="seed" texels="5%" order="halton"/>
  <Stage name="rest" texels="rest"/>
</Stages>
<CodeBTF><Target>BTFCUT_ARG2</Target><Options refine="all"/></CodeBTF>)";
}

struct Outcome {
  std::string bytes;
  double meanSsim = 0;
};

Outcome CompressOn(unsigned threads, const test::TempDir& dir, const std::string& name,
                   const std::function<void(compress::Pipeline&, std::uint64_t)>& afterTexel = {}) {
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File(name)};
  const auto doc = test::CompressorDocument(IndexedBody(), args);
  util::SetThreads(threads);
  compress::CpuBackend cpu;
  const compress::CompressionResult r =
      compress::Compress(test::ParseCompressorConfig(doc, args), cpu, nullptr, afterTexel);
  util::SetThreads(0);
  return {test::Slurp(args[1]), r.meanSsim};
}

TEST(Threads, TheCodeBtfIsTheSameOnOneTwoAndFiveThreads) {
  test::TempDir dir;
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 16, 16, kCounts);
  const Outcome one = CompressOn(1, dir, "one.codeBTF");
  ASSERT_GT(one.bytes.size(), 1000u);
  EXPECT_GT(one.meanSsim, 0.9);  // it did compress, and well: not an empty agreement
  for (const unsigned threads : {2u, 5u}) {
    const Outcome many = CompressOn(threads, dir, "many.codeBTF");
    EXPECT_TRUE(many.bytes == one.bytes) << threads << " threads";
    EXPECT_EQ(many.meanSsim, one.meanSsim) << threads << " threads: the quality pass sums in fixed groups";
  }
}

TEST(MemoryBudget, FrozenOrFreedRowCachesGiveTheSameCodeBtf) {
  // What the budget does near and at its limit, done at fixed texels: caches frozen after texel
  // 30, the largest freed after texels 60 and 90, all of them after 110. Rows past a cache are
  // reconstructed from the children, to the same values.
  test::TempDir dir;
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 16, 16, kCounts);
  const Outcome plain = CompressOn(2, dir, "plain.codeBTF");
  std::uint64_t done = 0, freedBytes = 0;
  std::vector<std::string> freed;
  const Outcome shed = CompressOn(2, dir, "shed.codeBTF", [&](compress::Pipeline& pipeline, std::uint64_t) {
    ++done;
    if (done == 30) pipeline.FreezeCaches();
    if (done == 60 || done == 90) {
      const std::uint64_t before = pipeline.CacheBytes();
      freed.push_back(pipeline.DropLargestCache());
      freedBytes += before - pipeline.CacheBytes();
    }
    if (done == 110) pipeline.DropCaches();
  });
  ASSERT_EQ(freed.size(), 2u);
  EXPECT_EQ(freed[0], "P4");  // the largest rows: 11,664 values each
  EXPECT_NE(freed[1], "P4");
  EXPECT_GT(freedBytes, 0u);
  EXPECT_TRUE(shed.bytes == plain.bytes);
}

TEST(MemoryBudget, BelowWhatMustStayResidentTheRunStopsNamingTheBudget) {
  test::TempDir dir;
  const std::string input = dir.File("in.onionBTF"), output = dir.File("out.codeBTF");
  test::WriteSyntheticOnion(input, 8, 8, kCounts);
  const std::string config = dir.File("compress.xml");
  std::ofstream(config) << "<BTFCut version=\"1.0\"><Compressor><OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>"
                        << "<Compute backend=\"cpu\"/>" << IndexedBody() << "</Compressor></BTFCut>\n";
  const test::ToolResult r =
      test::RunTool("compressor", fmt::format("'{}' '{}' '{}' --quiet --memory-budget 1MiB", config, input, output),
                    dir.Path().string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("memory budget exceeded"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--memory-budget"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(output));
  // A budget that is not a size is a usage error naming the option.
  const test::ToolResult bad =
      test::RunTool("compressor", fmt::format("'{}' '{}' '{}' --quiet --memory-budget lots", config, input, output),
                    dir.Path().string());
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("--memory-budget"), std::string::npos) << bad.err;
}

TEST(MemoryBudget, TheInputHeldInMemoryGivesTheSameCodeBtfAsReadFromTheFile) {
  // The refinement's five passes and the quality pass read the decoded input from memory when it
  // fits the budget (<Memory holdInput="auto">, the default), or the file each time ("off"): the
  // same values, so the same bytes and figures; the report says which happened.
  test::TempDir dir;
  const std::string input = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(input, 12, 12, kCounts);
  struct Run {
    std::string bytes;
    nlohmann::json report;
  };
  const auto run = [&](const std::string& name, const std::string& memory) {
    const std::string config = dir.File(name + ".xml"), output = dir.File(name + ".codeBTF");
    std::ofstream(config) << "<BTFCut version=\"1.0\"><Compressor><OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>"
                          << "<Compute backend=\"cpu\"/>" << memory << IndexedBody() << "</Compressor></BTFCut>\n";
    const test::ToolResult r = test::RunTool(
        "compressor",
        fmt::format("'{}' '{}' '{}' --quiet --report '{}'", config, input, output, dir.File(name + ".json")),
        dir.Path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return Run{test::Slurp(output), nlohmann::json::parse(test::Slurp(dir.File(name + ".json")))};
  };
  const Run held = run("held", "");
  const Run file = run("file", "<Memory holdInput=\"off\"/>");
  const std::uint64_t inputBytes = 12ull * 12 * 6 * 8 * 9 * 9 * 3 * sizeof(float);
  EXPECT_EQ(held.report["memory"]["input_held_bytes"].get<std::uint64_t>(), inputBytes);
  EXPECT_EQ(file.report["memory"]["input_held_bytes"].get<std::uint64_t>(), 0u);
  ASSERT_GT(held.bytes.size(), 1000u);
  EXPECT_TRUE(held.bytes == file.bytes);
  EXPECT_EQ(held.report["quality"]["mean_ssim"], file.report["quality"]["mean_ssim"]);
  EXPECT_EQ(held.report["quality"]["relative_rmse"], file.report["quality"]["relative_rmse"]);
}

TEST(ThreadPool, EveryIndexOnceAndTheFirstExceptionRethrown) {
  util::ThreadPool pool(3);
  EXPECT_EQ(pool.Threads(), 3u);
  // 0: the cores this process may use (its affinity), at least 1, at most the machine's.
  const unsigned usable = util::ThreadPool(0).Threads();
  EXPECT_GE(usable, 1u);
  EXPECT_LE(usable, std::max(1u, std::thread::hardware_concurrency()));
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
    std::vector<std::atomic<int>> hits(count);
    pool.ParallelFor(count, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) ++hits[i];
    });
    for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(hits[i].load(), 1) << i << " of " << count;
  }
  // A nested loop runs inline in its piece (no deadlock), and every index is still covered.
  std::atomic<int> inner{0};
  pool.ParallelFor(6, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      pool.ParallelFor(10, [&](std::size_t b, std::size_t e) { inner += static_cast<int>(e - b); });
    }
  });
  EXPECT_EQ(inner.load(), 60);
  EXPECT_THROW(pool.ParallelFor(100,
                                [](std::size_t begin, std::size_t) {
                                  if (begin > 0) throw DataError("f", "field", "piece failed");
                                }),
               DataError);
  // The pool still works after a failed job.
  std::atomic<std::size_t> sum{0};
  pool.ParallelFor(100, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) sum += i;
  });
  EXPECT_EQ(sum.load(), 4950u);
}

}  // namespace
}  // namespace btf
