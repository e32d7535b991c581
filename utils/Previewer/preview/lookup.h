// Interpolation weights shared by the data samplers: texels (nearest / bilinear, repeating), a
// measured direction set (nearest / k-nearest Shepard) and one axis of a grid (clamped / wrapped).
#pragma once

#include "btfcut/geometry/coordinates.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace btf::preview {

// "4D or 6D" interpolation (thesis 6.4): nearest texel, or bilinear between texel centres.
enum class SpatialFilter { kNearest, kBilinear };

// Up to four texels and weights summing to 1; the texture repeats in both directions (tiling).
struct TexelWeights {
  int count = 0;
  std::array<std::uint64_t, 4> texel{};  // y * width + x
  std::array<float, 4> weight{};
};
TexelWeights SpatialWeights(float x, float y, int width, int height, SpatialFilter filter);

enum class DirectionFilter { kNearest, kShepard };

// Weights over a set of measured directions. Nearest: the direction of smallest angle. Shepard:
// the k nearest with Franke-Little weights ((R - d) / (R d))^2, R = distance of the (k+1)-th
// nearest: exact at measured directions, continuous everywhere (a neighbour's weight reaches 0
// just as it leaves the set), no triangulation needed. Distances are chord lengths (monotonic in
// the angle, no trigonometry).
class DirectionSet {
 public:
  static constexpr int kMaxNeighbours = 8;
  explicit DirectionSet(const std::vector<geometry::Spherical>& directions);
  std::size_t Size() const { return vectors_.size(); }
  // Fills up to kMaxNeighbours indices and weights; returns how many.
  int Weights(const glm::dvec3& direction, DirectionFilter filter, int k, int* index, float* weight) const;

 private:
  std::vector<glm::dvec3> vectors_;
};

// value(q) = (1 - t) * node[i0] + t * node[i1] along one grid axis.
struct AxisWeights {
  int i0 = 0;
  int i1 = 0;
  float t = 0.0f;
};
// Nodes sorted ascending; values outside [front, back] clamp to the end node.
AxisWeights ClampedAxis(const std::vector<double>& nodes, double value);
// Nodes sorted ascending in [0, period); between the last node and the first + period the axis wraps.
AxisWeights WrappedAxis(const std::vector<double>& nodes, double value, double period);
// Nearest instead of linear: t becomes 0 (i0) or 1 (i1), whichever node is closer.
AxisWeights Nearest(AxisWeights weights);

}  // namespace btf::preview
