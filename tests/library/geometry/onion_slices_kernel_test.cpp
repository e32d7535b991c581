// The Onion-Slices smoke kernel (common/onion_slices.h as OpenCL C) on the real driver against the
// C++ double reference, on 10k fixed-seed directions plus the special cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "btfcut/geometry/onion_slices.h"
#include "btfcut/opencl/context.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/program_cache.h"

namespace btf::geometry {
namespace {

// Float kernel vs double reference fed the same float inputs. The kernel rounds the azimuth
// difference (ulp at 2 pi: 4.8e-7 rad) and OpenCL C 1.2 allows sin/cos/hypot 4 ulp and atan2 6 ulp
// (~1e-6 rad together); 2e-5 rad leaves ~10x margin, while any formula slip (a sign, a swapped
// axis) shows up as errors of 1e-3 rad and more.
constexpr double kTolerance = 2e-5;
constexpr std::size_t kRandomCount = 10000;

class OnionSlicesKernel : public ::testing::Test {
 protected:
  // One context and program per process: kernel builds take seconds on PoCL. Created lazily inside
  // the test body, because gtest reports an exception in SetUpTestSuite as "skipped", not failed.
  void SetUp() override {
    if (!context_) context_ = std::make_unique<opencl::Context>();
    if (!program_()) program_ = context_->Programs().Build("geometry/onion_slices_smoke.cl");
  }
  static void TearDownTestSuite() {
    program_ = cl::Program();
    context_.reset();
  }
  static inline std::unique_ptr<opencl::Context> context_;
  static inline cl::Program program_;
};

// Uniform in [0, 1) from the raw engine output: the same numbers with every standard library
// (std::uniform_real_distribution is implementation-defined).
double Uniform(std::mt19937& engine) { return static_cast<double>(engine() >> 8) / 16777216.0; }

TEST_F(OnionSlicesKernel, MatchesDoubleReference) {
  std::vector<cl_float2> views;
  std::vector<cl_float2> lights;
  auto add = [&](double viewElevation, double viewAzimuth, double lightElevation, double lightAzimuth) {
    views.push_back({{static_cast<float>(viewElevation), static_cast<float>(viewAzimuth)}});
    lights.push_back({{static_cast<float>(lightElevation), static_cast<float>(lightAzimuth)}});
  };
  // Special cases: poles, grazing, the azimuth seam, beta = +-90 deg (light along / against the
  // view azimuth at grazing), and below the horizon.
  for (double view : {0.0, -1e-7, kTwoPi - 1e-6, 1.0, kPi}) {
    for (double elevation : {0.0, 1e-6, kHalfPi - 1e-6, kHalfPi, 2.0, kPi}) {
      for (double offset : {0.0, kHalfPi, kPi, -kHalfPi, -1e-7, kTwoPi}) add(0.5, view, elevation, view + offset);
    }
  }
  std::mt19937 engine(20240611);
  for (std::size_t i = 0; i < kRandomCount; ++i) {
    // Uniform over the upper hemisphere (cos elevation uniform), azimuths over [0, 2 pi).
    const double viewElevation = std::acos(Uniform(engine));
    const double viewAzimuth = kTwoPi * Uniform(engine);
    const double lightElevation = std::acos(Uniform(engine));
    add(viewElevation, viewAzimuth, lightElevation, kTwoPi * Uniform(engine));
  }
  const std::size_t count = views.size();

  const cl::Context& clContext = context_->ClContext();
  cl::Buffer viewBuffer(clContext, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, count * sizeof(cl_float2), views.data());
  cl::Buffer lightBuffer(clContext, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, count * sizeof(cl_float2), lights.data());
  cl::Buffer outBuffer(clContext, CL_MEM_WRITE_ONLY, count * sizeof(cl_float2));
  cl::Kernel kernel = opencl::MakeKernel(program_, "OnionSlicesSmoke");
  kernel.setArg(0, viewBuffer);
  kernel.setArg(1, lightBuffer);
  kernel.setArg(2, outBuffer);
  kernel.setArg(3, static_cast<cl_uint>(count));
  opencl::Launch1D(context_->Queue(), kernel,
                   count);  // count is no multiple of 64: the guard matters
  std::vector<cl_float2> out(count);
  context_->Queue().enqueueReadBuffer(outBuffer, CL_TRUE, 0, count * sizeof(cl_float2), out.data());

  double worstDirection = 0.0;
  double worstBeta = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double viewAzimuth = views[i].s[1];
    const Spherical light{lights[i].s[0], lights[i].s[1]};
    const OnionSlices reference = SphericalToOnionSlices(viewAzimuth, light);
    const OnionSlices got{out[i].s[0], out[i].s[1]};
    ASSERT_FALSE(std::isnan(got.alpha) || std::isnan(got.beta)) << i;
    // alpha is compared through the direction: it is undefined at beta = +-90 deg and its weight
    // there is cos(beta) -> 0, so a plain |alpha - alpha_ref| would flag harmless cases.
    const double directionError = AngleBetween(OnionSlicesToLight(viewAzimuth, got), SphericalToCartesian(light));
    const double betaError = std::fabs(got.beta - reference.beta);
    worstDirection = std::max(worstDirection, directionError);
    worstBeta = std::max(worstBeta, betaError);
    EXPECT_LT(directionError, kTolerance)
        << "item " << i << " view azimuth " << viewAzimuth << " light " << light.elevation << "," << light.azimuth;
    EXPECT_LT(betaError, kTolerance) << "item " << i;
  }
  RecordProperty("worst_direction_error_rad", std::to_string(worstDirection));
  RecordProperty("worst_beta_error_rad", std::to_string(worstBeta));
  std::printf("%zu directions on '%s': worst direction error %.3g rad, worst beta error %.3g rad\n", count,
              context_->Info().deviceName.c_str(), worstDirection, worstBeta);
}

}  // namespace
}  // namespace btf::geometry
