// Spherical <-> Cartesian conversions and azimuth wrapping (conventions in coordinates.h).
// Written with atan2/hypot so that poles, grazing angles and the azimuth seam stay accurate.
#include "btfcut/geometry/coordinates.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace btf::geometry {

double WrapAzimuth(double azimuth) {
  double wrapped = std::fmod(azimuth, kTwoPi);  // exact, in (-2 pi, 2 pi)
  if (wrapped < 0.0) wrapped += kTwoPi;
  // -1e-20 + 2 pi rounds to 2 pi, which is outside the half-open range; it is the same direction as
  // 0.
  if (wrapped >= kTwoPi) wrapped = 0.0;
  return wrapped + 0.0;  // turns -0 into +0 so callers never see a "negative" zero azimuth
}

glm::dvec3 SphericalToCartesian(const Spherical& direction) {
  const double sinElevation = std::sin(direction.elevation);
  return {std::cos(direction.azimuth) * sinElevation, std::sin(direction.azimuth) * sinElevation,
          std::cos(direction.elevation)};
}

Spherical CartesianToSpherical(const glm::dvec3& direction) {
  const double tangential = std::hypot(direction.x, direction.y);
  // atan2 instead of acos(z): no normalisation needed, no NaN for |z| > 1 from rounding, and full
  // precision next to the normal where acos' derivative is infinite.
  const double elevation = std::atan2(tangential, direction.z);
  const double azimuth = tangential == 0.0 ? 0.0 : WrapAzimuth(std::atan2(direction.y, direction.x));
  return {elevation + 0.0, azimuth};
}

double AngleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace btf::geometry
