// Onion-Slices conversions in double (contract and the fix of thesis Eq. 3.1 in onion_slices.h).
// Must stay formula-for-formula equal to data/OpenCL/common/onion_slices.h (float, kernels).
#include "btfcut/geometry/onion_slices.h"

#include <cmath>

namespace btf::geometry {
namespace {

// (x', y', z') is the light in the view-azimuth frame (x' along the view azimuth).
OnionSlices FromViewFrame(double x, double y, double z) {
  OnionSlices slices;
  slices.beta = std::atan2(x, std::hypot(y, z));
  // atan2(+-0, -0) would give +-pi for the undefined case; the contract says 0 there.
  slices.alpha = (y == 0.0 && z == 0.0) ? 0.0 : std::atan2(y, z);
  if (slices.alpha == -kPi) slices.alpha = kPi;  // keep (-pi, pi] half-open below the horizon
  slices.alpha += 0.0;                           // no negative zero
  slices.beta += 0.0;
  return slices;
}

}  // namespace

OnionSlices LightToOnionSlices(double viewAzimuth, const glm::dvec3& light) {
  const double c = std::cos(viewAzimuth);
  const double s = std::sin(viewAzimuth);
  return FromViewFrame(c * light.x + s * light.y, -s * light.x + c * light.y, light.z);
}

OnionSlices SphericalToOnionSlices(double viewAzimuth, const Spherical& light) {
  const double relativeAzimuth = light.azimuth - viewAzimuth;
  const double sinElevation = std::sin(light.elevation);
  return FromViewFrame(std::cos(relativeAzimuth) * sinElevation, std::sin(relativeAzimuth) * sinElevation,
                       std::cos(light.elevation));
}

glm::dvec3 OnionSlicesToLight(double viewAzimuth, const OnionSlices& slices) {
  const double cosBeta = std::cos(slices.beta);
  const double x = std::sin(slices.beta);
  const double y = std::sin(slices.alpha) * cosBeta;
  const double z = std::cos(slices.alpha) * cosBeta;
  const double c = std::cos(viewAzimuth);
  const double s = std::sin(viewAzimuth);
  return {c * x - s * y, s * x + c * y, z};
}

Spherical OnionSlicesToSpherical(double viewAzimuth, const OnionSlices& slices) {
  return CartesianToSpherical(OnionSlicesToLight(viewAzimuth, slices));
}

}  // namespace btf::geometry
