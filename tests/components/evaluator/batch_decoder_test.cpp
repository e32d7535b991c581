// The batched C++ path (components/Evaluator/src/batch_decoder.h) equals the one-query reference
// bit for bit on every pipeline layout the tests compress: the validation pipeline, HDR (LogLuv
// transform, scaled luminance), the four luminance/chrominance split layouts, and the golden files
// (the rotated and mirrored tokens: modifiers_test.cpp).
#include "fixtures.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <limits>
#include <numbers>

namespace btf {
namespace {

TEST(BatchDecoder, EqualsTheReferenceOnTheValidationAndHdrPipelines) {
  test::ExpectBatchedPathEqualsReference(test::CompressedFile("hfm10", test::Hfm10Pipeline(0.95)).codePath);
  test::ExpectBatchedPathEqualsReference(
      test::CompressedFile("hdr", test::Hfm10Pipeline(0.95, 1.0 / 256), 4, 3, true).codePath);
}

TEST(BatchDecoder, EqualsTheReferenceOnEverySplitLayout) {
  for (int splits = 0; splits < 4; ++splits) {
    SCOPED_TRACE(splits);
    test::ExpectBatchedPathEqualsReference(
        test::CompressedFile(fmt::format("split{}", splits), test::SplitLayoutPipeline(splits), 4).codePath, 3001);
  }
}

TEST(BatchDecoder, EqualsTheReferenceOnTheGoldenFiles) {
  for (const char* name : {"ldr_hfm10.codeBTF", "hdr_hfm10.codeBTF"}) {
    SCOPED_TRACE(name);
    test::ExpectBatchedPathEqualsReference(std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/" + name);
  }
}

// The batch's coordinates run as vector loops over padded arrays (query_coords.cpp), the
// reference's one query at a time: the same taps bit for bit also where the conversions meet their
// edge cases (non-finite and huge values, zero vectors, poles, the seam of the azimuth, exact
// samples), and batches that end short (here 61 queries: the padding must not leak).
TEST(BatchDecoder, EqualsTheReferenceOnHardQueries) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float pi = std::numbers::pi_v<float>, big = 3e38f, tiny = 1e-40f;
  const float specials[] = {0.0f,    -0.0f, 1.0f, -1.0f, 0.5f, pi / 2, pi, 2 * pi,
                            -2 * pi, big,   -big, tiny,  inf,  -inf,   nan};
  std::vector<eval::Query> spherical;
  std::vector<eval::CartesianQuery> cartesian;
  const auto pick = [&](std::size_t i, std::size_t k) {
    return specials[(i * 7 + k * 3 + i / 5) % std::size(specials)];
  };
  for (std::size_t i = 0; i < 61; ++i) {
    spherical.push_back({pick(i, 0), pick(i, 1), pick(i, 2), pick(i, 3), pick(i, 4), pick(i, 5)});
    cartesian.push_back(
        {pick(i, 5), pick(i, 4), pick(i, 3), pick(i, 2), pick(i, 1), pick(i, 0), pick(i, 6), pick(i, 7)});
  }
  cartesian.push_back({0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f});   // both directions zero
  cartesian.push_back({0.5f, 0.5f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, -1.0f});  // view at the pole, light below
  test::ExpectBatchedPathEqualsReference(test::CompressedFile("hfm10", test::Hfm10Pipeline(0.95)).codePath, spherical,
                                         cartesian);
}

}  // namespace
}  // namespace btf
