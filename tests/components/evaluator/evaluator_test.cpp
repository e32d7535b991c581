// The Evaluator against the data it was compressed from, the C++ path against the OpenCL path on
// PoCL (every pipeline layout, every mode, both kernels), interpolation rules, code generation
// switches, and the C API. OpenCL materials are shared per suite: PoCL builds are slow.
#include "fixtures.h"

#include "btfcut/evaluator.h"
#include "btfcut/evaluator_c.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace btf {
namespace {

using eval::Interpolation;

const test::Compressed& Hfm10() { return test::CompressedFile("hfm10", test::Hfm10Pipeline(0.95)); }

eval::Material& SharedOpenCL() {
  static eval::Material material = [] {
    eval::Options o;
    o.backend = eval::Backend::kOpenCL;
    return eval::Material::Load(Hfm10().codePath, o);
  }();
  return material;
}

eval::Material LoadCpu(const std::string& path) {
  eval::Options o;
  o.backend = eval::Backend::kCpu;
  return eval::Material::Load(path, o);
}

TEST(Evaluator, DecodesTheCompressedDataAtEverySample) {
  const auto& c = Hfm10();
  const format::CodeBtf code = format::ReadCodeBtf(c.codePath);
  mlvq::TexelDecoder texels(code, c.codePath);
  eval::Material m = LoadCpu(c.codePath);
  const auto& h = c.onion.header;
  const std::uint32_t n[4] = {test::kEvalCounts[0], test::kEvalCounts[1], test::kEvalCounts[2], test::kEvalCounts[3]};
  std::vector<eval::Query> queries;
  std::vector<float> reference, original;
  std::vector<float> texel(texels.ValuesPerTexel());
  for (std::uint32_t ty = 0; ty < h.material.height; ++ty)
    for (std::uint32_t tx = 0; tx < h.material.width; ++tx) {
      texels.DecodeTexel(tx, ty, texel);
      const float* input = &c.onion.values[(std::uint64_t{ty} * h.material.width + tx) * h.ValuesPerTexel()];
      for (std::uint32_t a = 0; a < n[0]; ++a)
        for (std::uint32_t e = 0; e < n[1]; ++e)
          for (std::uint32_t al = 0; al < n[2]; ++al)
            for (std::uint32_t b = 0; b < n[3]; ++b) {
              queries.push_back(test::SampleQuery(code, tx, ty, a, e, al, b));
              for (std::uint32_t ch = 0; ch < 3; ++ch) {
                reference.push_back(texel[h.ValueIndex(a, e, al, b, ch)]);
                original.push_back(input[h.ValueIndex(a, e, al, b, ch)]);
              }
            }
    }
  for (Interpolation mode : {Interpolation::kNearest, Interpolation::kAngular4D}) {
    std::vector<float> values(queries.size() * 3);
    m.EvaluateCpu(queries, values, {mode, eval::Wrap::kTile});
    // Nearest hits the same codebook entries as the whole-texel decoder: equal to rounding; 4D
    // at a sample point has weights of ~1e-6 from the float Onion-Slices conversion.
    const auto same = test::Compare(values, reference, 1e-5, mode == Interpolation::kNearest ? 1e-6 : 1e-4);
    EXPECT_EQ(same.violations, 0u) << "worst " << same.worst;
    // decode(compress(x)) against x: relative RMS error of the whole material at SSIM threshold
    // 0.95 (8-bit codebook floats included); measured 0.084, bound 0.1.
    double error = 0, energy = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      error += (double(values[i]) - original[i]) * (double(values[i]) - original[i]);
      energy += double(original[i]) * original[i];
    }
    EXPECT_LT(std::sqrt(error / energy), 0.1);
  }
}

TEST(Evaluator, OpenCLEqualsCppInEveryModeWrapAndInputForm) {
  eval::Material& m = SharedOpenCL();
  ASSERT_TRUE(m.UsesOpenCL());
  const auto inside = test::RandomQueries(4000, 1);
  const auto outside = test::RandomQueries(4000, 2, 3.0f);
  for (Interpolation mode : {Interpolation::kNearest, Interpolation::kAngular4D, Interpolation::kFull6D}) {
    test::ExpectPathsAgree(m, inside, mode, eval::Wrap::kTile, false);
    test::ExpectPathsAgree(m, outside, mode, eval::Wrap::kTile, false);
    test::ExpectPathsAgree(m, outside, mode, eval::Wrap::kClamp, false);
    test::ExpectPathsAgree(m, inside, mode, eval::Wrap::kClamp, true);
  }
}

TEST(Evaluator, ImageKernelEqualsBufferKernel) {
  eval::Material& m = SharedOpenCL();
  const std::uint32_t w = 37, h = 21;  // not multiples of the work-group size
  const auto q = test::RandomQueries(std::size_t{w} * h, 3);
  std::vector<float> a, b, image(std::size_t{w} * h * 4), buffer(q.size() * 3);
  for (const auto& e : q) {
    a.insert(a.end(), {e.x, e.y, e.viewAzimuth, e.viewElevation});
    b.insert(b.end(), {e.lightAzimuth, e.lightElevation, 0.0f, 0.0f});
  }
  for (Interpolation mode : {Interpolation::kAngular4D, Interpolation::kFull6D}) {
    m.EvaluateImage(w, h, a, b, image, {mode, eval::Wrap::kTile});
    m.Evaluate(q, buffer, {mode, eval::Wrap::kTile});
    for (std::size_t i = 0; i < q.size(); ++i) {
      for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(image[i * 4 + ch], buffer[i * 3 + ch]) << i;
      ASSERT_EQ(image[i * 4 + 3], 1.0f);
    }
  }
}

// The CPU default evaluates many queries per work-item, a GPU one: both forms run here.
TEST(Evaluator, OpenClQueriesPerWorkItemGiveTheSameBits) {
  test::ExpectQueriesPerWorkItemGiveTheSameBits(std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF");
  // HDR: the LogLuv blend's corners call the nearest copies of the subtree.
  test::ExpectQueriesPerWorkItemGiveTheSameBits(std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/hdr_hfm10.codeBTF");
}

// By default PoCL's CPU device takes many queries per work-item (a GPU one); an explicit setting
// is used as given; the C++ path has none.
TEST(Evaluator, QueriesPerWorkItemFollowTheDeviceType) {
  const std::string path = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF";
  eval::Options o;
  o.backend = eval::Backend::kOpenCL;
  EXPECT_EQ(eval::Material::Load(path, o).OpenClQueriesPerWorkItem(), eval::kCpuQueriesPerWorkItem);
  o.openclQueriesPerWorkItem = 5;
  EXPECT_EQ(eval::Material::Load(path, o).OpenClQueriesPerWorkItem(), 5u);
  o.backend = eval::Backend::kCpu;
  EXPECT_EQ(eval::Material::Load(path, o).OpenClQueriesPerWorkItem(), 0u);
}

TEST(Evaluator, QueriesPerWorkItemOutsideItsRangeIsAnInvalidArgument) {
  eval::Options o;
  o.backend = eval::Backend::kCpu;
  o.openclQueriesPerWorkItem = 65;
  try {
    eval::Material::Load(Hfm10().codePath, o);
    FAIL() << "65 queries per work-item were accepted";
  } catch (const eval::Error& e) {
    EXPECT_EQ(e.Code(), eval::ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("openclQueriesPerWorkItem"), std::string::npos) << e.what();
  }
}

TEST(Evaluator, EveryPipelineLayoutCompilesAndAgreesOnPoCL) {
  std::vector<std::pair<std::string, std::string>> files = {
      {"validation", Hfm10().codePath},
      {"default",
       test::CompressedFile(
           "default", test::Hfm10Pipeline(0.97), 8, 3, false,
           "<CodeBTF><Options optimizeCodebooks=\"true\" floatBits=\"8\" hdrLuminanceBits=\"16\"/></CodeBTF>")
           .codePath},
      {"hdr", test::CompressedFile("hdr", test::Hfm10Pipeline(0.95, 1.0 / 256), 4, 3, true).codePath}};
  for (int splits = 0; splits < 4; ++splits) {
    files.emplace_back(
        fmt::format("split{}", splits),
        test::CompressedFile(fmt::format("split{}", splits), test::SplitLayoutPipeline(splits), 4).codePath);
  }
  const auto q = test::RandomQueries(2000, 4, 2.0f);
  for (const auto& [name, path] : files) {
    SCOPED_TRACE(name);
    eval::Options o;
    o.backend = eval::Backend::kOpenCL;
    eval::Material m = eval::Material::Load(path, o);
    test::ExpectPathsAgree(m, q, Interpolation::kAngular4D, eval::Wrap::kTile, false);
    // HDR: the LogLuv blend's generated corners (nearest subtree copies) in 6D too, where each of
    // the four texels blends its own corners.
    if (name == "hdr") test::ExpectPathsAgree(m, q, Interpolation::kFull6D, eval::Wrap::kClamp, true);
  }
}

// Below a LogLuv blend the generator adds nearest copies of the subtree (the corners' calls), only
// in the interpolating modes and only for the nodes under the blend.
TEST(Evaluator, GeneratedCodeHasNearestCopiesOnlyBelowALogLuvBlend) {
  eval::Material hdr = LoadCpu(std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/hdr_hfm10.codeBTF");
  const std::string angular = hdr.GeneratedSource(Interpolation::kAngular4D);
  for (const char* name : {"Evaluate_LC_N(", "Evaluate_P2_N(", "Evaluate_P1_N(", "Evaluate_I2_N(", "Evaluate_I1_N("})
    EXPECT_NE(angular.find(name), std::string::npos) << name;
  for (const char* name : {"Evaluate_P4_N(", "Evaluate_M_N(", "Evaluate_YCC_N("})
    EXPECT_EQ(angular.find(name), std::string::npos) << name;
  EXPECT_EQ(hdr.GeneratedSource(Interpolation::kNearest).find("_N("), std::string::npos);
  EXPECT_EQ(LoadCpu(std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF")
                .GeneratedSource(Interpolation::kAngular4D)
                .find("_N("),
            std::string::npos);
}

TEST(Evaluator, GeneratedCodeHasEveryNodeFunctionAndBothKernels) {
  const auto& c = Hfm10();
  eval::Material m = LoadCpu(c.codePath);
  const std::string source = m.GeneratedSource(Interpolation::kAngular4D);
  for (const char* name : {"Evaluate_Materials", "Evaluate_P4", "Evaluate_P3", "Evaluate_M", "Evaluate_YCC",
                           "Evaluate_LC", "Evaluate_P2", "Evaluate_P1", "Evaluate_I2", "Evaluate_I1", "EvaluateBTF",
                           "__kernel void EvaluateBuffer", "__kernel void EvaluateImage"}) {
    EXPECT_NE(source.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(source.find("//@"), std::string::npos) << "a template marker was left";
  // 4D reads 16 leaf values: P1 and I1 each interpolate alpha's child twice and beta inside.
  EXPECT_NE(m.GeneratedSource(Interpolation::kNearest), source);
}

TEST(Evaluator, DumpSwitchWritesTheProgramAndAFailedBuildNamesIt) {
  test::TempDir dir;
  eval::Options o;
  o.backend = eval::Backend::kOpenCL;
  o.dumpDirectory = dir.File("dump");
  o.extraBuildOptions = "-DEvaluateBTF=1+";  // breaks the entry point's definition
  eval::Material m = eval::Material::Load(Hfm10().codePath, o);
  std::vector<float> out(3);
  const std::vector<eval::Query> q(1);
  try {
    m.Evaluate(q, out);
    FAIL() << "the broken build succeeded";
  } catch (const eval::Error& e) {
    EXPECT_EQ(e.Code(), eval::ErrorCode::kOpenCL);
    const std::string message = e.what();
    EXPECT_NE(message.find("build log"), std::string::npos) << message;
    const auto at = message.find("generated program: ");
    ASSERT_NE(at, std::string::npos) << message;
    EXPECT_TRUE(std::filesystem::exists(message.substr(at + 19))) << message;
  }
  EXPECT_TRUE(std::filesystem::exists(dir.File("dump/synthetic-4d.cl")));
}

TEST(Evaluator, InterpolationWrapsAzimuthClampsElevationAndTilesOrClampsTexels) {
  eval::Material m = LoadCpu(Hfm10().codePath);
  const format::CodeBtf code = format::ReadCodeBtf(Hfm10().codePath);
  const auto& d = code.discretization;
  const float pi = std::numbers::pi_v<float>;
  const auto eval1 = [&](eval::Query q, Interpolation mode, eval::Wrap wrap = eval::Wrap::kTile) {
    std::vector<float> v(3);
    m.EvaluateCpu(std::span<const eval::Query>(&q, 1), v, {mode, wrap});
    return v;
  };
  const auto near = [](const std::vector<float>& a, const std::vector<float>& b, float tol = 2e-5f) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(a[k] - b[k]) > tol * std::max(1.0f, std::abs(b[k]))) return false;
    }
    return true;
  };
  eval::Query base = test::SampleQuery(code, 2, 5, 1, 1, 2, 2);
  // Azimuth wraps: +2 pi is the same query; between the last sample and 2 pi the value moves
  // linearly towards sample 0.
  eval::Query shifted = base;
  shifted.viewAzimuth += 2 * pi;
  shifted.lightAzimuth += 2 * pi;
  EXPECT_TRUE(near(eval1(shifted, Interpolation::kAngular4D), eval1(base, Interpolation::kAngular4D)));
  // Halfway between two view azimuths: the mean of both (light fixed in the Onion-Slices frame:
  // the light azimuth follows the view azimuth).
  const auto atAzimuth = [&](double azimuth) {
    eval::Query q = base;
    const float delta = static_cast<float>(azimuth) - base.viewAzimuth;
    q.viewAzimuth += delta;
    q.lightAzimuth += delta;
    return eval1(q, Interpolation::kAngular4D);
  };
  const double last = d.viewAzimuths.back(), period = 2 * std::numbers::pi;
  const auto mid = atAzimuth(0.5 * (last + period));
  const auto a = atAzimuth(last), b = atAzimuth(period);
  EXPECT_TRUE(near(mid, {0.5f * (a[0] + b[0]), 0.5f * (a[1] + b[1]), 0.5f * (a[2] + b[2])}, 1e-4f));
  EXPECT_TRUE(near(b, atAzimuth(0.0)));
  // Elevation clamps: beyond the last sample (even below the horizon) equals the last sample.
  eval::Query high = base, top = base;
  top.viewElevation = static_cast<float>(d.viewElevations.back());
  high.viewElevation = 1.8f;
  EXPECT_TRUE(near(eval1(high, Interpolation::kAngular4D), eval1(top, Interpolation::kAngular4D)));
  // Texture coordinates tile (x + 3 is x) or clamp (x = 7.5 is the last texel column).
  eval::Query tiled = base;
  tiled.x += 3.0f;
  tiled.y -= 2.0f;
  EXPECT_TRUE(near(eval1(tiled, Interpolation::kFull6D), eval1(base, Interpolation::kFull6D)));
  eval::Query far = base, edge = base;
  far.x = 7.5f;
  edge.x = (code.material.width - 0.5f) / code.material.width;
  EXPECT_TRUE(near(eval1(far, Interpolation::kFull6D, eval::Wrap::kClamp),
                   eval1(edge, Interpolation::kFull6D, eval::Wrap::kClamp)));
  // 6D at a texel's centre is that texel; halfway between two centres their mean.
  EXPECT_TRUE(near(eval1(base, Interpolation::kFull6D), eval1(base, Interpolation::kAngular4D)));
  eval::Query right = test::SampleQuery(code, 3, 5, 1, 1, 2, 2), between = base;
  between.x = 0.5f * (base.x + right.x);
  const auto l = eval1(base, Interpolation::kAngular4D), r = eval1(right, Interpolation::kAngular4D);
  EXPECT_TRUE(near(eval1(between, Interpolation::kFull6D),
                   {0.5f * (l[0] + r[0]), 0.5f * (l[1] + r[1]), 0.5f * (l[2] + r[2])}, 1e-4f));
  // Non-finite coordinates give a value (sample 0), never a crash.
  eval::Query bad = base;
  bad.x = std::nanf("");
  bad.viewAzimuth = INFINITY;
  bad.lightElevation = -INFINITY;
  for (Interpolation mode : {Interpolation::kNearest, Interpolation::kAngular4D, Interpolation::kFull6D}) {
    for (float v : eval1(bad, mode)) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(Evaluator, CApiReportsErrorsAndEvaluatesLikeTheCppApi) {
  btfcut_material* handle = reinterpret_cast<btfcut_material*>(1);
  EXPECT_EQ(btfcut_open("/nonexistent/file.codeBTF", BTFCUT_BACKEND_CPU, &handle), BTFCUT_ERROR_IO);
  EXPECT_EQ(handle, nullptr);
  EXPECT_NE(std::string(btfcut_last_error()).find("nonexistent"), std::string::npos) << btfcut_last_error();
  EXPECT_EQ(btfcut_open(nullptr, BTFCUT_BACKEND_CPU, &handle), BTFCUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(btfcut_open(Hfm10().codePath.c_str(), 7, &handle), BTFCUT_ERROR_INVALID_ARGUMENT);
  ASSERT_EQ(btfcut_open(Hfm10().codePath.c_str(), BTFCUT_BACKEND_CPU, &handle), BTFCUT_OK) << btfcut_last_error();
  btfcut_info info{};
  ASSERT_EQ(btfcut_get_info(handle, &info), BTFCUT_OK);
  EXPECT_EQ(info.width, 8u);
  EXPECT_EQ(info.channels, 3u);
  const auto q = test::RandomQueries(100, 5);
  std::vector<float> c(q.size() * 3), cpp(q.size() * 3);
  ASSERT_EQ(btfcut_evaluate(handle, reinterpret_cast<const btfcut_query*>(q.data()), q.size(), BTFCUT_ANGULAR_4D,
                            BTFCUT_TILE, c.data()),
            BTFCUT_OK);
  LoadCpu(Hfm10().codePath).EvaluateCpu(q, cpp);
  EXPECT_EQ(c, cpp);
  EXPECT_EQ(
      btfcut_evaluate(handle, reinterpret_cast<const btfcut_query*>(q.data()), q.size(), 9, BTFCUT_TILE, c.data()),
      BTFCUT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(btfcut_last_error()), "");
  float dir[3], pdf = 0;
  ASSERT_EQ(btfcut_sample_light(handle, 0.3f, 0.6f, 1.0f, 0.5f, 0.25f, 0.75f, BTFCUT_TILE, dir, &pdf), BTFCUT_OK);
  EXPECT_GT(pdf, 0.0f);
  EXPECT_GE(dir[2], 0.0f);
  btfcut_close(handle);
  btfcut_close(nullptr);
}

}  // namespace
}  // namespace btf
