// Onion-Slices (alpha, beta) parameterisation of the light direction relative to the view azimuth
// [HFM10], in double: the reference for the float version kernels use (common/onion_slices.h).
//
// In the frame rotated about the normal so that x' points along the view azimuth (thesis Eq. 3.2):
//   light' = [sin(beta), sin(alpha) cos(beta), cos(alpha) cos(beta)]
// so beta in [-pi/2, pi/2] is the signed angle of the light out of the plane y' = 0 towards the
// view azimuth, and alpha the signed angle about x' from the normal towards +y'.
//
// The thesis' inverse (Eq. 3.1: beta = asin(sin phiI cos(thetaI - thetaV)),
// alpha = acos(cos phiI / cos beta)) is wrong twice: acos cannot return a negative alpha, so every
// light with y' < 0 maps onto its mirror image, and it divides by cos(beta) -> 0 at beta = +-90 deg
// (inf/NaN, or acos of a value > 1 after rounding). We use the signed, division-free form instead:
//   beta  = asin(x') computed as atan2(x', hypot(y', z'))  (identical for unit vectors, keeps full
//           precision near +-90 deg where asin's slope is infinite, never NaN, any vector length)
//   alpha = atan2(y', z'), and alpha = 0 at beta = +-90 deg (y' = z' = 0), where alpha is
//   undefined.
// Ranges: above the horizon (z' >= 0) alpha is in [-pi/2, pi/2]; a light below the horizon
// (elevation > pi/2, z' < 0) gets |alpha| > pi/2, alpha in (-pi, pi]. Both round-trip exactly
// through OnionSlicesToLight. tests/library/geometry/onion_slices_test.cpp proves both claims.
#pragma once

#include <glm/vec3.hpp>

#include "btfcut/geometry/coordinates.h"

namespace btf::geometry {

struct OnionSlices {
  double alpha = 0.0;  // radians, (-pi, pi]; [-pi/2, pi/2] above the horizon
  double beta = 0.0;   // radians, [-pi/2, pi/2]
};

// (alpha, beta) of a light direction of any non-zero length for a view with azimuth `viewAzimuth`
// (the view's elevation does not enter the parameterisation). The zero vector gives (0, 0).
OnionSlices LightToOnionSlices(double viewAzimuth, const glm::dvec3& light);
// Same for a light given in spherical coordinates; uses the azimuth difference directly, which is
// more accurate than going through absolute Cartesian coordinates.
OnionSlices SphericalToOnionSlices(double viewAzimuth, const Spherical& light);

// The unit light direction of (alpha, beta) for a view with azimuth `viewAzimuth`.
glm::dvec3 OnionSlicesToLight(double viewAzimuth, const OnionSlices& slices);
Spherical OnionSlicesToSpherical(double viewAzimuth, const OnionSlices& slices);

}  // namespace btf::geometry
