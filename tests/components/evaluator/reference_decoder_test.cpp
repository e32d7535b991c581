// The decode reference (library/btfcut/mlvq/reference_decoder.h): its one-query walk and its
// whole-texel walk give the same value at every grid sample, on every pipeline layout the tests
// compress and on both golden files (the rotated and mirrored tokens: modifiers_test.cpp).
#include "fixtures.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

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

}  // namespace
}  // namespace btf
