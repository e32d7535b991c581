// Direction conventions of btfcut and the spherical <-> Cartesian conversions every tool shares.
// Onion-Slices (alpha, beta): onion_slices.h; the float twin for kernels: common/onion_slices.h.
//
// Conventions (also docs/coordinates.md):
//   - Right-handed frame of the material surface: z = surface normal, x along the image's columns
//     (increasing column index), y along its rows (increasing row index).
//   - elevation: angle from the normal, 0 = along the normal, pi/2 = grazing. The data sets call it
//     theta, the MLVQ thesis calls it phi.
//   - azimuth: angle in the tangent plane from +x towards +y, in [0, 2*pi). The thesis' theta.
//   - Direction = [cos(azimuth) sin(elevation), sin(azimuth) sin(elevation), cos(elevation)]
//     (thesis Eq. 3.2, first line). Directions point away from the surface, to light or camera.
//   - Elevation > pi/2 is a direction below the horizon (z < 0). It is not an error: the formulas
//     stay valid and conversions return it unchanged (CartesianToSpherical returns elevation in
//     [0, pi]). No conversion produces NaN for finite input (no asin/acos of computed values).
#pragma once

#include <glm/vec3.hpp>
#include <numbers>

namespace btf::geometry {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kHalfPi = 0.5 * std::numbers::pi;

struct Spherical {
  double elevation = 0.0;  // radians from the normal; [0, pi/2] above the surface, up to pi below
  double azimuth = 0.0;    // radians from +x towards +y
  bool operator==(const Spherical&) const = default;  // exact: used by file-header comparisons
};

// Wraps any finite angle into [0, 2*pi). Tiny negative angles give values just below 2*pi, or 0
// where that would round to 2*pi itself; -0 gives +0. Non-finite input gives NaN (fmod's contract).
double WrapAzimuth(double azimuth);

// Unit direction of (elevation, azimuth); any finite angles are accepted (Eq. 3.2 as written).
glm::dvec3 SphericalToCartesian(const Spherical& direction);

// (elevation, azimuth) of a direction of any non-zero length: elevation in [0, pi], azimuth in
// [0, 2*pi). Where the azimuth is undefined (x = y = 0: the normal, the anti-normal, the zero
// vector) it is 0; the zero vector gives elevation 0.
Spherical CartesianToSpherical(const glm::dvec3& direction);

// Angle in [0, pi] between two non-zero directions; atan2 form, accurate for tiny and near-pi
// angles (acos of the dot product loses half the digits there).
double AngleBetween(const glm::dvec3& a, const glm::dvec3& b);

}  // namespace btf::geometry
