// Interpolation weights of the data samplers. Everything here is per query and allocation-free,
// since the samplers call it millions of times per image.
#include "preview/lookup.h"

#include "btfcut/errors.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace btf::preview {
namespace {

std::uint64_t Wrap(long i, int n) {
  const long r = i % n;
  return static_cast<std::uint64_t>(r < 0 ? r + n : r);
}

}  // namespace

TexelWeights SpatialWeights(float x, float y, int width, int height, SpatialFilter filter) {
  TexelWeights w;
  if (filter == SpatialFilter::kNearest) {
    w.count = 1;
    w.texel[0] = Wrap(static_cast<long>(std::floor(y)), height) * width + Wrap(static_cast<long>(std::floor(x)), width);
    w.weight[0] = 1.0f;
    return w;
  }
  // Texel centres sit at i + 0.5, so a coordinate on a centre returns that texel exactly.
  const double fx = static_cast<double>(x) - 0.5, fy = static_cast<double>(y) - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const float tx = static_cast<float>(fx - x0), ty = static_cast<float>(fy - y0);
  const long ix = static_cast<long>(x0), iy = static_cast<long>(y0);
  const float weights[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
  for (int k = 0; k < 4; ++k) {
    if (weights[k] == 0.0f) continue;
    w.texel[w.count] = Wrap(iy + k / 2, height) * width + Wrap(ix + k % 2, width);
    w.weight[w.count] = weights[k];
    ++w.count;
  }
  return w;
}

DirectionSet::DirectionSet(const std::vector<geometry::Spherical>& directions) {
  if (directions.empty()) throw Error("a direction set needs at least one direction");
  vectors_.reserve(directions.size());
  for (const auto& d : directions) vectors_.push_back(geometry::SphericalToCartesian(d));
}

int DirectionSet::Weights(const glm::dvec3& direction, DirectionFilter filter, int k, int* index, float* weight) const {
  const glm::dvec3 q = glm::normalize(direction);
  if (filter == DirectionFilter::kNearest || vectors_.size() == 1) {
    int best = 0;
    double bestDot = -2.0;
    for (std::size_t i = 0; i < vectors_.size(); ++i) {
      const double d = glm::dot(q, vectors_[i]);
      if (d > bestDot) {
        bestDot = d;
        best = static_cast<int>(i);
      }
    }
    index[0] = best;
    weight[0] = 1.0f;
    return 1;
  }
  k = std::clamp(k, 1, std::min<int>(kMaxNeighbours, static_cast<int>(vectors_.size()) - 1));
  // k + 1 smallest chord lengths by insertion into a short sorted list.
  int idx[kMaxNeighbours + 1] = {};
  double dist[kMaxNeighbours + 1] = {};
  int n = 0;
  for (std::size_t i = 0; i < vectors_.size(); ++i) {
    const double d = glm::length(q - vectors_[i]);
    if (n == k + 1 && d >= dist[n - 1]) continue;
    int j = n < k + 1 ? n++ : n - 1;
    while (j > 0 && dist[j - 1] > d) {
      dist[j] = dist[j - 1];
      idx[j] = idx[j - 1];
      --j;
    }
    dist[j] = d;
    idx[j] = static_cast<int>(i);
  }
  if (dist[0] < 1e-9) {  // on a measured direction: exactly that sample
    index[0] = idx[0];
    weight[0] = 1.0f;
    return 1;
  }
  const double r = dist[k];
  double sum = 0.0;
  double raw[kMaxNeighbours];
  for (int i = 0; i < k; ++i) {
    const double s = std::max(0.0, r - dist[i]) / (r * dist[i]);
    raw[i] = s * s;
    sum += raw[i];
  }
  if (!(sum > 0.0)) {  // all k tie with the (k+1)-th: equal weights keep it continuous
    for (int i = 0; i < k; ++i) raw[i] = 1.0;
    sum = k;
  }
  for (int i = 0; i < k; ++i) {
    index[i] = idx[i];
    weight[i] = static_cast<float>(raw[i] / sum);
  }
  return k;
}

AxisWeights ClampedAxis(const std::vector<double>& nodes, double value) {
  const int n = static_cast<int>(nodes.size());
  if (n == 1 || value <= nodes.front()) return {0, 0, 0.0f};
  if (value >= nodes.back()) return {n - 1, n - 1, 0.0f};
  const int i1 = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), value) - nodes.begin());
  const int i0 = i1 - 1;
  return {i0, i1, static_cast<float>((value - nodes[i0]) / (nodes[i1] - nodes[i0]))};
}

AxisWeights WrappedAxis(const std::vector<double>& nodes, double value, double period) {
  const int n = static_cast<int>(nodes.size());
  if (n == 1) return {0, 0, 0.0f};
  double v = std::fmod(value, period);
  if (v < 0) v += period;
  if (v >= nodes.back() || v < nodes.front()) {  // the wrapping interval [back, front + period)
    double span = nodes.front() + period - nodes.back();
    double d = v >= nodes.back() ? v - nodes.back() : v + period - nodes.back();
    return {n - 1, 0, static_cast<float>(std::clamp(d / span, 0.0, 1.0))};
  }
  const int i1 = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), v) - nodes.begin());
  const int i0 = i1 - 1;
  return {i0, i1, static_cast<float>((v - nodes[i0]) / (nodes[i1] - nodes[i0]))};
}

AxisWeights Nearest(AxisWeights weights) {
  if (weights.t > 0.5f) return {weights.i1, weights.i1, 0.0f};
  return {weights.i0, weights.i0, 0.0f};
}

}  // namespace btf::preview
