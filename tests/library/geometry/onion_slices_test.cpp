// Onion-Slices (alpha, beta) in double: round trips over the whole sphere, beta = +-90 deg, and the
// proof that the thesis' Eq. 3.1 loses alpha's sign (and divides by zero) while our signed form
// does not.
#include "btfcut/geometry/onion_slices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/onion_slices.h"

namespace btf::geometry {
namespace {

constexpr double kTolerance = 1e-5;  // radians, direction -> (alpha, beta) -> direction

// Thesis Eq. 3.1 exactly as printed (phi = elevation, theta = azimuth): the formula we must not
// use.
OnionSlices ThesisEq31(double viewAzimuth, const Spherical& light) {
  OnionSlices slices;
  slices.beta = std::asin(std::sin(light.elevation) * std::cos(light.azimuth - viewAzimuth));
  slices.alpha = std::acos(std::cos(light.elevation) / std::cos(slices.beta));
  return slices;
}

std::vector<double> ViewAzimuths() {
  return {0.0, -1e-12, 1e-12, kTwoPi - 1e-12, 0.3, kHalfPi, 2.5, kPi, 4.0, 3 * kHalfPi, 6.0};
}

std::vector<Spherical> Lights(double maxElevation) {
  std::vector<Spherical> lights;
  std::vector<double> elevations{0.0, 1e-9, kHalfPi - 1e-9, kHalfPi};
  for (int i = 0; i <= 45; ++i) elevations.push_back(maxElevation * i / 45.0);
  std::vector<double> azimuths{-1e-12, -1e-18, kTwoPi - 1e-12, kTwoPi};
  for (int i = 0; i < 72; ++i) azimuths.push_back(kTwoPi * i / 72.0);
  for (double elevation : elevations) {
    if (elevation > maxElevation) continue;
    for (double azimuth : azimuths) lights.push_back({elevation, azimuth});
  }
  return lights;
}

TEST(OnionSlices, RoundTripOverUpperHemisphere) {
  for (double view : ViewAzimuths()) {
    for (const Spherical& light : Lights(kHalfPi)) {
      const glm::dvec3 direction = SphericalToCartesian(light);
      for (const OnionSlices slices : {LightToOnionSlices(view, direction), SphericalToOnionSlices(view, light)}) {
        ASSERT_FALSE(std::isnan(slices.alpha) || std::isnan(slices.beta));
        ASSERT_LE(std::fabs(slices.alpha), kHalfPi + 1e-12);  // above the horizon
        ASSERT_LE(std::fabs(slices.beta), kHalfPi);
        EXPECT_LT(AngleBetween(OnionSlicesToLight(view, slices), direction), kTolerance)
            << "view " << view << " light " << light.elevation << "," << light.azimuth;
      }
    }
  }
}

TEST(OnionSlices, RoundTripBelowHorizonIsDefined) {
  for (double view : ViewAzimuths()) {
    for (const Spherical& light : Lights(kPi)) {
      const OnionSlices slices = SphericalToOnionSlices(view, light);
      ASSERT_FALSE(std::isnan(slices.alpha) || std::isnan(slices.beta));
      ASSERT_GT(slices.alpha, -kPi);
      ASSERT_LE(slices.alpha, kPi);
      EXPECT_LT(AngleBetween(OnionSlicesToLight(view, slices), SphericalToCartesian(light)), kTolerance);
      if (std::cos(light.elevation) < -1e-9) {
        EXPECT_GT(std::fabs(slices.alpha), kHalfPi);
      }
    }
  }
}

TEST(OnionSlices, MatchesEquation32InTheViewFrame) {
  // View azimuth 0: x' = x, so Eq. 3.2's second line must hold literally.
  for (double alpha : {-1.5, -0.4, 0.0, 0.7, 1.5}) {
    for (double beta : {-1.5, -0.2, 0.0, 0.9, 1.5}) {
      const glm::dvec3 light = OnionSlicesToLight(0.0, {alpha, beta});
      EXPECT_NEAR(light.x, std::sin(beta), 1e-15);
      EXPECT_NEAR(light.y, std::sin(alpha) * std::cos(beta), 1e-15);
      EXPECT_NEAR(light.z, std::cos(alpha) * std::cos(beta), 1e-15);
      const OnionSlices back = LightToOnionSlices(0.0, light);
      EXPECT_NEAR(back.alpha, alpha, 1e-14);
      EXPECT_NEAR(back.beta, beta, 1e-14);
    }
  }
  // x' follows the view azimuth: a grazing light towards the view azimuth has beta = +90 deg.
  EXPECT_NEAR(SphericalToOnionSlices(1.0, {kHalfPi, 1.0}).beta, kHalfPi, 1e-15);
  EXPECT_NEAR(SphericalToOnionSlices(1.0, {kHalfPi, 1.0 + kPi}).beta, -kHalfPi, 1e-15);
}

TEST(OnionSlices, BetaPlusMinus90HasAlphaZero) {
  for (double view : ViewAzimuths()) {
    const glm::dvec3 along(std::cos(view), std::sin(view), 0.0);
    for (const glm::dvec3& light : {along, -along}) {
      // Exact y' = z' = 0 only for view 0 and pi/2 multiples; elsewhere y' is a rounding residue
      // and alpha is ill-conditioned but harmless: cos(beta) ~ 1e-16 multiplies it.
      const OnionSlices slices = LightToOnionSlices(view, light);
      EXPECT_NEAR(std::fabs(slices.beta), kHalfPi, 1e-7);
      EXPECT_FALSE(std::isnan(slices.alpha));
      EXPECT_LT(AngleBetween(OnionSlicesToLight(view, slices), light), kTolerance);
    }
  }
  const OnionSlices plus = LightToOnionSlices(0.0, {1, 0, 0});
  const OnionSlices minus = LightToOnionSlices(0.0, {-1, 0, 0});
  EXPECT_EQ(plus.alpha, 0.0);
  EXPECT_EQ(plus.beta, kHalfPi);
  EXPECT_EQ(minus.alpha, 0.0);  // atan2(0, -0) would say pi: the contract says 0
  EXPECT_EQ(minus.beta, -kHalfPi);
  EXPECT_EQ(LightToOnionSlices(0.0, {-1, -0.0, -0.0}).alpha, 0.0);
  // Any alpha at beta = +-90 deg is the same direction.
  for (double alpha : {-1.0, 0.0, 2.0}) {
    EXPECT_LT(AngleBetween(OnionSlicesToLight(0.3, {alpha, kHalfPi}), {std::cos(0.3), std::sin(0.3), 0}), 1e-15);
  }
}

TEST(OnionSlices, ThesisEquation31FailsWhereOursRoundTrips) {
  const double view = 1.0;
  // A light with y' < 0 (alpha < 0): Eq. 3.1's acos returns +|alpha|, the mirror image.
  const OnionSlices truth{-0.5, 0.3};
  const glm::dvec3 light = OnionSlicesToLight(view, truth);
  const Spherical lightSpherical = CartesianToSpherical(light);

  const OnionSlices thesis = ThesisEq31(view, lightSpherical);
  EXPECT_NEAR(thesis.alpha, 0.5, 1e-12);                                  // sign lost
  EXPECT_GT(AngleBetween(OnionSlicesToLight(view, thesis), light), 0.9);  // ~2 * 0.5 * cos(0.3)

  const OnionSlices ours = SphericalToOnionSlices(view, lightSpherical);
  EXPECT_NEAR(ours.alpha, truth.alpha, 1e-12);
  EXPECT_NEAR(ours.beta, truth.beta, 1e-12);
  EXPECT_LT(AngleBetween(OnionSlicesToLight(view, ours), light), 1e-12);

  // For alpha > 0 Eq. 3.1 agrees: the failure is exactly the sign.
  const glm::dvec3 mirrored = OnionSlicesToLight(view, {0.5, 0.3});
  EXPECT_NEAR(ThesisEq31(view, CartesianToSpherical(mirrored)).alpha, 0.5, 1e-12);

  // Next to beta = 90 deg: sin(phi) rounds to 1, cos(beta) ~ 6e-17 < cos(phi) = 1e-9 and acos(>1)
  // is NaN.
  const Spherical nearGrazing{kHalfPi - 1e-9, view};
  EXPECT_TRUE(std::isnan(ThesisEq31(view, nearGrazing).alpha));
  const OnionSlices robust = SphericalToOnionSlices(view, nearGrazing);
  EXPECT_FALSE(std::isnan(robust.alpha));
  EXPECT_LT(AngleBetween(OnionSlicesToLight(view, robust), SphericalToCartesian(nearGrazing)), 1e-12);
}

TEST(OnionSlices, SharedFloatHeaderMatchesDoubleReferenceInCpp) {
  // The same header the kernels include, compiled as C++: float vs double, see the kernel test.
  constexpr double kFloatTolerance = 2e-5;
  for (double view : ViewAzimuths()) {
    for (const Spherical& light : Lights(kPi)) {
      const float viewF = static_cast<float>(view);
      const float elevationF = static_cast<float>(light.elevation);
      const float azimuthF = static_cast<float>(light.azimuth);
      const shared::BtfOnionSlicesF got = shared::BtfSphericalToOnionSlicesF(viewF, elevationF, azimuthF);
      const Spherical exactInput{elevationF, azimuthF};
      const glm::dvec3 expected = SphericalToCartesian(exactInput);
      const OnionSlices gotD{got.alpha, got.beta};
      EXPECT_LT(AngleBetween(OnionSlicesToLight(viewF, gotD), expected), kFloatTolerance);
      EXPECT_NEAR(got.beta, SphericalToOnionSlices(viewF, exactInput).beta, kFloatTolerance);
      const shared::BtfDirectionF back = shared::BtfOnionSlicesToLightF(viewF, got);
      EXPECT_LT(AngleBetween({back.x, back.y, back.z}, expected), kFloatTolerance);
      const shared::BtfOnionSlicesF fromVector = shared::BtfLightToOnionSlicesF(
          viewF, {static_cast<float>(expected.x), static_cast<float>(expected.y), static_cast<float>(expected.z)});
      EXPECT_LT(AngleBetween(OnionSlicesToLight(viewF, {fromVector.alpha, fromVector.beta}), expected),
                kFloatTolerance);
    }
  }
}

}  // namespace
}  // namespace btf::geometry
