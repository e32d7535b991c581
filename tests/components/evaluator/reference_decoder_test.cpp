// The decode reference (library/btfcut/mlvq/reference_decoder.h): its one-query walk and its
// whole-texel walk give the same value at every grid sample, on every pipeline layout the tests
// compress and on both golden files (the rotated and mirrored tokens: modifiers_test.cpp).
#include "fixtures.h"

#include "btfcut/mlvq/reference_decoder.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace btf {
namespace {

TEST(ReferenceDecoder, PointAndTexelDecodingAgreeOnTheValidationAndHdrPipelines) {
  // 8 x 8 texels x the test grid x 3 channels x 3 modes: the count shows the loop ran.
  EXPECT_GT(
      test::ExpectPointDecoderEqualsTexelDecoder(test::CompressedFile("hfm10", test::Hfm10Pipeline(0.95)).codePath),
      100'000u);
  test::ExpectPointDecoderEqualsTexelDecoder(
      test::CompressedFile("hdr", test::Hfm10Pipeline(0.95, 1.0 / 256), 4, 3, true).codePath);
}

TEST(ReferenceDecoder, PointAndTexelDecodingAgreeOnEverySplitLayout) {
  for (int splits = 0; splits < 4; ++splits) {
    SCOPED_TRACE(splits);
    test::ExpectPointDecoderEqualsTexelDecoder(
        test::CompressedFile(fmt::format("split{}", splits), test::SplitLayoutPipeline(splits), 4).codePath);
  }
}

TEST(ReferenceDecoder, PointAndTexelDecodingAgreeOnTheGoldenFiles) {
  for (const char* name : {"ldr_hfm10.codeBTF", "hdr_hfm10.codeBTF"}) {
    SCOPED_TRACE(name);
    test::ExpectPointDecoderEqualsTexelDecoder(std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/" + name);
  }
}

// The thesis (6.4.3) interpolates each node's values in that node's own space; for LogLuv that
// blends log-luminance (a geometric mean) and darkens HDR renders. The reference blends the
// corners below a LogLuv transform in linear RGB instead: a 4D query at taps between samples must
// give the multilinear blend of the linear sample values the texel decoder gives.
TEST(ReferenceDecoder, LogLuvIsBlendedInLinearRgbNotInLogLuminance) {
  const std::string path = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/hdr_hfm10.codeBTF";
  const format::CodeBtf code = format::ReadCodeBtf(path);
  ASSERT_TRUE(std::any_of(code.pipeline.nodes.begin(), code.pipeline.nodes.end(), mlvq::BlendsAfterInverse));
  const std::vector<mlvq::Codebook> books = format::UnpackCodebooks(path, code);
  std::uint32_t counts[mlvq::kDimensions];
  code.Counts(counts);
  mlvq::TexelDecoder texels(code, path);
  const mlvq::PointDecoder points(code.pipeline, books, counts, code.material.width);
  std::vector<float> texel(texels.ValuesPerTexel()), value(3), scratch(points.ScratchSize());
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> weight(0.05f, 0.95f);
  double worst = 0, widest = 1;
  for (int trial = 0; trial < 400; ++trial) {
    const std::uint32_t tx = rng() % code.material.width, ty = rng() % code.material.height;
    texels.DecodeTexel(tx, ty, texel);
    mlvq::QueryTaps q;
    q.x = shared::BtfMakeTaps(tx, tx, 0.0f);
    q.y = shared::BtfMakeTaps(ty, ty, 0.0f);
    for (std::uint32_t k = 0; k < mlvq::kDimensions; ++k) {
      const std::uint32_t i = rng() % (counts[k] - 1);
      q.d[k] = shared::BtfMakeTaps(i, i + 1, weight(rng));
    }
    points.Evaluate(q, BTF_INTERP_ANGULAR, value.data(), scratch.data());
    double expected[3] = {}, lowest = 1e30, highest = 0;
    for (std::uint32_t corner = 0; corner < 16; ++corner) {
      double w = 1;
      std::uint64_t sample = 0;
      for (std::uint32_t k = 0; k < mlvq::kDimensions; ++k) {
        const bool upper = (corner >> (3 - k)) & 1u;
        w *= upper ? q.d[k].w : 1.0 - q.d[k].w;
        sample = sample * counts[k] + (upper ? q.d[k].i1 : q.d[k].i0);
      }
      for (int c = 0; c < 3; ++c) {
        expected[c] += w * texel[sample * 3 + c];
        highest = std::max(highest, double(texel[sample * 3 + c]));
      }
      lowest = std::min(lowest, double(texel[sample * 3 + 1]));  // green: most of the luminance
    }
    if (lowest > 0) widest = std::max(widest, highest / lowest);
    // Float sums of 16 terms against double ones: 1e-5 of the largest corner (values to ~1e2).
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(value[c] - expected[c]) / std::max(highest, 1e-3));
  }
  EXPECT_LT(worst, 1e-5);
  // Not vacuous: corners an order of magnitude apart, where a log-space blend is far off.
  EXPECT_GT(widest, 10.0) << "the material's neighbouring samples are too alike to tell the blends apart";
  std::printf("[ figures ] worst relative deviation %.3g, widest corner ratio %.1f\n", worst, widest);
}

}  // namespace
}  // namespace btf
