// Every Compressor kernel against its C++ reference on PoCL with fixed-seed data (one context
// per process; the program is compiled once). Tolerances: SSIM 2e-5 absolute, scales 1e-6
// relative, gathers exact, transforms 5e-5 of the pixel's largest channel (exp2/log2 ulps).
#include "compress/backend.h"

#include "btfcut/opencl/context.h"
#include "common/color_transforms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

namespace btf::compress {
namespace {

class Kernels : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!context_) context_ = std::make_unique<opencl::Context>();
    if (!backend_) backend_ = MakeOpenCLBackend(*context_, 0);  // minWork 0: always the kernel
  }
  static void TearDownTestSuite() {
    backend_.reset();
    context_.reset();
  }
  static inline std::unique_ptr<opencl::Context> context_;
  static inline std::unique_ptr<Backend> backend_;
};

TEST_F(Kernels, SsimCompareMatchesTheReference) {
  std::mt19937 random(42);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const std::uint32_t n = 7, m = 53, e = 37;
  std::vector<float> stats(n * e * 4), centre(n * e), mean(n), cutoff(n), candidates(m * e);
  for (std::uint32_t i = 0; i < n * e; ++i) {
    const float mu = unit(random), b = 0.02f * unit(random), ce = 0.2f * (unit(random) - 0.5f);
    const float wc = 0.1f;
    stats[4 * i] = mu;
    stats[4 * i + 1] = b + wc * ce * ce;
    stats[4 * i + 2] = -wc * ce;
    stats[4 * i + 3] = b;
    centre[i] = ce;
  }
  for (auto& v : mean) v = unit(random);
  for (auto& v : candidates) v = unit(random);
  for (std::uint32_t i = 0; i < n; ++i) cutoff[i] = i % 2 ? -2.0f : 0.3f;  // some terminate early
  for (bool scaling : {false, true}) {
    CompareInput in{stats, centre, mean, cutoff, candidates, n, m, e, 0.1f, 1e-4f, 9e-4f, scaling};
    std::vector<float> simGpu(n * m), scaleGpu(n * m), simCpu(n * m), scaleCpu(n * m);
    backend_->Compare(in, simGpu, scaleGpu);
    CpuBackend().Compare(in, simCpu, scaleCpu);
    for (std::uint32_t i = 0; i < n * m; ++i) {
      EXPECT_NEAR(simGpu[i], simCpu[i], 2e-5f) << "pair " << i << " scaling " << scaling;
      EXPECT_NEAR(scaleGpu[i], scaleCpu[i], 1e-6f * std::abs(scaleCpu[i]) + 1e-7f);
      // Early termination agrees on which side of the cutoff each pair falls.
      EXPECT_EQ(simGpu[i] < cutoff[i / m], simCpu[i] < cutoff[i / m]);
    }
  }
}

TEST_F(Kernels, BlockSsimCompareMatchesTheReference) {
  std::mt19937 random(45);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const std::uint32_t n = 5, m = 41, k = 3, e = 11 * k;
  std::vector<float> centre(n * e), blockStats(n * k * 2), mean(n), cutoff(n, -2.0f), candidates(m * e);
  for (auto& v : centre) v = 0.3f * (unit(random) - 0.5f);
  for (std::uint32_t i = 0; i < n * k; ++i) {
    blockStats[2 * i] = unit(random);
    blockStats[2 * i + 1] = 0.02f * unit(random);
  }
  for (auto& v : mean) v = unit(random);
  for (auto& v : candidates) v = unit(random);
  for (std::uint32_t c = 0; c < k; ++c) candidates[c] = 0.0f;  // a partly black candidate
  for (bool scaling : {false, true}) {
    CompareInput in{{}, centre, mean, cutoff, candidates, n, m, e, 1.0f, 1e-4f, 9e-4f, scaling};
    in.mode = CompareMode::kBlock;
    in.blockStats = blockStats;
    in.channels = k;
    std::vector<float> simGpu(n * m), scaleGpu(n * m), simCpu(n * m), scaleCpu(n * m);
    backend_->Compare(in, simGpu, scaleGpu);
    CpuBackend().Compare(in, simCpu, scaleCpu);
    for (std::uint32_t i = 0; i < n * m; ++i) {
      EXPECT_NEAR(simGpu[i], simCpu[i], 2e-5f) << "pair " << i << " scaling " << scaling;
      EXPECT_NEAR(scaleGpu[i], scaleCpu[i], 1e-6f * std::abs(scaleCpu[i]) + 1e-7f);
    }
  }
}

TEST_F(Kernels, GatherScaleMatchesTheReference) {
  std::mt19937 random(43);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<float> source(20 * 6 * 2);
  for (auto& v : source) v = unit(random);
  std::vector<std::uint32_t> sourceOffset = {0, 12, 36, 120}, targetOffset = {1, 31, 61, 91};
  std::vector<float> factor = {1.0f, 0.5f, -2.0f, 3.25f};
  GatherInput in{source, sourceOffset, factor, targetOffset, 6, 2, 5};
  std::vector<float> gpu(130, 7.0f), cpu(130, 7.0f);
  backend_->Gather(in, gpu);
  CpuBackend().Gather(in, cpu);
  EXPECT_EQ(gpu, cpu);  // one multiplication each: exact
}

TEST_F(Kernels, ColorTransformMatchesTheReference) {
  std::mt19937 random(44);
  std::uniform_real_distribution<float> exponent(-4.0f, 4.0f), unit(0.0f, 1.0f);
  const std::uint64_t count = 1000;
  std::vector<float> ldr(count * 4), hdr(count * 4);
  for (auto& v : ldr) v = unit(random);
  for (auto& v : hdr) v = std::pow(10.0f, exponent(random));
  for (std::uint32_t kind : {BTF_TRANSFORM_YCBCR, BTF_TRANSFORM_LOGLUV}) {
    for (bool inverse : {false, true}) {
      std::vector<float> source = kind == BTF_TRANSFORM_LOGLUV ? hdr : ldr;
      if (inverse) {  // feed valid encoded values
        std::vector<float> encoded(count * 3);
        CpuBackend().Transform({source, count, 4, 1, 3, 0, kind, false}, encoded);
        source = encoded;
      }
      const std::uint32_t stride = inverse ? 3 : 4, first = inverse ? 0 : 1;
      TransformInput in{source, count, stride, first, 5, 2, kind, inverse};
      std::vector<float> gpu(count * 5, 0.0f), cpu(count * 5, 0.0f);
      backend_->Transform(in, gpu);
      CpuBackend().Transform(in, cpu);
      // Relative to the pixel's largest channel: the inverse matrices mix channels of 1e-4 and
      // 1e4, and OpenCL's exp2/log2 may differ from the C library's by a few ulp.
      for (std::size_t p = 0; p < count; ++p) {
        const float scale = std::max({std::abs(cpu[p * 5 + 2]), std::abs(cpu[p * 5 + 3]), std::abs(cpu[p * 5 + 4])});
        for (std::size_t c = 0; c < 5; ++c) {
          EXPECT_NEAR(gpu[p * 5 + c], cpu[p * 5 + c], 5e-5f * scale + 1e-6f)
              << "kind " << kind << " inverse " << inverse;
        }
      }
    }
  }
}

}  // namespace
}  // namespace btf::compress
