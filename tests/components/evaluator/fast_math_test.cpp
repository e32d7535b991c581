// The fast straight-line functions of common/onion_slices.h and evaluator_common.h against the
// double reference (stated maximum errors), and the branch-free taps (and the C++ batch's vector
// form of the angular ones) against the reference taps.
#include "axis_taps_batch.h"
#include "btfcut/geometry/onion_slices.h"
#include "common/onion_slices.h"
#include "evaluator/evaluator_common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace btf {
namespace {

constexpr double kPi = std::numbers::pi;

// Angle difference folded into [-pi, pi]: alpha = pi and -pi are the same direction.
double AngleError(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

// BtfMaxF/BtfMinF are the C++ taps' fmax/fmin (inline, so loops vectorise): the C library's values
// bit for bit, NaN operands and the order of signed zeros included.
TEST(FastMath, MaxAndMinAreTheCLibrarysBitForBit) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, inf, -inf, nan, -nan, 1e-45f, -1e-45f, 3.4e38f};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 2000; ++i) v.push_back(u(rng));
  const auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b); };
  std::size_t differ = 0;
  for (float a : v) {
    for (float b : v) {
      volatile float va = a, vb = b;  // the library's functions, not a folded builtin
      if (!same(shared::BtfMaxF(a, b), std::fmax(float(va), float(vb)))) ++differ;
      if (!same(shared::BtfMinF(a, b), std::fmin(float(va), float(vb)))) ++differ;
    }
  }
  EXPECT_EQ(differ, 0u);
}

TEST(FastMath, SinCosWithinTheStatedError) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(static_cast<float>(-64 * kPi), static_cast<float>(64 * kPi));
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    const float x = i < 1000 ? static_cast<float>(i) * 0.25f * static_cast<float>(kPi) : u(rng);
    const shared::BtfSinCosF f = shared::BtfFastSinCosF(x);
    worst = std::max({worst, std::abs(double(f.s) - std::sin(double(x))), std::abs(double(f.c) - std::cos(double(x)))});
  }
  EXPECT_LE(worst, 1.2e-7);
  // Far outside the range the evaluator uses it degrades slowly, and never gives NaN.
  const shared::BtfSinCosF far = shared::BtfFastSinCosF(1e5f);
  EXPECT_NEAR(far.s, std::sin(1e5), 1e-6);
  EXPECT_NEAR(far.c, std::cos(1e5), 1e-6);
  EXPECT_TRUE(std::isnan(shared::BtfFastSinCosF(std::numeric_limits<float>::infinity()).s));
  EXPECT_TRUE(std::isnan(shared::BtfFastSinCosF(std::numeric_limits<float>::quiet_NaN()).c));
}

TEST(FastMath, Atan2WithinTheStatedErrorAndSignedZeros) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::uniform_real_distribution<float> e(-30.0f, 30.0f);
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    const float scale = std::exp2(e(rng));
    const float y = u(rng) * scale, x = u(rng) * scale;
    worst = std::max(worst, std::abs(double(shared::BtfFastAtan2F(y, x)) - std::atan2(double(y), double(x))));
  }
  EXPECT_LE(worst, 3e-7);
  for (float y : {0.0f, -0.0f, 1.0f, -1.0f, 3e-38f}) {
    for (float x : {0.0f, -0.0f, 1.0f, -1.0f, 2e-38f}) {
      const float want = std::atan2(y, x);
      const float got = shared::BtfFastAtan2F(y, x);
      EXPECT_NEAR(got, want, 3e-7) << y << ", " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::isnan(shared::BtfFastAtan2F(std::numeric_limits<float>::quiet_NaN(), 1.0f)));
}

// Float inputs limit both float forms alike (lightAzimuth - viewAzimuth rounds; alpha is
// ill-conditioned next to the poles of the slices): the fast form must stay within 3e-7 rad of the
// exact float form (alpha's error weighted by cos(beta), the distance it makes on the sphere), and
// no further from the double reference than the exact form plus 3e-6 (the unweighted alpha).
TEST(FastMath, OnionSlicesWithinTheStatedErrorOfTheExactForm) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  double fastToExact = 0, fastToDouble = 0, exactToDouble = 0;
  const auto account = [&](const shared::BtfOnionSlicesF& f, const shared::BtfOnionSlicesF& e,
                           const geometry::OnionSlices& d) {
    // An alpha error counts as the distance on the sphere it makes: times cos(beta).
    fastToExact =
        std::max({fastToExact, AngleError(f.alpha, e.alpha) * std::cos(d.beta), double(std::abs(f.beta - e.beta))});
    fastToDouble = std::max({fastToDouble, AngleError(f.alpha, d.alpha), std::abs(double(f.beta) - d.beta)});
    exactToDouble = std::max({exactToDouble, AngleError(e.alpha, d.alpha), std::abs(double(e.beta) - d.beta)});
  };
  for (int i = 0; i < 200000; ++i) {
    const float viewAzimuth = static_cast<float>(2 * kPi) * u(rng);
    // The whole sphere of lights: below the horizon too (|alpha| > pi/2).
    const float elevation = static_cast<float>(kPi) * u(rng);
    const float azimuth = static_cast<float>(2 * kPi) * u(rng);
    account(shared::BtfSphericalToOnionSlicesFastF(viewAzimuth, elevation, azimuth),
            shared::BtfSphericalToOnionSlicesF(viewAzimuth, elevation, azimuth),
            geometry::SphericalToOnionSlices(viewAzimuth, geometry::Spherical{elevation, azimuth}));
    // Cartesian lights of any length: the fast form normalises by the largest component.
    const float length = std::exp2(120.0f * u(rng) - 60.0f);
    const shared::BtfDirectionF l{(2 * u(rng) - 1) * length, (2 * u(rng) - 1) * length, (2 * u(rng) - 1) * length};
    account(shared::BtfLightToOnionSlicesFastF(viewAzimuth, l), shared::BtfLightToOnionSlicesF(viewAzimuth, l),
            geometry::LightToOnionSlices(viewAzimuth, glm::dvec3{l.x, l.y, l.z}));
  }
  EXPECT_LE(fastToExact, 3e-7);
  EXPECT_LE(fastToDouble, exactToDouble + 3e-6) << "exact float form: " << exactToDouble;
  // The conventions of the exact form: alpha = 0 at the poles, pi (not -pi) behind.
  EXPECT_EQ(shared::BtfOnionSlicesFromViewFrameFastF(1.0f, 0.0f, 0.0f).alpha, 0.0f);
  EXPECT_FLOAT_EQ(shared::BtfOnionSlicesFromViewFrameFastF(1.0f, 0.0f, 0.0f).beta, static_cast<float>(kPi / 2));
  EXPECT_EQ(shared::BtfOnionSlicesFromViewFrameFastF(0.0f, -0.0f, -1.0f).alpha, BTF_PI_F);
  EXPECT_EQ(shared::BtfLightToOnionSlicesFastF(0.3f, shared::BtfDirectionF{0, 0, 0}).alpha, 0.0f);
}

TEST(FastMath, VectorAnglesWithinTheStatedError) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const float s = std::exp2(40.0f * u(rng));
    const float x = u(rng) * s, y = u(rng) * s, z = u(rng) * s;
    worst = std::max(worst, AngleError(shared::BtfVectorAzimuthFast(x, y), shared::BtfVectorAzimuth(x, y)));
    worst = std::max(worst,
                     double(std::abs(shared::BtfVectorElevationFast(x, y, z) - shared::BtfVectorElevation(x, y, z))));
  }
  EXPECT_LE(worst, 6e-7);
  EXPECT_EQ(shared::BtfVectorAzimuthFast(0.0f, 0.0f), 0.0f);
}

// Every case of the taps: the branch-free form must give the reference's taps bit for bit, or the
// golden files would see which one ran.
TEST(FastMath, BranchFreeTapsEqualTheReferenceTaps) {
  const float pi = static_cast<float>(kPi);
  std::vector<std::vector<float>> axes;
  std::vector<float> uniform, azimuth, nonUniform, pair = {0.1f, 0.7f};
  for (int i = 0; i < 11; ++i) uniform.push_back(-pi / 2 + static_cast<float>(i) * pi / 10);
  for (int i = 0; i < 16; ++i) azimuth.push_back(static_cast<float>(i) * pi / 8);
  for (int i = 0; i < 9; ++i) nonUniform.push_back(0.02f * static_cast<float>(i * i));
  axes = {uniform, azimuth, nonUniform, pair, {0.5f}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-8.0f, 8.0f);
  for (const auto& axis : axes) {
    const std::uint32_t n = static_cast<std::uint32_t>(axis.size());
    std::vector<float> inverseSteps = {0.0f};
    if (n >= 2) inverseSteps.push_back(static_cast<float>((n - 1) / (double(axis.back()) - axis.front())));
    // Non-finite, zeros and denormals, and magnitudes where floor(c / 2 pi) is exact by itself
    // (>= 2^23) or overflows an int (the vector form's floor must not take that path).
    std::vector<float> coords = {std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(),
                                 0.0f,
                                 -0.0f,
                                 1e-45f,
                                 -1e-45f,
                                 1e-39f,
                                 3.4e38f,
                                 -3.4e38f,
                                 5.3e7f,
                                 -5.3e7f,
                                 1e9f,
                                 -1e9f,
                                 1.4e10f,
                                 -1.4e10f};
    for (float s : axis) {
      for (float c : {s, std::nextafter(s, -10.0f), std::nextafter(s, 10.0f), s + 2 * pi, s - 2 * pi})
        coords.push_back(c);
    }
    for (std::size_t i = 0; i + 1 < axis.size(); ++i) coords.push_back(0.5f * (axis[i] + axis[i + 1]));
    for (int i = 0; i < 20000; ++i) coords.push_back(u(rng));
    for (float inverseStep : inverseSteps) {
      // The non-uniform axis must not take the closed form (the model never gives it one).
      if (inverseStep > 0 && &axis == &axes[2]) continue;
      for (int periodic = 0; periodic < 2; ++periodic) {
        for (int nearest = 0; nearest < 2; ++nearest) {
          // The C++ batch's vector form (eight lanes), over all coordinates at once.
          std::vector<float> padded = coords;
          padded.resize((coords.size() + eval::kAxisTapLanes - 1) / eval::kAxisTapLanes * eval::kAxisTapLanes, 0.0f);
          std::vector<std::uint32_t> i0(padded.size()), i1(padded.size());
          std::vector<float> w(padded.size());
          eval::AxisTapsBatch(axis.data(), n, padded.data(), padded.size(), periodic, nearest, inverseStep, i0.data(),
                              i1.data(), w.data());
          for (std::size_t q = 0; q < coords.size(); ++q) {
            const float c = coords[q];
            const shared::BtfTaps a = shared::BtfAxisTaps(axis.data(), n, c, periodic, nearest);
            const shared::BtfTaps b = shared::BtfAxisTapsFlat(axis.data(), n, c, periodic, nearest, inverseStep);
            ASSERT_TRUE(a.i0 == b.i0 && a.i1 == b.i1 && std::memcmp(&a.w, &b.w, sizeof a.w) == 0)
                << "n " << n << " c " << c << " periodic " << periodic << " nearest " << nearest << " inverseStep "
                << inverseStep << ": " << a.i0 << " " << a.i1 << " " << a.w << " vs " << b.i0 << " " << b.i1 << " "
                << b.w;
            ASSERT_TRUE(a.i0 == i0[q] && a.i1 == i1[q] && std::memcmp(&a.w, &w[q], sizeof a.w) == 0)
                << "vector form: n " << n << " c " << c << " periodic " << periodic << " nearest " << nearest
                << " inverseStep " << inverseStep << ": " << a.i0 << " " << a.i1 << " " << a.w << " vs " << i0[q] << " "
                << i1[q] << " " << w[q];
          }
        }
      }
    }
  }
}

TEST(FastMath, BranchFreeTexelTapsEqualTheReferenceTaps) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<float> coords = {std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(),
                               0.0f,
                               -0.0f,
                               1.0f,
                               0.5f};
  for (int i = 0; i < 20000; ++i) coords.push_back(u(rng));
  for (std::uint32_t size : {1u, 2u, 5u, 32u}) {
    for (std::uint32_t i = 0; i <= 2 * size; ++i)
      coords.push_back((static_cast<float>(i) * 0.5f) / static_cast<float>(size));
    for (int wrap : {BTF_WRAP_TILE, BTF_WRAP_CLAMP}) {
      for (int bilinear = 0; bilinear < 2; ++bilinear) {
        for (float c : coords) {
          const shared::BtfTaps a = shared::BtfTexelTaps(c, size, wrap, bilinear);
          const shared::BtfTaps b = shared::BtfTexelTapsFlat(c, size, wrap, bilinear);
          ASSERT_TRUE(a.i0 == b.i0 && a.i1 == b.i1 && std::memcmp(&a.w, &b.w, sizeof a.w) == 0)
              << "size " << size << " u " << c << " wrap " << wrap << " bilinear " << bilinear;
        }
      }
    }
  }
}

}  // namespace
}  // namespace btf
