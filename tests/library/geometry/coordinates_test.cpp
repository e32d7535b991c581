// Spherical <-> Cartesian round trips and azimuth wrapping, including poles, grazing angles, the
// seam. Tolerance 1e-5 rad as required of every conversion; double actually achieves ~1e-15.
#include "btfcut/geometry/coordinates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

namespace btf::geometry {
namespace {

constexpr double kTolerance = 1e-5;  // radians

// Circular distance of two azimuths.
double AzimuthDistance(double a, double b) {
  const double d = std::fabs(WrapAzimuth(a) - WrapAzimuth(b));
  return std::min(d, kTwoPi - d);
}

std::vector<double> Elevations() {
  std::vector<double> values{0.0, 1e-12, 1e-9, 1e-5, kHalfPi - 1e-9, kHalfPi, kHalfPi + 1e-9, kPi - 1e-9, kPi};
  for (int i = 0; i <= 90; ++i) values.push_back(kPi * i / 90.0);
  return values;
}

std::vector<double> Azimuths() {
  std::vector<double> values{0.0,   -0.0,   -1e-300,        -1e-18,         -1e-12,  -1e-6,
                             1e-12, kTwoPi, kTwoPi - 1e-12, kTwoPi + 1e-12, -kTwoPi, 3 * kTwoPi + 0.25,
                             -1e4,  1e6};
  for (int i = 0; i < 144; ++i) values.push_back(kTwoPi * i / 144.0);
  return values;
}

TEST(Coordinates, WrapAzimuthStaysInHalfOpenRange) {
  for (double azimuth : Azimuths()) {
    const double wrapped = WrapAzimuth(azimuth);
    EXPECT_GE(wrapped, 0.0) << azimuth;
    EXPECT_LT(wrapped, kTwoPi) << azimuth;
    EXPECT_FALSE(std::signbit(wrapped)) << azimuth;
    EXPECT_LT(std::fabs(std::remainder(wrapped - azimuth, kTwoPi)), 1e-9) << azimuth;
  }
  EXPECT_EQ(WrapAzimuth(kTwoPi), 0.0);
  EXPECT_EQ(WrapAzimuth(-1e-18), 0.0);  // 2 pi - 1e-18 rounds to 2 pi: the same direction as 0
  EXPECT_DOUBLE_EQ(WrapAzimuth(-1e-6), kTwoPi - 1e-6);
  EXPECT_DOUBLE_EQ(WrapAzimuth(-kHalfPi), 3 * kHalfPi);
  EXPECT_DOUBLE_EQ(WrapAzimuth(5 * kPi), kPi);
}

TEST(Coordinates, SphericalCartesianRoundTripOnDenseGrid) {
  for (double elevation : Elevations()) {
    for (double azimuth : Azimuths()) {
      const glm::dvec3 direction = SphericalToCartesian({elevation, azimuth});
      ASSERT_NEAR(glm::length(direction), 1.0, 1e-15);
      const Spherical back = CartesianToSpherical(direction);
      ASSERT_FALSE(std::isnan(back.elevation) || std::isnan(back.azimuth));
      ASSERT_GE(back.azimuth, 0.0);
      ASSERT_LT(back.azimuth, kTwoPi);
      EXPECT_NEAR(back.elevation, elevation, kTolerance) << elevation << " " << azimuth;
      if (std::sin(elevation) < 1e-12) {
        // Normal or anti-normal: the azimuth is undefined, only the direction must survive.
        EXPECT_LT(AngleBetween(SphericalToCartesian(back), direction), kTolerance);
      } else {
        EXPECT_LT(AzimuthDistance(back.azimuth, azimuth), kTolerance) << elevation << " " << azimuth;
      }
    }
  }
}

TEST(Coordinates, PolesAndBelowHorizonAreDefined) {
  EXPECT_EQ(CartesianToSpherical({0, 0, 1}).elevation, 0.0);
  EXPECT_EQ(CartesianToSpherical({0, 0, 1}).azimuth, 0.0);
  EXPECT_DOUBLE_EQ(CartesianToSpherical({0, 0, -1}).elevation, kPi);
  EXPECT_EQ(CartesianToSpherical({0, 0, -1}).azimuth, 0.0);
  EXPECT_EQ(CartesianToSpherical({0, 0, 0}).elevation, 0.0);  // zero vector: defined, not NaN
  // Below the horizon (elevation > pi/2): z < 0 and the elevation comes back unchanged.
  const glm::dvec3 below = SphericalToCartesian({2.0, 1.0});
  EXPECT_LT(below.z, 0.0);
  EXPECT_NEAR(CartesianToSpherical(below).elevation, 2.0, 1e-14);
  EXPECT_NEAR(CartesianToSpherical(below).azimuth, 1.0, 1e-14);
  // Any length: no normalisation needed, no NaN from |z| > 1.
  EXPECT_NEAR(CartesianToSpherical({1e-300, 0, 1e-300}).elevation, kPi / 4, 1e-15);
  EXPECT_NEAR(CartesianToSpherical({3, 4, 0}).elevation, kHalfPi, 1e-15);
  EXPECT_NEAR(CartesianToSpherical({0, -2, 0}).azimuth, 3 * kHalfPi, 1e-15);
}

TEST(Coordinates, AngleBetweenIsAccurateForTinyAndOppositeAngles) {
  EXPECT_NEAR(AngleBetween({1, 0, 0}, {std::cos(1e-9), std::sin(1e-9), 0}), 1e-9, 1e-20);
  EXPECT_NEAR(AngleBetween({1, 0, 0}, {-1, 1e-9, 0}), kPi - 1e-9, 1e-15);
  EXPECT_EQ(AngleBetween({0, 0, 2}, {0, 0, 5}), 0.0);
}

}  // namespace
}  // namespace btf::geometry
