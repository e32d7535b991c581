// The batched C++ path (components/Evaluator/src/batch_decoder.h) equals the one-query reference
// bit for bit on every pipeline layout the tests compress: the validation pipeline, HDR (LogLuv
// transform, scaled luminance), the four luminance/chrominance split layouts, and the golden files
// (the rotated and mirrored tokens: modifiers_test.cpp).
#include "fixtures.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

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

}  // namespace
}  // namespace btf
