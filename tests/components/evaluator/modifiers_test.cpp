// The Evaluator on a codeBTF whose tokens rotate and mirror (docs/compressor.md, "Modifiers"):
// at every sample equal to the Compressor's reference decoder, and the generated OpenCL code
// equal to the C++ path in every interpolation mode, wrap and input form.
#include "fixtures.h"

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "btfcut/mlvq/symmetry.h"
#include "compress/backend.h"
#include "compress/compressor.h"
#include "core/compressor/rotated_onion.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

namespace btf {
namespace {

using eval::Interpolation;

// Modifiers at depth 0 (P4: scaling, rotation, mirror), 1 (P3), 2 above and below the colour
// transform (M, P2); 8-bit codebooks as in production.
const char* kPipeline = R"(<Pipeline root="P4">
  <CompareUnit id="ssim" type="BlockSSIM"/>
  <CompareUnit id="ssimScaling" type="BlockSSIMScaling"/>
  <Node id="P4" type="FindOrSplit" compare="ssimScaling" child="P3" threshold="0.99" rotate="true" mirror="true"/>
  <Node id="P3" type="FindOrSplit" compare="ssimScaling" child="M" threshold="0.99" mirror="true"/>
  <Node id="M" type="FindOrPass" compare="ssimScaling" child="YCC" threshold="0.99" mirror="true"/>
  <Node id="YCC" type="Transform" transform="auto" child="LC"/>
  <Node id="LC" type="SplitChannels"><Output channels="1" target="P2"/><Output channels="2" target="I2"/></Node>
  <Node id="P2" type="FindOrSplit" compare="ssim" child="P1" threshold="0.99" mirror="true"/>
  <Node id="P1" type="FindOrSave" compare="ssimScaling" threshold="0.99"/>
  <Node id="I2" type="FindOrSplit" compare="ssim" child="I1" threshold="0.99"/>
  <Node id="I1" type="FindOrSave" compare="ssim" threshold="0.99"/>
</Pipeline><Stages><Stage texels="rest"/></Stages><WindowManager><Window size="1"/></WindowManager>)";

struct Rotated {
  test::TempDir dir;
  std::string codePath;
  test::RotatedOnion onion;
  Rotated() : codePath(dir.File("rotated.codeBTF")) {
    const std::vector<std::string> args = {dir.File("rotated.onionBTF"), codePath};
    onion = test::WriteRotatedOnion(args[0], 6, 6, test::kEvalCounts, 3);
    const auto doc = test::CompressorDocument(kPipeline, args);
    compress::CpuBackend cpu;
    compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
  }
};

const Rotated& Shared() {
  static const Rotated r;
  return r;
}

TEST(EvaluatorModifiers, DecodesRotatedAndMirroredTokensAtEverySampleLikeTheReference) {
  const Rotated& r = Shared();
  const format::CodeBtf code = format::ReadCodeBtf(r.codePath);
  // Not vacuous: most texels are stored as a variant of another texel's entry.
  const auto books = format::UnpackCodebooks(r.codePath, code);
  std::uint32_t modified = 0;
  for (std::uint64_t t = 0; t < books[0].Rows(); ++t)
    modified += !mlvq::TokenSymmetry(code.pipeline.nodes[1], books[0].Row(t)).Identity();
  EXPECT_GE(modified, 20u);
  EXPECT_LE(books[1].Rows(), 6u);
  mlvq::TexelDecoder texels(code, r.codePath);
  eval::Options o;
  o.backend = eval::Backend::kCpu;
  eval::Material m = eval::Material::Load(r.codePath, o);
  const std::uint32_t* n = test::kEvalCounts;
  std::vector<eval::Query> queries;
  std::vector<float> reference, texel(texels.ValuesPerTexel());
  const auto& h = r.onion.onion.header;
  for (std::uint32_t ty = 0; ty < 6; ++ty)
    for (std::uint32_t tx = 0; tx < 6; ++tx) {
      texels.DecodeTexel(tx, ty, texel);
      for (std::uint32_t a = 0; a < n[0]; ++a)
        for (std::uint32_t e = 0; e < n[1]; ++e)
          for (std::uint32_t al = 0; al < n[2]; ++al)
            for (std::uint32_t b = 0; b < n[3]; ++b) {
              queries.push_back(test::SampleQuery(code, tx, ty, a, e, al, b));
              for (std::uint32_t ch = 0; ch < 3; ++ch) reference.push_back(texel[h.ValueIndex(a, e, al, b, ch)]);
            }
    }
  for (Interpolation mode : {Interpolation::kNearest, Interpolation::kAngular4D, Interpolation::kFull6D}) {
    std::vector<float> values(queries.size() * 3);
    m.EvaluateCpu(queries, values, {mode, eval::Wrap::kTile});
    // The tolerances of Evaluator.DecodesTheCompressedDataAtEverySample: nearest equal to
    // rounding; 4D and 6D at a sample point see weights of ~1e-6 from the float Onion-Slices
    // conversion (6D at texel centres has spatial weight 0).
    const auto same = test::Compare(values, reference, 1e-5, mode == Interpolation::kNearest ? 1e-6 : 1e-4);
    EXPECT_EQ(same.violations, 0u) << "mode " << int(mode) << " worst " << same.worst;
  }
}

TEST(EvaluatorModifiers, OpenCLEqualsCppInEveryModeWrapAndInputForm) {
  eval::Options o;
  o.backend = eval::Backend::kOpenCL;
  eval::Material m = eval::Material::Load(Shared().codePath, o);
  ASSERT_TRUE(m.UsesOpenCL());
  const auto inside = test::RandomQueries(3000, 11);
  const auto outside = test::RandomQueries(3000, 12, 3.0f);
  for (Interpolation mode : {Interpolation::kNearest, Interpolation::kAngular4D, Interpolation::kFull6D}) {
    test::ExpectPathsAgree(m, inside, mode, eval::Wrap::kTile, false);
    test::ExpectPathsAgree(m, outside, mode, eval::Wrap::kClamp, false);
    test::ExpectPathsAgree(m, inside, mode, eval::Wrap::kTile, true);
  }
}

// The rotation and mirror words read per query in the loops of the many-queries form.
TEST(EvaluatorModifiers, OpenClQueriesPerWorkItemGiveTheSameBits) {
  test::ExpectQueriesPerWorkItemGiveTheSameBits(Shared().codePath);
}

TEST(EvaluatorModifiers, TheBatchedCppPathEqualsTheReferenceWithRotationsAndMirrors) {
  test::ExpectBatchedPathEqualsReference(Shared().codePath);
}

// The decode reference's point walk maps taps (mlvq::MapTaps), its texel walk permutes samples
// (mlvq::SourceSamples): the same symmetry twice, so they must agree at every sample.
TEST(EvaluatorModifiers, PointAndTexelDecodingAgreeWithRotationsAndMirrors) {
  test::ExpectPointDecoderEqualsTexelDecoder(Shared().codePath);
}

}  // namespace
}  // namespace btf
