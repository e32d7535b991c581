// Height-field microgeometry: heights in texel widths (zero mean, wrapping), shading normals, and
// the two ray marches of the model: towards the light (cast shadows) and from the viewer (masking).
#pragma once

#include "synth/material.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace btf::synth {

class HeightField {
 public:
  // Bakes the material's height pattern; material.heightField.enabled must be true.
  explicit HeightField(const Material& material);

  int Width() const { return width_; }
  int Height() const { return height_; }
  double MinHeight() const { return min_; }
  double MaxHeight() const { return max_; }
  // Positions are in texels, texel (i, j) at (i, j); bilinear, wrapping at the borders.
  double At(double x, double y) const;
  glm::dvec3 Normal(double x, double y) const;
  // True when the height field blocks the ray from the surface point at (x, y) towards `light`.
  bool Shadowed(double x, double y, const glm::dvec3& light) const;
  // The surface position that image texel (i, j) shows from direction `view`: `exact` marches the
  // view ray to its first hit (parallax with masking), otherwise height * tan(elevation) offset.
  glm::dvec2 ViewLookup(int i, int j, const glm::dvec3& view, bool exact) const;

 private:
  double Texel(long x, long y) const;
  int width_, height_;
  std::vector<float> heights_;
  std::vector<float> normals_;  // 3 per texel
  double min_ = 0.0, max_ = 0.0;
};

}  // namespace btf::synth
