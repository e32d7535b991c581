// Measurement directions of a synthetic data set: the Direction type, rings of equal elevation and
// the 81-direction sets of the Bonn UBO2003 / ATRIUM and UTIA gonioreflectometers, Bonn's 151 dome.
// Conventions: elevation from the normal (0 = normal, pi/2 = grazing), azimuth from +x towards +y.
#pragma once

#include "btfcut/geometry/coordinates.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace btf::synth {

// Radians, the library's convention (geometry/coordinates.h).
using Direction = geometry::Spherical;

// Unit vector [cos(az) sin(el), sin(az) sin(el), cos(el)], z = surface normal.
inline glm::dvec3 ToVector(Direction direction) { return geometry::SphericalToCartesian(direction); }

// `count` directions at one elevation, azimuths offset + k * 360/count. Degrees, as in the XML.
struct Ring {
  double elevationDeg = 0.0;
  int count = 1;
  double azimuthOffsetDeg = 0.0;
};

// Rings in order, each with increasing azimuth: the order of the running numbers in a data set.
std::vector<Direction> MakeDirections(const std::vector<Ring>& rings);

// The directions whose elevation lies in [minDeg, maxDeg] (inclusive, to rounding), order kept.
std::vector<Direction> WithinElevations(const std::vector<Direction>& directions, double minDeg, double maxDeg);

// The 81 rings of UBO2003 / ATRIUM / UTIA: 0 (1), 15 (6), 30 (12), 45 (18), 60 (20), 75 (24).
std::vector<Ring> Ubo81Rings();

// The 151 directions of Bonn's dome 1 (UBO2014), ten rings: 0 (1), 11 (6, offset 15), 23.5 (12),
// 30 (12, 15), 37.5 (12), 45 (18), 52.5 (18, 7.5), 60 (24), 67.5 (24, 7.5), 75 (24). btflib's table.
std::vector<Ring> Ubo151Rings();

// Whole degrees, as the data sets spell them in file names (rounded; azimuth wrapped into [0, 360)).
int ElevationDegrees(Direction direction);
int AzimuthDegrees(Direction direction);

double Radians(double degrees);
double Degrees(double radians);

}  // namespace btf::synth
