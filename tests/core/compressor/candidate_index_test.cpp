// The candidate index: its descriptor distance tracks 1 - block SSIM near matches, it finds exact
// and scaled copies first, it does not depend on how rows were grouped into Add calls (stateBTF
// resumes rebuild it), hard blocks stay finite, and end to end it keeps ratio and quality of the
// exhaustive search with far fewer comparisons.
#include "compress/candidate_index.h"
#include "compress/compressor.h"

#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace btf {
namespace {

constexpr double kC1 = 1e-4, kC2 = 9e-4;  // (0.01 L)^2, (0.03 L)^2 with L = 1, as the bundled units

// Block SSIM (per channel Eq. 3.3 over the block's samples, mean over channels) in double: the
// metric the index approximates, independent of the code under test.
double BlockSsim(const std::vector<float>& x, const std::vector<float>& y, std::uint64_t n, std::uint32_t k) {
  double total = 0;
  for (std::uint32_t c = 0; c < k; ++c) {
    double mx = 0, my = 0;
    for (std::uint64_t s = 0; s < n; ++s) mx += x[s * k + c], my += y[s * k + c];
    mx /= n, my /= n;
    double vx = 0, vy = 0, cxy = 0;
    for (std::uint64_t s = 0; s < n; ++s) {
      vx += (x[s * k + c] - mx) * (x[s * k + c] - mx);
      vy += (y[s * k + c] - my) * (y[s * k + c] - my);
      cxy += (x[s * k + c] - mx) * (y[s * k + c] - my);
    }
    vx /= n, vy /= n, cxy /= n;
    total += (2 * mx * my + kC1) * (2 * cxy + kC2) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
  }
  return total / k;
}

double SquaredDistance(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

std::vector<float> RandomBlock(std::mt19937& random, std::size_t size, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<float> b(size);
  for (float& v : b) v = u(random);
  return b;
}

TEST(CandidateIndex, DescriptorDistanceTracksOneMinusSsimNearMatches) {
  // Near copies (noise of 1..7 % of the signal). The descriptor is a ranking proxy, the exact SSIM
  // decides. Without projection (8 x 3 values) the squared descriptor distance is 1 - SSIM up to
  // the first-order (equal variance, equal mean) approximations: measured within a factor 1.7,
  // asserted within 2. Projected (121 x 3 -> 32 + 3) it also carries the random projection's
  // spread, sqrt(2 / 32) = 25 % of the squared distance per pair: asserted within a factor 4, and
  // the median ratio within 25 % of 1.
  std::mt19937 random(3);
  for (const std::uint64_t samples : {std::uint64_t{8}, std::uint64_t{121}}) {
    const std::uint32_t k = 3;
    const bool projected = samples * k > 32;
    compress::CandidateIndexConfig config;
    config.dimensions = 32;
    compress::CandidateIndex index(samples, k, false, kC1, kC2, config, 1);
    std::vector<float> dx(index.Dimensions()), dy(index.Dimensions());
    std::vector<double> ratios;
    for (int trial = 0; trial < 80; ++trial) {
      const auto x = RandomBlock(random, samples * k, 0.2f, 0.8f);
      std::normal_distribution<float> noise(0.0f, 0.01f + 0.006f * static_cast<float>(trial % 10));
      std::vector<float> y = x;
      for (float& v : y) v += noise(random);
      index.Describe(x.data(), dx.data());
      index.Describe(y.data(), dy.data());
      const double gap = 1 - BlockSsim(x, y, samples, k);
      if (gap < 1e-3) continue;  // below float noise of the comparison itself
      const double ratio = SquaredDistance(dx, dy) / gap;
      EXPECT_GT(ratio, projected ? 1 / 4.0 : 1 / 2.0) << "samples " << samples << " trial " << trial;
      EXPECT_LT(ratio, projected ? 4.0 : 2.0) << "samples " << samples << " trial " << trial;
      ratios.push_back(ratio);
    }
    ASSERT_GT(ratios.size(), 60u);
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    EXPECT_NEAR(ratios[ratios.size() / 2], 1.0, 0.25) << "samples " << samples;
  }
}

TEST(CandidateIndex, FindsExactAndScaledCopiesFirst) {
  std::mt19937 random(5);
  const std::uint64_t samples = 121;
  const std::uint32_t k = 3;
  for (const bool scaling : {false, true}) {
    compress::CandidateIndex index(samples, k, scaling, kC1, kC2, {}, 2);
    std::vector<std::vector<float>> rows;
    for (int r = 0; r < 500; ++r) rows.push_back(RandomBlock(random, samples * k, 0.0f, 1.0f));
    for (const auto& r : rows) index.Add(r, 1);
    ASSERT_EQ(index.Rows(), 500u);
    std::vector<std::uint32_t> nearest;
    for (const std::uint32_t target : {0u, 17u, 250u, 499u}) {
      std::vector<float> query = rows[target];
      if (scaling) {
        for (float& v : query) v *= 3.7f;  // the scaling modifier makes this a perfect match
      }
      index.Nearest(query, 8, nearest);
      ASSERT_FALSE(nearest.empty());
      EXPECT_EQ(nearest[0], target) << (scaling ? "scaled" : "exact") << " copy of row " << target;
    }
  }
}

TEST(CandidateIndex, DependsOnTheRowsNotOnHowTheyWereAdded) {
  // A resumed run adds all rows of the snapshot at once, the original run added them as they
  // came: every query must then return the same rows in the same order.
  std::mt19937 random(9);
  const std::uint64_t samples = 40;
  const std::uint32_t k = 2;
  std::vector<float> all;
  const std::uint32_t count = 700;  // crosses several rebuilds (each time the rows double)
  for (std::uint32_t r = 0; r < count; ++r) {
    const auto b = RandomBlock(random, samples * k, 0.0f, 1.0f);
    all.insert(all.end(), b.begin(), b.end());
  }
  compress::CandidateIndex oneByOne(samples, k, true, kC1, kC2, {}, 11), inGroups(samples, k, true, kC1, kC2, {}, 11);
  for (std::uint32_t r = 0; r < count; ++r) oneByOne.Add(std::span<const float>(all).subspan(r * samples * k), 1);
  for (std::uint32_t r = 0; r < count;) {
    const std::uint32_t n = std::min(count - r, 1 + r % 97);
    inGroups.Add(std::span<const float>(all).subspan(r * samples * k), n);
    r += n;
  }
  std::vector<std::uint32_t> a, b;
  for (int q = 0; q < 50; ++q) {
    const auto query = RandomBlock(random, samples * k, 0.0f, 1.0f);
    oneByOne.Nearest(query, 16, a);
    inGroups.Nearest(query, 16, b);
    EXPECT_EQ(a, b) << "query " << q;
  }
}

TEST(CandidateIndex, HardBlocksStayFiniteAndFewRowsReturnAll) {
  const std::uint64_t samples = 50;
  const std::uint32_t k = 3;
  for (const bool scaling : {false, true}) {
    compress::CandidateIndex index(samples, k, scaling, kC1, kC2, {}, 4);
    const std::vector<float> black(samples * k, 0.0f), flat(samples * k, 0.3f), hdr = [&] {
      std::vector<float> v(samples * k);
      for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = static_cast<float>(std::pow(10.0, -4.0 + 8.0 * (i % 17) / 16.0));
      return v;
    }();
    std::vector<float> d(index.Dimensions());
    for (const auto* block : {&black, &flat, &hdr}) {
      index.Describe(block->data(), d.data());
      for (const float v : d) ASSERT_TRUE(std::isfinite(v));
      index.Add(*block, 1);
    }
    std::vector<std::uint32_t> nearest;
    index.Nearest(flat, 16, nearest);
    ASSERT_EQ(nearest.size(), 3u);  // k larger than the rows: every row, nearest first
    EXPECT_EQ(nearest[0], 1u);
    index.Nearest(black, 1, nearest);
    ASSERT_EQ(nearest.size(), 1u);
    EXPECT_EQ(nearest[0], 0u);
  }
  compress::CandidateIndex empty(samples, k, false, kC1, kC2, {}, 4);
  std::vector<std::uint32_t> none = {7};
  empty.Nearest(std::vector<float>(samples * k, 0.5f), 4, none);
  EXPECT_TRUE(none.empty());
}

// squareRoot: the index describes a linear block by its signed square roots, exactly as a plain
// index describes the roots themselves (the compare unit's kSquareRoot domain), black and
// negative values included.
TEST(CandidateIndex, SquareRootIndexDescribesTheRoots) {
  const std::uint64_t samples = 300;  // projected (300 x 3 values > the 32 dimensions)
  const std::uint32_t k = 3;
  std::mt19937 random(11);
  std::vector<float> linear = RandomBlock(random, samples * k, 0.0f, 1e4f), roots(linear.size());
  linear[0] = 0.0f;
  linear[1] = -4.0f;
  for (std::size_t i = 0; i < linear.size(); ++i)
    roots[i] = linear[i] < 0 ? -std::sqrt(-linear[i]) : std::sqrt(linear[i]);
  const compress::CandidateIndex squareRoot(samples, k, true, kC1, kC2, {}, 4, true),
      plain(samples, k, true, kC1, kC2, {}, 4);
  std::vector<float> a(squareRoot.Dimensions()), b(plain.Dimensions()), c(plain.Dimensions());
  squareRoot.Describe(linear.data(), a.data());
  plain.Describe(roots.data(), b.data());
  plain.Describe(linear.data(), c.data());
  EXPECT_EQ(a, b);
  EXPECT_GT(SquaredDistance(a, c), 1e-3);  // and the transform is not the identity
}

std::string IndexedPipeline(bool index) {
  return test::BlockHfm10Pipeline(0.97, index ? " index=\"true\" candidates=\"3\"" : " index=\"false\"");
}

TEST(CandidateIndex, KeepsRatioAndQualityOfTheExhaustiveSearchWithFewerComparisons) {
  test::TempDir dir;
  const std::uint32_t counts[4] = {4, 3, 5, 5};
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 12, 12, counts);
  compress::CompressionResult result[2];
  for (int index = 0; index < 2; ++index) {
    const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File(fmt::format("out{}.codeBTF", index))};
    const auto doc = test::CompressorDocument(
        IndexedPipeline(index != 0) + R"(<Stages><Stage texels="10%" order="halton"/><Stage texels="rest"/></Stages>)",
        args);
    compress::CpuBackend cpu;
    result[index] = compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
  }
  const auto comparisons = [](const compress::CompressionResult& r) {
    std::uint64_t total = 0;
    for (const auto& s : r.stages) total += s.comparisons;
    return total;
  };
  // Measured on the default material (docs/compressor.md): ratio within 1 %, quality equal. Here,
  // a tiny synthetic input whose codebooks hold ~10 rows, so 3 candidates make the index choose:
  // allow 10 % of ratio and 0.01 of mean SSIM.
  EXPECT_GT(result[1].ratio, 0.9 * result[0].ratio);
  EXPECT_GT(result[1].meanSsim, result[0].meanSsim - 0.01);
  EXPECT_LT(comparisons(result[1]), comparisons(result[0]));
  EXPECT_TRUE(std::isfinite(result[1].relativeRmse));
}

}  // namespace
}  // namespace btf
