// The Evaluator on a factor-coded codeBTF (version 4, codec 1; issue 11): the public API answers
// with what the factor decoder decodes, in every mode and input form, on the C++ path and (within
// float rounding) on the OpenCL path; light sampling works.
#include "btfcut/evaluator.h"
#include "btfcut/factor/factor_decoder.h"
#include "btfcut/factor/material_coding.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/formats/factor_section.h"
#include "fixtures.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace btf {
namespace {

struct FactorFile {
  std::string path;
  format::CodeBtf code;
  test::SyntheticOnion onion;
};

const FactorFile& MakeFactorFile(bool hdr) {
  static test::TempDir dir;
  static std::map<bool, FactorFile> files;
  auto at = files.find(hdr);
  if (at != files.end()) return at->second;
  FactorFile f;
  f.path = (dir.Path() / (hdr ? "hdr.codeBTF" : "ldr.codeBTF")).string();
  f.onion = test::WriteSyntheticOnion((dir.Path() / "o.onionBTF").string(), 8, 8, test::kEvalCounts, 3, hdr);
  const auto& h = f.onion.header;
  f.code.material = h.material;
  f.code.discretization = h.discretization;
  f.code.compressor = "factor_material_test";
  factor::TransformCodingOptions o;
  o.step = hdr ? 0.05 : 0.01;
  o.maxComponents = 12;
  f.code.factor = factor::EncodeMaterial(f.onion.values, static_cast<std::uint32_t>(h.material.TexelCount()),
                                         static_cast<std::uint32_t>(h.discretization.ValuesPerChannel()), 3,
                                         factor::DefaultColourDomain(h.material), o);
  format::WriteCodeBtf(f.path, f.code);
  return files.emplace(hdr, std::move(f)).first->second;
}

factor::FactorDecoder DecoderOf(const format::CodeBtf& code) {
  factor::FactorAxes axes = format::FactorAxesOf(code.material, code.discretization);
  return factor::FactorDecoder(code.factor->channels, code.factor->domain, axes);
}

std::vector<eval::Query> RandomQueries(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float pi = std::numbers::pi_v<float>;
  std::vector<eval::Query> q(n);
  for (auto& e : q) {
    // x, y beyond [0, 1) too: the wrap modes matter.
    e = {1.5f * u(rng) - 0.25f, 1.5f * u(rng) - 0.25f, 2 * pi * u(rng),
         0.5f * pi * u(rng),    2 * pi * u(rng),       0.5f * pi * u(rng)};
  }
  return q;
}

eval::Options CpuOptions(unsigned threads = 1) {
  eval::Options o;
  o.backend = eval::Backend::kCpu;
  o.cpuThreads = threads;
  return o;
}

// Tolerance none: the Evaluator's taps equal the decoder's own conversions bit for bit (the
// query_coords.h contract, fast_math_test.cpp) and the decoder then runs the same code.
TEST(FactorMaterial, EveryModeAndWrapGivesTheDecodersValues) {
  for (bool hdr : {false, true}) {
    const FactorFile& f = MakeFactorFile(hdr);
    eval::Material m = eval::Material::Load(f.path, CpuOptions(2));
    EXPECT_EQ(m.Info().nodes, 0u);
    EXPECT_EQ(m.Info().hdr, hdr);
    const factor::FactorDecoder decoder = DecoderOf(f.code);
    const std::vector<eval::Query> q = RandomQueries(5003, 3);  // not a multiple of a batch
    const std::span<const float> records(reinterpret_cast<const float*>(q.data()), q.size() * 6);
    for (auto mode : {eval::Interpolation::kNearest, eval::Interpolation::kAngular4D, eval::Interpolation::kFull6D}) {
      for (auto wrap : {eval::Wrap::kTile, eval::Wrap::kClamp}) {
        std::vector<float> got(q.size() * 3), want(q.size() * 3);
        m.EvaluateCpu(q, got, {mode, wrap});
        decoder.Evaluate(records, static_cast<int>(mode), static_cast<int>(wrap), want);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < got.size(); ++i) {
          ASSERT_TRUE(std::isfinite(got[i])) << "value " << i;
          differ += got[i] != want[i];
        }
        EXPECT_EQ(differ, 0u) << "hdr " << hdr << " mode " << int(mode) << " wrap " << int(wrap);
      }
    }
  }
}

// At the grid's samples, nearest queries give the stored samples' decode, and that decode is
// close to the onionBTF: relative RMSE below 5 % at step 0.01 (measured 0.26 % on these samples of
// the synthetic material's smooth lobes; the bound is loose on purpose and catches a wrong decode,
// a channel or sample mixed up, not a change in the coder's precision).
TEST(FactorMaterial, GridSamplesDecodeToTheCodedValues) {
  const FactorFile& f = MakeFactorFile(false);
  eval::Material m = eval::Material::Load(f.path, CpuOptions());
  const factor::FactorDecoder decoder = DecoderOf(f.code);
  const auto& c = test::kEvalCounts;
  double error = 0, energy = 0;
  std::vector<float> got(3), want(3);
  for (std::uint32_t t : {0u, 9u, 63u}) {
    for (std::uint32_t s = 0; s < c[0] * c[1] * c[2] * c[3]; s += 7) {
      const std::uint32_t b = s % c[3], al = s / c[3] % c[2], e = s / (c[3] * c[2]) % c[1],
                          a = s / (c[3] * c[2] * c[1]);
      const eval::Query q = test::SampleQuery(f.code, t % 8, t / 8, a, e, al, b);
      m.EvaluateCpu(std::span(&q, 1), got, {eval::Interpolation::kNearest, eval::Wrap::kTile});
      decoder.DecodeSample(t, s, want);
      for (int k = 0; k < 3; ++k) {
        EXPECT_FLOAT_EQ(got[k], want[k]) << "texel " << t << " sample " << s;
        const double o = f.onion.values[(std::size_t{t} * c[0] * c[1] * c[2] * c[3] + s) * 3 + k];
        error += (double{got[k]} - o) * (double{got[k]} - o);
        energy += o * o;
      }
    }
  }
  EXPECT_LT(std::sqrt(error / energy), 0.05);
}

// Cartesian records convert through other functions (vectors, not angles): 1e-4 relative plus
// 1e-5 absolute, the Evaluator's tolerance between its input forms (a few ulp in the angles).
TEST(FactorMaterial, CartesianQueriesAgreeWithSpherical) {
  const FactorFile& f = MakeFactorFile(false);
  eval::Material m = eval::Material::Load(f.path, CpuOptions());
  const std::vector<eval::Query> q = RandomQueries(2000, 5);
  std::vector<eval::CartesianQuery> cq(q.size());
  const auto vec = [](float azimuth, float elevation, float* v) {
    v[0] = std::sin(elevation) * std::cos(azimuth);
    v[1] = std::sin(elevation) * std::sin(azimuth);
    v[2] = std::cos(elevation);
  };
  for (std::size_t i = 0; i < q.size(); ++i) {
    cq[i].x = q[i].x;
    cq[i].y = q[i].y;
    vec(q[i].viewAzimuth, q[i].viewElevation, cq[i].view);
    vec(q[i].lightAzimuth, q[i].lightElevation, cq[i].light);
  }
  std::vector<float> a(q.size() * 3), b(q.size() * 3);
  m.EvaluateCpu(q, a, {eval::Interpolation::kAngular4D, eval::Wrap::kTile});
  m.EvaluateCpu(cq, b, {eval::Interpolation::kAngular4D, eval::Wrap::kTile});
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-5 + 1e-4 * double{std::abs(a[i])}) << i;
}

// The OpenCL path (PoCL here) against the C++ path, every mode, wrap and input form, LDR and HDR:
// test::ExpectPathsAgree's tolerance (1e-5 + 1e-4 relative: the kernel weighs each channel's
// columns in one sum where the C++ path uses 8, and OpenCL C may contract to fused multiply-adds).
TEST(FactorMaterial, OpenClPathAgreesWithTheCppPath) {
  for (bool hdr : {false, true}) {
    const FactorFile& f = MakeFactorFile(hdr);
    eval::Options cl;
    cl.backend = eval::Backend::kOpenCL;
    eval::Material m = eval::Material::Load(f.path, cl);
    ASSERT_TRUE(m.UsesOpenCL());
    EXPECT_EQ(m.OpenClQueriesPerWorkItem(), 1u);
    const std::vector<eval::Query> q = RandomQueries(3001, 11);
    for (auto mode : {eval::Interpolation::kNearest, eval::Interpolation::kAngular4D, eval::Interpolation::kFull6D}) {
      for (auto wrap : {eval::Wrap::kTile, eval::Wrap::kClamp}) {
        for (bool cartesian : {false, true}) test::ExpectPathsAgree(m, q, mode, wrap, cartesian);
      }
    }
    const std::string source = m.GeneratedSource(eval::Interpolation::kAngular4D);
    EXPECT_NE(source.find("#define BTF_FACTOR_COLUMNS"), std::string::npos);
    EXPECT_NE(source.find("FactorEvaluateCartesian"), std::string::npos);
    std::vector<float> image(16, 0.0f), result(16);
    EXPECT_THROW(m.EvaluateImage(2, 2, image, image, result), eval::Error);  // no image kernel yet
  }
}

TEST(FactorMaterial, LightSamplingFollowsTheDecodedLuminance) {
  const FactorFile& f = MakeFactorFile(true);
  eval::Material m = eval::Material::Load(f.path, CpuOptions());
  const eval::LightDistribution d = m.LightDistributionAt(0.3f, 0.6f, 1.0f, 0.4f);
  for (float u : {0.01f, 0.3f, 0.77f, 0.999f}) {
    const eval::LightSample s = d.Sample(u, 0.5f);
    EXPECT_GT(s.pdf, 0.0f);
    EXPECT_TRUE(std::isfinite(s.direction[0]) && std::isfinite(s.direction[1]) && std::isfinite(s.direction[2]));
    EXPECT_GT(s.direction[2], 0.0f);
    EXPECT_NEAR(d.Pdf(s.direction), s.pdf, 1e-3f * s.pdf);
  }
}

}  // namespace
}  // namespace btf
