// Direction sets and conversions of the synthesizer; everything else works in radians and vectors.
// The rings are the public layouts' own, so a generated set matches a measured one direction by direction.
#include "synth/directions.h"

#include <cmath>
#include <numbers>

namespace btf::synth {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

std::vector<Direction> MakeDirections(const std::vector<Ring>& rings) {
  std::vector<Direction> directions;
  for (const Ring& ring : rings) {
    for (int k = 0; k < ring.count; ++k) {
      const double azimuthDeg = ring.azimuthOffsetDeg + 360.0 * k / ring.count;
      directions.push_back({Radians(ring.elevationDeg), Radians(azimuthDeg)});
    }
  }
  return directions;
}

std::vector<Direction> WithinElevations(const std::vector<Direction>& directions, double minDeg, double maxDeg) {
  // Ring elevations went through Radians(); the slack keeps a bound equal to a ring's elevation inside.
  constexpr double kSlackDeg = 1e-9;
  std::vector<Direction> kept;
  for (const Direction& d : directions) {
    const double deg = Degrees(d.elevation);
    if (deg >= minDeg - kSlackDeg && deg <= maxDeg + kSlackDeg) kept.push_back(d);
  }
  return kept;
}

std::vector<Ring> Ubo81Rings() { return {{0, 1, 0}, {15, 6, 0}, {30, 12, 0}, {45, 18, 0}, {60, 20, 0}, {75, 24, 0}}; }

std::vector<Ring> Ubo151Rings() {
  return {{0, 1, 0},   {11, 6, 15},     {23.5, 12, 0}, {30, 12, 15},    {37.5, 12, 0},
          {45, 18, 0}, {52.5, 18, 7.5}, {60, 24, 0},   {67.5, 24, 7.5}, {75, 24, 0}};
}

int ElevationDegrees(Direction direction) { return static_cast<int>(std::lround(Degrees(direction.elevation))); }

int AzimuthDegrees(Direction direction) {
  // Rounded before wrapping so that 359.9999 becomes 0, never 360.
  long degrees = std::lround(Degrees(direction.azimuth)) % 360;
  if (degrees < 0) degrees += 360;
  return static_cast<int>(degrees);
}

}  // namespace btf::synth
