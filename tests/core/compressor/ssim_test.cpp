// The SSIM compare units on hand-computed cases: how the window enters (centre replaced by the
// candidate, weighted moments, Eq. 3.3), block averaging, scaling, the degenerate cases.
#include "compress/compare_unit.h"

#include "common/mlvq_ssim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace btf::compress {
namespace {

// A window of `values.size() / samples` texels of one channel, `samples` angular samples each.
Window MakeWindow(const std::vector<float>& weights, std::uint32_t centre, std::uint64_t samples,
                  const std::vector<float>& values) {
  Window w;
  w.samples = samples;
  w.texels = static_cast<std::uint32_t>(weights.size());
  w.centre = centre;
  w.weights = weights;
  w.planes.resize(1);
  w.planes[0].channels = 1;
  w.planes[0].data = values;
  return w;
}

mlvq::NodeLayout OneChannel() {
  mlvq::NodeLayout n;
  n.planeChannels = 1;
  n.channelCount = 1;
  return n;
}

SearchResult CompareOne(CompareUnit& unit, const Window& w, std::uint64_t samples, const std::vector<float>& candidate) {
  const Task task[1] = {{0}};
  auto prepared = unit.Prepare(w, OneChannel(), samples, task);
  std::vector<SearchResult> results(1);
  const std::uint32_t which[1] = {0};
  unit.Compare(*prepared, which, candidate, 1, 0, 0.0, false, results);
  return results[0];
}

TEST(Ssim, OneTexelWindowIsTheLuminanceTerm) {
  // (2xy + C1) / (x^2 + y^2 + C1) with x = 0.5, y = 0.25, C1 = 1e-4: 0.2501 / 0.3126.
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, cpu);
  const Window w = MakeWindow({1.0f}, 0, 1, {0.5f});
  EXPECT_NEAR(CompareOne(unit, w, 1, {0.25f}).bestSimilarity, 0.2501 / 0.3126, 1e-6);
}

TEST(Ssim, TheCandidateReplacesTheCentreOfTheWeightedWindow) {
  // Window X = (0.2, 0.6, 0.4), weights (0.25, 0.5, 0.25), centre 1, candidate 0.3, so
  // Y = (0.2, 0.3, 0.4): mu_x 0.45, mu_y 0.30, sigma_x^2 0.0275, sigma_y^2 0.005, sigma_xy 0.005,
  // SSIM = (0.27 + 1e-4)(0.01 + 9e-4) / ((0.2025 + 0.09 + 1e-4)(0.0325 + 9e-4)) = 0.3012522.
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, cpu);
  const Window w = MakeWindow({0.25f, 0.5f, 0.25f}, 1, 1, {0.2f, 0.6f, 0.4f});
  EXPECT_NEAR(CompareOne(unit, w, 1, {0.3f}).bestSimilarity, 0.3012522, 2e-6);
  // The original centre value is a perfect match.
  EXPECT_NEAR(CompareOne(unit, w, 1, {0.6f}).bestSimilarity, 1.0, 1e-6);
}

TEST(Ssim, BlockSimilarityIsTheMeanOverSamples) {
  // Two samples, 1x1 window: the mean of (2xy+C1)/(x^2+y^2+C1) for (0.5, 0.25) and (0.4, 0.4).
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, cpu);
  const Window w = MakeWindow({1.0f}, 0, 2, {0.5f, 0.4f});
  EXPECT_NEAR(CompareOne(unit, w, 2, {0.25f, 0.4f}).bestSimilarity, (0.2501 / 0.3126 + 1.0) / 2, 1e-6);
}

TEST(Ssim, MatchesABruteForceWindowOnRandomData) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<float> weights(9), x(9 * 4);
  float sum = 0;
  for (int t = 0; t < 9; ++t) sum += weights[t] = static_cast<float>(std::exp(-((t % 3 - 1) * (t % 3 - 1) + (t / 3 - 1) * (t / 3 - 1)) / 4.5));
  for (auto& w : weights) w /= sum;
  for (auto& v : x) v = value(random);
  std::vector<float> y(4);
  for (auto& v : y) v = value(random);
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, cpu);
  const Window w = MakeWindow(weights, 4, 4, x);
  double expected = 0;
  for (int s = 0; s < 4; ++s) {
    double mx = 0, my = 0;
    for (int t = 0; t < 9; ++t) {
      mx += weights[t] * double(x[t * 4 + s]);
      my += weights[t] * double(t == 4 ? y[s] : x[t * 4 + s]);
    }
    double vx = 0, vy = 0, cxy = 0;
    for (int t = 0; t < 9; ++t) {
      const double dx = x[t * 4 + s] - mx, dy = (t == 4 ? y[s] : x[t * 4 + s]) - my;
      vx += weights[t] * dx * dx;
      vy += weights[t] * dy * dy;
      cxy += weights[t] * dx * dy;
    }
    expected += (2 * mx * my + 1e-4) * (2 * cxy + 9e-4) / ((mx * mx + my * my + 1e-4) * (vx + vy + 9e-4)) / 4;
  }
  EXPECT_NEAR(CompareOne(unit, w, 4, y).bestSimilarity, expected, 1e-5);
}

TEST(Ssim, ScalingMatchesUpToScale) {
  CpuBackend cpu;
  SsimCompareUnit plain(CompareUnitConfig{}, false, cpu), scaled(CompareUnitConfig{}, true, cpu);
  const Window w = MakeWindow({0.25f, 0.5f, 0.25f}, 1, 2, {0.2f, 0.3f, 0.6f, 0.2f, 0.4f, 0.1f});
  const std::vector<float> twice = {1.2f, 0.4f};  // 2x the centre texel
  const SearchResult r = CompareOne(scaled, w, 2, twice);
  EXPECT_NEAR(r.bestScale, 0.5, 1e-6);
  EXPECT_NEAR(r.bestSimilarity, 1.0, 1e-6);
  EXPECT_LT(CompareOne(plain, w, 2, twice).bestSimilarity, 0.9);
}

TEST(Ssim, DegenerateBlocksGiveFiniteValues) {
  CpuBackend cpu;
  SsimCompareUnit plain(CompareUnitConfig{}, false, cpu), scaled(CompareUnitConfig{}, true, cpu);
  const Window black = MakeWindow({0.25f, 0.5f, 0.25f}, 1, 2, std::vector<float>(6, 0.0f));
  const Window flat = MakeWindow({0.25f, 0.5f, 0.25f}, 1, 2, std::vector<float>(6, 0.5f));
  // Zero variance on both sides: equal blocks are a perfect match, black included (C1, C2 > 0).
  EXPECT_NEAR(CompareOne(plain, black, 2, {0.0f, 0.0f}).bestSimilarity, 1.0, 1e-6);
  EXPECT_NEAR(CompareOne(plain, flat, 2, {0.5f, 0.5f}).bestSimilarity, 1.0, 1e-6);
  // Zero luminance under scaling: a black candidate is not scaled, a black input scales to 0.
  const SearchResult zeroCandidate = CompareOne(scaled, flat, 2, {0.0f, 0.0f});
  EXPECT_TRUE(std::isfinite(zeroCandidate.bestSimilarity));
  EXPECT_EQ(zeroCandidate.bestScale, 1.0f);
  const SearchResult blackInput = CompareOne(scaled, black, 2, {0.3f, 0.7f});
  EXPECT_EQ(blackInput.bestScale, 0.0f);
  EXPECT_NEAR(blackInput.bestSimilarity, 1.0, 1e-6);
}

TEST(Ssim, EarlyTerminationKeepsTheFirstMatch) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> value(0.1f, 0.9f);
  std::vector<float> x(9 * 16);
  for (auto& v : x) v = value(random);
  const Window w = MakeWindow(std::vector<float>(9, 1.0f / 9), 4, 16, x);
  std::vector<float> candidates(40 * 16);
  for (auto& v : candidates) v = value(random);
  // Candidate 23 is the centre texel itself.
  std::copy_n(x.begin() + 4 * 16, 16, candidates.begin() + 23 * 16);
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, true, cpu);
  const Task task[1] = {{0}};
  auto prepared = unit.Prepare(w, OneChannel(), 16, task);
  const std::uint32_t which[1] = {0};
  std::vector<SearchResult> full(1), early(1);
  unit.Compare(*prepared, which, candidates, 40, 0, 0.95, false, full);
  unit.Compare(*prepared, which, candidates, 40, 0, 0.95, true, early);
  EXPECT_EQ(full[0].first, 23u);
  EXPECT_EQ(early[0].first, 23u);
  EXPECT_EQ(early[0].best, full[0].best);
  EXPECT_NEAR(early[0].firstSimilarity, full[0].firstSimilarity, 0.0);
}

}  // namespace
}  // namespace btf::compress
