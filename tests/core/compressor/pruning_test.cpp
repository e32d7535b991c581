// Candidate pruning of the block compare units: the bound from block means and variances never
// falls below the exact SSIM (so pruning changes no decision: identical codeBTF bytes with and
// without), and it does discard pairs.
#include "compress/compare_unit.h"
#include "compress/compressor.h"

#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

namespace btf {
namespace {

std::string BlockPipeline(double threshold, bool prune) {
  return test::BlockHfm10Pipeline(threshold, prune ? "" : " prune=\"false\"");
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Pruning, GivesTheSameCodeBtfAsTheExhaustiveSearchAndPrunes) {
  test::TempDir dir;
  const std::uint32_t counts[4] = {4, 3, 5, 5};
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, counts);
  std::string bytes[2];
  std::uint64_t pruned[2] = {0, 0}, comparisons[2] = {0, 0};
  for (int prune = 0; prune < 2; ++prune) {
    const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File(fmt::format("out{}.codeBTF", prune))};
    const auto doc =
        test::CompressorDocument(BlockPipeline(0.97, prune != 0) +
                                     R"(<Stages><Stage texels="25%" order="halton"/><Stage texels="rest"/></Stages>)",
                                 args);
    compress::CpuBackend cpu;
    const auto r = compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
    for (const auto& s : r.stages) pruned[prune] += s.pruned, comparisons[prune] += s.comparisons;
    bytes[prune] = Bytes(args[1]);
  }
  EXPECT_EQ(pruned[0], 0u);
  EXPECT_GT(pruned[1], 0u);
  EXPECT_EQ(comparisons[0], comparisons[1]);
  ASSERT_FALSE(bytes[0].empty());
  EXPECT_TRUE(bytes[0] == bytes[1]) << "pruning changed the codeBTF";
}

TEST(Pruning, BoundIsNeverBelowTheExactSimilarity) {
  // Random blocks, some of them scaled copies, some flat or black: the similarity a pruned pair
  // reports (its bound) must be >= what the exhaustive comparison computes, up to rounding.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const std::uint64_t samples = 9;
  const std::uint32_t channels = 3, e = samples * channels, n = 40;
  compress::Window w;
  w.samples = samples * n;
  w.texels = 1;
  w.weights = {1.0f};
  w.planes.resize(1);
  w.planes[0].channels = channels;
  w.planes[0].data.resize(samples * n * channels);
  for (auto& v : w.planes[0].data) v = unit(random);
  for (std::uint32_t c = 0; c < e; ++c) w.planes[0].data[c] = 0.4f;   // flat block
  for (std::uint32_t c = 0; c < e; ++c) w.planes[0].data[e + c] = 0;  // black block
  mlvq::NodeLayout node;
  node.planeChannels = channels;
  node.channelCount = channels;
  std::vector<compress::Task> tasks(n);
  for (std::uint32_t i = 0; i < n; ++i) tasks[i].offset = static_cast<std::uint32_t>(i * samples);
  std::vector<float> candidates(std::size_t{n} * e);
  for (std::size_t i = 0; i < candidates.size(); ++i)
    candidates[i] = (i / e) % 3 == 0 ? 0.5f * w.planes[0].data[i] : unit(random);
  std::vector<std::uint32_t> which(n);
  for (std::uint32_t i = 0; i < n; ++i) which[i] = i;
  compress::CpuBackend cpu;
  for (bool scaling : {false, true}) {
    compress::CompareUnitConfig exactConfig, prunedConfig;
    exactConfig.prune = false;
    compress::SsimCompareUnit exact(exactConfig, scaling, true, cpu), pruning(prunedConfig, scaling, true, cpu);
    auto prepared = exact.Prepare(w, node, samples, tasks);
    for (std::uint32_t m = 0; m < n; ++m) {
      for (double threshold : {0.5, 0.9, 0.99}) {
        std::vector<compress::SearchResult> a(n), b(n);
        const std::span<const float> one(candidates.data() + std::size_t{m} * e, e);
        exact.Compare(*prepared, which, one, 1, 0, threshold, true, a);
        pruning.Compare(*prepared, which, one, 1, 0, threshold, true, b);
        for (std::uint32_t i = 0; i < n; ++i) {
          EXPECT_GE(b[i].bestSimilarity, a[i].bestSimilarity - 1e-5f) << "task " << i << " candidate " << m;
          // Decisions agree: the pair reaches the threshold in both or in neither.
          EXPECT_EQ(a[i].first == compress::SearchResult::kNone, b[i].first == compress::SearchResult::kNone);
        }
      }
    }
    EXPECT_GT(pruning.Pruned(), 0u);
  }
}

}  // namespace
}  // namespace btf
