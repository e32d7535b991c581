// The ground truth: linear radiance of every texel of a material for one view and one light.
// Whole images, because light bleeding blurs the irradiance of the whole surface.
#pragma once

#include "synth/directions.h"
#include "synth/height_field.h"
#include "synth/material.h"

#include <optional>
#include <span>
#include <vector>

namespace btf::synth {

// What depends on the light only (shadows, blurred irradiance); reused for every view.
struct LightState {
  Direction direction;
  glm::dvec3 vector{0, 0, 1};
  std::vector<float> shadow;       // width*height visibility in [0, 1]; empty: fully lit
  std::vector<float> irradiance;   // width*height diffuse irradiance; empty: uniform
  double uniformIrradiance = 0.0;  // when `irradiance` is empty
};

// Radiance in the units of the light: a white Lambertian texel lit along the normal with
// Output::intensity = 1, exposure = 0 returns albedo / pi. Thread-safe after construction.
class Renderer {
 public:
  // Validates the material and bakes albedo and height field (reads the albedo image, if any).
  explicit Renderer(Material material);

  const Material& GetMaterial() const { return material_; }
  const std::vector<float>& Albedo() const { return albedo_; }                    // width*height*channels
  const HeightField* Heights() const { return heights_ ? &*heights_ : nullptr; }  // null: flat

  LightState PrepareLight(Direction light) const;
  // `out`: width*height*channels floats, interleaved, row-major (image row = y).
  void Render(Direction view, const LightState& light, std::span<float> out) const;
  std::vector<float> Render(Direction view, Direction light) const;

 private:
  Material material_;
  std::vector<float> albedo_;
  std::optional<HeightField> heights_;
  // Per lobe: width*height roughness factors (empty when the lobe's roughness does not vary).
  std::vector<std::vector<float>> roughness_;
};

// One-off convenience: bakes the material for every call (use a Renderer for many directions).
std::vector<float> RenderImage(const Material& material, Direction view, Direction light);

}  // namespace btf::synth
