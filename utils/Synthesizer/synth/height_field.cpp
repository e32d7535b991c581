// Height field baking and ray marching. Marches step half a texel horizontally, the Nyquist step of
// a bilinear field; the first hit of the view ray is refined by bisection.
#include "synth/height_field.h"

#include "synth/pattern.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btf::synth {
namespace {

constexpr std::uint32_t kHeightSalt = 0x4e16a7u;
constexpr double kStep = 0.5;
// tan(89 deg): grazing rays beyond it are marched as if at 89 deg, so that marches stay finite.
const double kMaxTan = std::tan(89.0 * std::numbers::pi / 180.0);

long Wrap(long i, int n) {
  const long r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

HeightField::HeightField(const Material& m) : width_(m.width), height_(m.height) {
  const HeightFieldParams& p = m.heightField;
  const std::size_t texels = static_cast<std::size_t>(width_) * height_;
  heights_.resize(texels);
  if (p.pattern == Pattern::kNoise) {
    heights_ = PeriodicValueNoise(width_, height_, p.scale, p.octaves, m.seed ^ kHeightSalt);
  } else {
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        double h = 0.0;
        if (p.pattern == Pattern::kWeave) {
          const WeaveSample s = Weave(x + 0.5, y + 0.5, p.scale);
          // The top thread is round across and bulges over the crossing below it.
          h = std::sqrt(std::sin(std::numbers::pi * s.across)) * (0.6 + 0.4 * std::sin(std::numbers::pi * s.along));
        } else {
          const TileSample s = Tiles(x + 0.5, y + 0.5, p.scale, std::max(1.0, p.scale / 8.0));
          h = std::min(1.0, s.edgeDistance);  // one-texel bevel
        }
        heights_[static_cast<std::size_t>(y) * width_ + x] = static_cast<float>(h);
      }
    }
  }
  double mean = 0.0;
  for (float h : heights_) mean += static_cast<double>(h);
  mean /= static_cast<double>(texels);
  min_ = 1e300;
  max_ = -1e300;
  for (float& h : heights_) {
    h = static_cast<float>((static_cast<double>(h) - mean) * p.amplitude);
    min_ = std::min(min_, static_cast<double>(h));
    max_ = std::max(max_, static_cast<double>(h));
  }
  normals_.resize(texels * 3);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      glm::dvec3 n(0, 0, 1);
      if (p.normals) {
        const double dx = 0.5 * (Texel(x + 1, y) - Texel(x - 1, y));
        const double dy = 0.5 * (Texel(x, y + 1) - Texel(x, y - 1));
        n = glm::normalize(glm::dvec3(-dx, -dy, 1.0));
      }
      float* out = &normals_[(static_cast<std::size_t>(y) * width_ + x) * 3];
      for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(n[k]);
    }
  }
}

double HeightField::Texel(long x, long y) const {
  return heights_[static_cast<std::size_t>(Wrap(y, height_)) * width_ + Wrap(x, width_)];
}

double HeightField::At(double x, double y) const {
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const long x0 = static_cast<long>(fx0), y0 = static_cast<long>(fy0);
  const double fx = x - fx0, fy = y - fy0;
  const double top = Texel(x0, y0) + (Texel(x0 + 1, y0) - Texel(x0, y0)) * fx;
  const double bottom = Texel(x0, y0 + 1) + (Texel(x0 + 1, y0 + 1) - Texel(x0, y0 + 1)) * fx;
  return top + (bottom - top) * fy;
}

glm::dvec3 HeightField::Normal(double x, double y) const {
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const long x0 = static_cast<long>(fx0), y0 = static_cast<long>(fy0);
  const double fx = x - fx0, fy = y - fy0;
  glm::dvec3 n(0.0);
  const double weights[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  for (int k = 0; k < 4; ++k) {
    if (weights[k] == 0.0) continue;
    const std::size_t t = static_cast<std::size_t>(Wrap(y0 + k / 2, height_)) * width_ + Wrap(x0 + k % 2, width_);
    n += weights[k] * glm::dvec3(normals_[t * 3], normals_[t * 3 + 1], normals_[t * 3 + 2]);
  }
  return glm::normalize(n);
}

bool HeightField::Shadowed(double x, double y, const glm::dvec3& light) const {
  const double horizontal = std::hypot(light.x, light.y);
  if (horizontal < 1e-12) return false;  // light along the normal: nothing rises above it
  const double rise = light.z > 0 ? std::max(light.z / horizontal, 1.0 / kMaxTan) : 0.0;
  if (rise <= 0.0) return true;  // at or below the horizon
  const double dx = light.x / horizontal, dy = light.y / horizontal;
  const double start = At(x, y);
  // Small tolerance: a bilinear surface must not shadow itself through rounding.
  const double tolerance = 1e-4 * std::max(1.0, max_ - min_);
  for (double s = kStep; start + s * rise <= max_; s += kStep) {
    if (At(x + s * dx, y + s * dy) > start + s * rise + tolerance) return true;
  }
  return false;
}

glm::dvec2 HeightField::ViewLookup(int i, int j, const glm::dvec3& view, bool exact) const {
  const double horizontal = std::hypot(view.x, view.y);
  if (horizontal < 1e-12) return {i, j};
  const double tanElevation = std::min(horizontal / std::max(view.z, 1e-300), kMaxTan);
  const double dx = view.x / horizontal * tanElevation, dy = view.y / horizontal * tanElevation;
  if (!exact) {
    const double h = Texel(i, j);
    return {i + h * dx, j + h * dy};
  }
  // The view ray through (i, j, 0) is (i, j) + z * (dx, dy) at height z; it enters the height
  // field's slab at max_ and must hit it by min_. Walk down to the first point under the surface.
  const auto below = [&](double z) { return At(i + z * dx, j + z * dy) >= z; };
  const double dz = std::min(kStep / tanElevation, std::max(max_ - min_, 1e-9));
  double above = max_;
  double z = max_;
  while (z > min_ && !below(z)) {
    above = z;
    z -= dz;
  }
  z = std::max(z, min_);
  double hit = z;
  for (int k = 0; k < 12 && above > hit; ++k) {  // bisection between the last point above and below
    const double mid = 0.5 * (above + hit);
    if (below(mid))
      hit = mid;
    else
      above = mid;
  }
  return {i + hit * dx, j + hit * dy};
}

}  // namespace btf::synth
