// Hard cases of the baseline: constant texels (zero variance), a black material, one texel, K
// above the data's rank or above min(texels, samples), HDR over 1e-4..1e4, and byte budgets.
#include "pca_test_data.h"

#include "btfcut/errors.h"
#include "btfcut/formats/pca_btf.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 3, 4};

void ExpectFinite(const std::vector<float>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) ASSERT_TRUE(std::isfinite(values[i])) << "value " << i;
}

TEST(PcaHardCases, ConstantTexelsHaveZeroVarianceAndDecodeToTheirValue) {
  test::TempDir dir;
  const format::OnionBtfHeader h = test::TinyOnionHeader(4, 4, kCounts);
  // Every texel the same angular function: the centred matrix is 0, every component is empty.
  std::vector<float> values = test::LowRankValues(h, 0, 0.2f, 0.7f);
  test::WriteOnion(dir.File("c.onionBTF"), h, values);
  pca::CompressOptions o;
  o.components = {3};
  const pca::CompressResult r = test::CompressFile(dir.File("c.onionBTF"), dir.File("c.pcaBTF"), o);
  for (double e : r.retainedEnergy) EXPECT_EQ(e, 1.0);
  const std::vector<float> decoded = test::DecodeAll(dir.File("c.pcaBTF"));
  ExpectFinite(decoded);
  // Only the mean's 8-bit step remains: half a step (each YCbCr channel's range < 0.5, so
  // < 0.5 / 510) through the inverse transform, whose rows sum to at most 1.164 + 2.017 = 3.2:
  // 3.2 x 0.5 / 510 = 3.1e-3.
  EXPECT_LT(test::MaxAbs(decoded, values), 3.2e-3);
}

TEST(PcaHardCases, BlackMaterialStaysBlackAndFinite) {
  test::TempDir dir;
  for (bool hdr : {false, true}) {
    const format::OnionBtfHeader h = test::TinyOnionHeader(3, 3, kCounts, 3, hdr);
    const std::vector<float> values(h.ValuesPerTexel() * h.material.TexelCount(), 0.0f);
    test::WriteOnion(dir.File("b.onionBTF"), h, values);
    pca::CompressOptions o;
    o.components = {2};  // YCbCr for LDR, LogLuv (log of 0 clamped to 2^-64) for HDR
    test::CompressFile(dir.File("b.onionBTF"), dir.File("b.pcaBTF"), o);
    const std::vector<float> decoded = test::DecodeAll(dir.File("b.pcaBTF"));
    ExpectFinite(decoded);
    // YCbCr's offsets (16/255, 128/255) are constants: exactly representable as a constant mean.
    EXPECT_LT(test::MaxAbs(decoded, values), 1e-6) << (hdr ? "hdr" : "ldr");
  }
}

TEST(PcaHardCases, OneTexel) {
  test::TempDir dir;
  pca::CompressOptions o;
  o.components = {1};  // min(texels, samples) = 1; the centred 1-row matrix is 0
  o.bits = 16;
  const std::vector<float> values =
      test::WriteAndCompress(dir.Path(), test::TinyOnionHeader(1, 1, kCounts), 1, 0.0f, 1.0f, o);
  const std::vector<float> decoded = test::DecodeAll(dir.File("m.pcaBTF"));
  ExpectFinite(decoded);
  EXPECT_LT(test::MaxAbs(decoded, values), 1e-4);  // the 16-bit mean alone
  o.components = {2};
  try {
    test::CompressFile(dir.File("m.onionBTF"), dir.File("two.pcaBTF"), o);
    ADD_FAILURE() << "K = 2 on one texel was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("min(texels, samples)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("two.pcaBTF")));
}

TEST(PcaHardCases, KAboveTheRankIsExactAndFinite) {
  test::TempDir dir;
  pca::CompressOptions o;
  o.components = {9};
  o.bits = 16;
  o.transform = "none";
  const std::vector<float> values =
      test::WriteAndCompress(dir.Path(), test::TinyOnionHeader(5, 4, kCounts), 2, 0.0f, 1.0f, o);
  const format::PcaBtf pca = format::ReadPcaBtf(dir.File("m.pcaBTF"));
  for (const auto& c : pca.channels) {
    EXPECT_EQ(c.components, 9u);
    for (const auto& range : c.ranges) EXPECT_TRUE(std::isfinite(range.minimum) && std::isfinite(range.maximum));
  }
  const std::vector<float> decoded = test::DecodeAll(dir.File("m.pcaBTF"));
  ExpectFinite(decoded);
  EXPECT_LT(test::Rmse(decoded, values), 1e-4);
}

TEST(PcaHardCases, HdrOverEightDecadesStaysFiniteAndRelativelyAccurate) {
  test::TempDir dir;
  const format::OnionBtfHeader h = test::TinyOnionHeader(4, 4, kCounts, 3, true);
  // Log-uniform values in 1e-4..1e4, grey per sample (so the data have low rank in log space).
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const std::uint64_t samples = h.discretization.ValuesPerChannel();
  std::vector<double> perSample(samples), perTexel(h.material.TexelCount());
  for (double& v : perSample) v = u(rng) * 0.8;
  for (double& v : perTexel) v = u(rng) * 0.2;
  std::vector<float> values(h.ValuesPerTexel() * h.material.TexelCount());
  for (std::uint64_t t = 0; t < perTexel.size(); ++t) {
    for (std::uint64_t s = 0; s < samples; ++s) {
      for (int c = 0; c < 3; ++c)
        values[(t * samples + s) * 3 + c] = static_cast<float>(std::pow(10.0, perSample[s] + perTexel[t]));
    }
  }
  test::WriteOnion(dir.File("h.onionBTF"), h, values);
  pca::CompressOptions o;
  o.components = {2, 0, 0};  // LogLuv: log luminance has rank 1 here; chromaticity is constant
  o.bits = 16;
  test::CompressFile(dir.File("h.onionBTF"), dir.File("h.pcaBTF"), o);
  const std::vector<float> decoded = test::DecodeAll(dir.File("h.pcaBTF"));
  ExpectFinite(decoded);
  // LogLuv's L spans ~27 stops in 1/256 per stop: a 16-bit step of L's range is 1e-4 stops;
  // with the refit, relative errors stay below 1 % (measured ~0.1 %).
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(decoded[i] / values[i]) - 1.0));
  EXPECT_LT(worst, 1e-2);
}

TEST(PcaHardCases, SparseHdrLightUnderLogLuvStaysInsideTheInputRange) {
  test::TempDir dir;
  const format::OnionBtfHeader h = test::TinyOnionHeader(4, 4, kCounts, 3, true);
  // Light at 30 % of the samples, black elsewhere, whose log luminance (2^-64) is far below the
  // lit values': a rank-1 fit in log space over- and undershoots by stops, and exp2 turns that
  // into values above the brightest input (here +10 % without the clamp to the input's range; on
  // the synthesized grazing material, data/materials/hard/grazing.xml, 1e4 x).
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0.5f, 20.0f);
  std::bernoulli_distribution lit(0.3);
  const std::uint64_t samples = h.discretization.ValuesPerChannel();
  std::vector<float> values(h.ValuesPerTexel() * h.material.TexelCount(), 0.0f);
  float brightest = 0;
  for (std::uint64_t t = 0; t < h.material.TexelCount(); ++t) {
    for (std::uint64_t s = 0; s < samples; ++s) {
      if (!lit(rng)) continue;
      const float v = u(rng);
      brightest = std::max(brightest, v);
      for (int c = 0; c < 3; ++c) values[(t * samples + s) * 3 + c] = v;
    }
  }
  test::WriteOnion(dir.File("s.onionBTF"), h, values);
  pca::CompressOptions o;
  o.components = {1};
  o.transform = "logluv";
  test::CompressFile(dir.File("s.onionBTF"), dir.File("s.pcaBTF"), o);
  const std::vector<float> decoded = test::DecodeAll(dir.File("s.pcaBTF"));
  ExpectFinite(decoded);
  // Luminance clamped to the input's: grey stays grey, so every channel <= the brightest value
  // up to the LogLuv round trip and the 8-bit range (1 %).
  for (std::size_t i = 0; i < decoded.size(); ++i) ASSERT_LE(decoded[i], 1.01f * brightest) << i;
}

TEST(PcaHardCases, ByteBudgetsAreMetOrRefused) {
  test::TempDir dir;
  const format::OnionBtfHeader h = test::TinyOnionHeader(6, 6, kCounts);
  test::WriteOnion(dir.File("m.onionBTF"), h, test::LowRankValues(h, 6, 0.0f, 1.0f));
  pca::CompressOptions o;
  o.components = {};
  o.targetBytes = 2000;
  const pca::CompressResult r = test::CompressFile(dir.File("m.onionBTF"), dir.File("m.pcaBTF"), o);
  EXPECT_LE(r.fileBytes, 2000u);
  EXPECT_EQ(std::filesystem::file_size(dir.File("m.pcaBTF")), r.fileBytes);
  // One more component would not fit: the budget is used up to less than a component's cost
  // ((144 samples + 36 texels) codes + 16 bytes of ranges).
  EXPECT_GT(r.fileBytes + 196, 2000u);
  std::uint32_t total = 0;
  for (std::uint32_t k : r.components) total += k;
  EXPECT_GT(total, 0u);
  o.targetBytes = 100;  // below the means alone
  EXPECT_THROW(test::CompressFile(dir.File("m.onionBTF"), dir.File("small.pcaBTF"), o), UsageError);
}

}  // namespace
}  // namespace btf
