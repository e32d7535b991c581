// The OpenCL RBF kernels (data/OpenCL/resampler/rbf.cl) on PoCL against their C++ reference
// (RbfCpuInterpolator): weights, the per-texel kernel, and degenerate geometry with fallbacks.
#include "resample/rbf_cpu_interpolator.h"
#include "resample/rbf_opencl_interpolator.h"

#include "analytic_btf.h"
#include "btfcut/opencl/context.h"
#include "resample/discretization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace btf::resample {
namespace {

// Both sides solve in double from the same features; they differ by PoCL's exp/sqrt (<= 4 ulp) and
// the order of evaluation. The systems' condition number (< 1e8 after regularization) magnifies
// that to below 1e-7 in a weight, which is then rounded to float: 1e-6 absolute leaves margin,
// while a wrong index or sign shows as errors of 1e-2 and more.
constexpr double kWeightTolerance = 1e-6;
// Values: sums of k weight x value products in float (relative 1e-6 each) on values up to ~5.
constexpr double kValueRelativeTolerance = 1e-5;

class RbfOpencl : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!context_) context_ = std::make_unique<opencl::Context>();
  }
  static void TearDownTestSuite() { context_.reset(); }
  static inline std::unique_ptr<opencl::Context> context_;
};

struct Geometry {
  std::vector<Feature> references;
  QuerySet queries;
};

Geometry SmallGeometry(bool degenerate) {
  format::TempBtfHeader header;
  header.views = test::Ubo81();
  header.lights = test::Ubo81();
  if (degenerate) {
    // Near-duplicate and exactly duplicated light directions: singular Gram matrices.
    header.lights.push_back(header.lights[10]);
    header.lights.push_back({header.lights[20].elevation + 1e-12, header.lights[20].azimuth});
  }
  Geometry g;
  g.references = MakeReferences(header, {});
  const format::OnionDiscretization grid = MakeDiscretization({8, 4, 7, 7});
  g.queries = MakeQueries(grid, MeasuredRange::Of(header), {OutsideTreatment::kClamp, OutsideTreatment::kZero}, {});
  return g;
}

void CompareWeights(const RbfCpuInterpolator& cpu, const RbfOpenclInterpolator& gpu, std::size_t queries) {
  const SparseWeights& a = cpu.Weights();
  const SparseWeights& b = gpu.Weights();
  ASSERT_EQ(a.Rows(), queries);
  ASSERT_EQ(b.Rows(), queries);
  double worst = 0;
  for (std::size_t q = 0; q < queries; ++q) {
    // Rows may drop different exact zeros; compare as dense rows over the union of samples.
    std::map<std::uint32_t, double> dense;
    for (std::size_t e = 0; e < a.RowSamples(q).size(); ++e) dense[a.RowSamples(q)[e]] += double{a.RowWeights(q)[e]};
    for (std::size_t e = 0; e < b.RowSamples(q).size(); ++e) dense[b.RowSamples(q)[e]] -= double{b.RowWeights(q)[e]};
    for (const auto& [sample, difference] : dense) worst = std::max(worst, std::abs(difference));
  }
  EXPECT_LE(worst, kWeightTolerance);
}

TEST_F(RbfOpencl, WeightsMatchTheCppReference) {
  for (bool degenerate : {false, true}) {
    const Geometry g = SmallGeometry(degenerate);
    InterpolatorConfig config;
    config.k = 8;
    RbfCpuInterpolator cpu(config);
    RbfOpenclInterpolator gpu(config, *context_);
    cpu.Prepare(g.references, g.queries, 3);
    gpu.Prepare(g.references, g.queries, 3);
    CompareWeights(cpu, gpu, g.queries.Size());
    EXPECT_EQ(cpu.Counts().regularized.load(), gpu.Counts().regularized.load());
    EXPECT_EQ(cpu.Counts().fallback.load(), gpu.Counts().fallback.load());
    if (degenerate) {
      EXPECT_GT(gpu.Counts().regularized.load(), 0u);
    }
  }
}

TEST_F(RbfOpencl, ExtremeEpsilonMatchesTheReference) {
  const Geometry g = SmallGeometry(false);
  for (double epsilon : {1e-9, 1e9}) {
    InterpolatorConfig config;
    config.k = 8;
    config.rbf.adaptive = false;
    config.rbf.epsilon = epsilon;
    RbfCpuInterpolator cpu(config);
    RbfOpenclInterpolator gpu(config, *context_);
    cpu.Prepare(g.references, g.queries, 3);
    gpu.Prepare(g.references, g.queries, 3);
    SCOPED_TRACE(epsilon);
    CompareWeights(cpu, gpu, g.queries.Size());
    EXPECT_GT(gpu.Counts().regularized.load() + gpu.Counts().fallback.load(), 0u);
    for (float w : gpu.KernelWeights()) ASSERT_TRUE(std::isfinite(w));
  }
}

TEST_F(RbfOpencl, PerTexelKernelMatchesPrecomputedAndCpu) {
  const Geometry g = SmallGeometry(false);
  const std::uint32_t channels = 3;
  const std::size_t texels = 3;
  std::vector<float> in(texels * g.references.size() * channels);
  std::mt19937 engine(11);
  for (float& v : in) v = static_cast<float>(engine() % 10000) / 2000.0f;  // rough data: RBF overshoots
  const std::size_t outSize = texels * g.queries.Size() * channels;

  auto run = [&](auto& interpolator) {
    interpolator.Prepare(g.references, g.queries, channels);
    std::vector<float> out(outSize, -7.0f);
    interpolator.Resample(in, texels, out);
    return out;
  };
  InterpolatorConfig config;
  config.k = 8;
  RbfCpuInterpolator cpuPrecomputed(config);
  RbfOpenclInterpolator gpuPrecomputed(config, *context_);
  config.mode = WeightsMode::kPerTexel;
  RbfCpuInterpolator cpuPerTexel(config);
  RbfOpenclInterpolator gpuPerTexel(config, *context_);
  const std::vector<float> reference = run(cpuPrecomputed);
  const std::vector<std::vector<float>> others = {run(gpuPrecomputed), run(cpuPerTexel), run(gpuPerTexel)};
  for (const auto& other : others) {
    ASSERT_EQ(other.size(), reference.size());
    for (std::size_t i = 0; i < reference.size(); ++i) {
      ASSERT_TRUE(std::isfinite(other[i]));
      ASSERT_GE(other[i], 0.0f);  // clampNegative
      ASSERT_NEAR(other[i], reference[i], kValueRelativeTolerance * (1.0 + std::abs(double{reference[i]})))
          << "value " << i;
    }
  }
}

}  // namespace
}  // namespace btf::resample
