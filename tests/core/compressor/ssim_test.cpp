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

SearchResult CompareOne(CompareUnit& unit, const Window& w, std::uint64_t samples,
                        const std::vector<float>& candidate) {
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
  SsimCompareUnit unit(CompareUnitConfig{}, false, false, cpu);
  const Window w = MakeWindow({1.0f}, 0, 1, {0.5f});
  EXPECT_NEAR(CompareOne(unit, w, 1, {0.25f}).bestSimilarity, 0.2501 / 0.3126, 1e-6);
}

TEST(Ssim, TheCandidateReplacesTheCentreOfTheWeightedWindow) {
  // Window X = (0.2, 0.6, 0.4), weights (0.25, 0.5, 0.25), centre 1, candidate 0.3, so
  // Y = (0.2, 0.3, 0.4): mu_x 0.45, mu_y 0.30, sigma_x^2 0.0275, sigma_y^2 0.005, sigma_xy 0.005,
  // SSIM = (0.27 + 1e-4)(0.01 + 9e-4) / ((0.2025 + 0.09 + 1e-4)(0.0325 + 9e-4)) = 0.3012522.
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, false, cpu);
  const Window w = MakeWindow({0.25f, 0.5f, 0.25f}, 1, 1, {0.2f, 0.6f, 0.4f});
  EXPECT_NEAR(CompareOne(unit, w, 1, {0.3f}).bestSimilarity, 0.3012522, 2e-6);
  // The original centre value is a perfect match.
  EXPECT_NEAR(CompareOne(unit, w, 1, {0.6f}).bestSimilarity, 1.0, 1e-6);
}

TEST(Ssim, BlockSimilarityIsTheMeanOverSamples) {
  // Two samples, 1x1 window: the mean of (2xy+C1)/(x^2+y^2+C1) for (0.5, 0.25) and (0.4, 0.4).
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, false, cpu);
  const Window w = MakeWindow({1.0f}, 0, 2, {0.5f, 0.4f});
  EXPECT_NEAR(CompareOne(unit, w, 2, {0.25f, 0.4f}).bestSimilarity, (0.2501 / 0.3126 + 1.0) / 2, 1e-6);
}

TEST(Ssim, MatchesABruteForceWindowOnRandomData) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<float> weights(9), x(9 * 4);
  float sum = 0;
  for (int t = 0; t < 9; ++t)
    sum += weights[t] = static_cast<float>(std::exp(-((t % 3 - 1) * (t % 3 - 1) + (t / 3 - 1) * (t / 3 - 1)) / 4.5));
  for (auto& w : weights) w /= sum;
  for (auto& v : x) v = value(random);
  std::vector<float> y(4);
  for (auto& v : y) v = value(random);
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, false, cpu);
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
  SsimCompareUnit plain(CompareUnitConfig{}, false, false, cpu), scaled(CompareUnitConfig{}, true, false, cpu);
  const Window w = MakeWindow({0.25f, 0.5f, 0.25f}, 1, 2, {0.2f, 0.3f, 0.6f, 0.2f, 0.4f, 0.1f});
  const std::vector<float> twice = {1.2f, 0.4f};  // 2x the centre texel
  const SearchResult r = CompareOne(scaled, w, 2, twice);
  EXPECT_NEAR(r.bestScale, 0.5, 1e-6);
  EXPECT_NEAR(r.bestSimilarity, 1.0, 1e-6);
  EXPECT_LT(CompareOne(plain, w, 2, twice).bestSimilarity, 0.9);
}

TEST(Ssim, DegenerateBlocksGiveFiniteValues) {
  CpuBackend cpu;
  SsimCompareUnit plain(CompareUnitConfig{}, false, false, cpu), scaled(CompareUnitConfig{}, true, false, cpu);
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
  SsimCompareUnit unit(CompareUnitConfig{}, true, false, cpu);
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

TEST(BlockSsim, IsEq33OverTheBlocksOwnSamples) {
  // x = (0.2, 0.4, 0.6), y = (0.3, 0.3, 0.6): mu_x = mu_y = 0.4 (luminance term 1),
  // sigma_x^2 0.08/3, sigma_y^2 0.06/3, sigma_xy 0.06/3; SSIM = (0.04 + 9e-4) / (0.14/3 + 9e-4).
  // The window's other texels must not matter: a 2-texel window whose neighbour is far off.
  CpuBackend cpu;
  SsimCompareUnit unit(CompareUnitConfig{}, false, true, cpu);
  const Window w = MakeWindow({0.5f, 0.5f}, 0, 3, {0.2f, 0.4f, 0.6f, 9.0f, 9.0f, 9.0f});
  const double expected = (0.04 + 9e-4) / (0.14 / 3 + 9e-4);
  EXPECT_NEAR(CompareOne(unit, w, 3, {0.3f, 0.3f, 0.6f}).bestSimilarity, expected, 2e-6);
  EXPECT_NEAR(CompareOne(unit, w, 3, {0.2f, 0.4f, 0.6f}).bestSimilarity, 1.0, 1e-6);
  EXPECT_EQ(unit.Type(), "BlockSSIM");
}

TEST(BlockSsim, IsFarMoreSensitiveThanTheWindowToTheCentre) {
  // The measurement behind the default compare unit (docs/compressor.md): an 11x11 window of
  // sigma 1.5 gives the centre texel weight 0.071, so over a textured neighbourhood (a texel
  // checkerboard of 0.1 and 0.9) a flat candidate (all 0.5) for a strongly varying centre block
  // still scores above 0.9: the neighbours carry the window's variance. The block unit rejects it.
  std::vector<std::uint64_t> texels;
  std::uint32_t centre = 0;
  const std::vector<float> weights = WindowWeights(5, 5, 11, 11, 11, 1.5, texels, centre);
  const std::uint64_t samples = 8;
  std::vector<float> values(weights.size() * samples), candidate(samples, 0.5f);
  for (std::size_t t = 0; t < weights.size(); ++t) {
    const bool odd = (texels[t] % 11 + texels[t] / 11) % 2 != 0;
    for (std::uint64_t s = 0; s < samples; ++s) values[t * samples + s] = odd ? 0.9f : 0.1f;
  }
  for (std::uint64_t s = 0; s < samples; ++s) values[centre * samples + s] = s % 2 ? 0.8f : 0.2f;
  const Window w = MakeWindow(weights, centre, samples, values);
  CpuBackend cpu;
  SsimCompareUnit window(CompareUnitConfig{}, false, false, cpu), block(CompareUnitConfig{}, false, true, cpu);
  EXPECT_NEAR(weights[centre], 0.0707, 5e-4);
  EXPECT_GT(CompareOne(window, w, samples, candidate).bestSimilarity, 0.9);
  EXPECT_LT(CompareOne(block, w, samples, candidate).bestSimilarity, 0.05);
}

TEST(BlockSsim, ConstantBlocksAndScalingStayFinite) {
  CpuBackend cpu;
  SsimCompareUnit scaled(CompareUnitConfig{}, true, true, cpu);
  const Window flat = MakeWindow({1.0f}, 0, 4, {0.3f, 0.3f, 0.3f, 0.3f});
  // Zero variance on both sides: C2/C2, and the scaled candidate has the input's level.
  const SearchResult r = CompareOne(scaled, flat, 4, {0.6f, 0.6f, 0.6f, 0.6f});
  EXPECT_NEAR(r.bestSimilarity, 1.0, 1e-6);
  EXPECT_NEAR(r.bestScale, 0.5, 1e-6);
  // A zero candidate cannot be scaled (coefficient 1) and a black input block is finite too.
  EXPECT_TRUE(std::isfinite(CompareOne(scaled, flat, 4, {0, 0, 0, 0}).bestSimilarity));
  const Window black = MakeWindow({1.0f}, 0, 4, {0, 0, 0, 0});
  EXPECT_TRUE(std::isfinite(CompareOne(scaled, black, 4, {0.1f, 0.2f, 0, 0}).bestSimilarity));
}

// The square-root domain (range="auto" on the levels above an HDR input's LogLuv transform,
// compare_range.h): a candidate a quarter of the input in linear matches with the linear
// coefficient 4 (2 on square roots, squared), and errors in dark samples weigh more than at the
// peak, where the stored domain ranks them the other way (values from 0.01 to 16, as an HDR
// block spans; the SSIMs are hand-checked: stored 0.99999 / 0.99804, square roots 0.99814 / 0.99956).
TEST(BlockSsim, SquareRootDomainScalesInLinearAndWeighsTheDarkSamples) {
  CpuBackend cpu;
  CompareUnitConfig roots;
  roots.domain = CompareDomain::kSquareRoot;
  const std::vector<float> x = {0.01f, 0.02f, 0.5f, 1.0f, 4.0f, 16.0f};
  const Window w = MakeWindow({1.0f}, 0, 6, x);
  SsimCompareUnit scaled(roots, true, true, cpu);
  std::vector<float> quarter = x;
  for (float& v : quarter) v /= 4;
  const SearchResult q = CompareOne(scaled, w, 6, quarter);
  EXPECT_NEAR(q.bestScale, 4.0, 1e-5);  // float sums of square roots: 1e-5 relative
  EXPECT_NEAR(q.bestSimilarity, 1.0, 1e-6);

  std::vector<float> dark = x, peak = x;
  dark[0] = 0.06f;
  dark[1] = 0.0f;
  peak[5] = 16.8f;
  SsimCompareUnit rootsPlain(roots, false, true, cpu), storedPlain(CompareUnitConfig{}, false, true, cpu);
  EXPECT_LT(CompareOne(rootsPlain, w, 6, dark).bestSimilarity, CompareOne(rootsPlain, w, 6, peak).bestSimilarity);
  EXPECT_GT(CompareOne(storedPlain, w, 6, dark).bestSimilarity, CompareOne(storedPlain, w, 6, peak).bestSimilarity);
}

}  // namespace
}  // namespace btf::compress
