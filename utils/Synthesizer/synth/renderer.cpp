// The BTF model. Diffuse: albedo/pi * E with E = I max(0, n.l) * visibility (optionally blurred);
// emission and specular lobes on top. Every effect that is off is skipped, not computed with neutral values.
#include "synth/renderer.h"

#include "btfcut/errors.h"
#include "synth/albedo.h"
#include "synth/pattern.h"
#include "synth/specular.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btf::synth {
namespace {

long Wrap(long i, int n) {
  const long r = i % n;
  return r < 0 ? r + n : r;
}

// Bilinear, wrapping lookup into a width*height*stride map; writes `stride` values.
void SampleMap(const std::vector<float>& map, int width, int height, int stride, double x, double y, float* out) {
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const long x0 = static_cast<long>(fx0), y0 = static_cast<long>(fy0);
  const double fx = x - fx0, fy = y - fy0;
  const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  for (int c = 0; c < stride; ++c) out[c] = 0.0f;
  for (int k = 0; k < 4; ++k) {
    if (w[k] == 0.0) continue;
    const std::size_t t = static_cast<std::size_t>(Wrap(y0 + k / 2, height)) * width + Wrap(x0 + k % 2, width);
    for (int c = 0; c < stride; ++c) out[c] += static_cast<float>(w[k] * static_cast<double>(map[t * stride + c]));
  }
}

// Separable Gaussian with wrap-around, truncated at 3 sigma.
std::vector<float> GaussianBlur(const std::vector<float>& in, int width, int height, double sigma) {
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(2 * radius + 1);
  double sum = 0.0;
  for (int k = -radius; k <= radius; ++k) sum += kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& k : kernel) k /= sum;
  std::vector<float> tmp(in.size()), out(in.size());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double acc = 0.0;
      for (int k = -radius; k <= radius; ++k)
        acc += kernel[k + radius] * static_cast<double>(in[static_cast<std::size_t>(y) * width + Wrap(x + k, width)]);
      tmp[static_cast<std::size_t>(y) * width + x] = static_cast<float>(acc);
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double acc = 0.0;
      for (int k = -radius; k <= radius; ++k)
        acc += kernel[k + radius] * static_cast<double>(tmp[static_cast<std::size_t>(Wrap(y + k, height)) * width + x]);
      out[static_cast<std::size_t>(y) * width + x] = static_cast<float>(acc);
    }
  }
  return out;
}

constexpr std::uint32_t kRoughnessSalt = 0x70c6e5u;

// The factor both alphas of `lobe` are multiplied by at each texel (material.h, SpecularLobe).
std::vector<float> BakeRoughness(const Material& m, const SpecularLobe& lobe, std::uint32_t lobeIndex) {
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  std::vector<float> factor(texels, 1.0f);
  std::vector<float> noise;
  if (lobe.roughnessVariation > 0.0)
    noise =
        PeriodicValueNoise(m.width, m.height, lobe.roughnessScale, 3, m.seed ^ kRoughnessSalt ^ (lobeIndex * 0x9e37u));
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const std::size_t t = static_cast<std::size_t>(y) * m.width + x;
      double f = 1.0;
      if (!noise.empty()) f *= 1.0 + lobe.roughnessVariation * (2.0 * static_cast<double>(noise[t]) - 1.0);
      if (lobe.roughnessDrift > 0.0) f *= 1.0 + lobe.roughnessDrift * (2.0 * x / std::max(1, m.width - 1) - 1.0);
      factor[t] = static_cast<float>(f);
    }
  }
  return factor;
}

}  // namespace

Renderer::Renderer(Material material) : material_(std::move(material)) {
  Validate(material_);
  albedo_ = BakeAlbedo(material_);
  if (material_.heightField.enabled) heights_.emplace(material_);
  for (std::size_t k = 0; k < material_.specular.size(); ++k) {
    const SpecularLobe& lobe = material_.specular[k];
    roughness_.push_back(lobe.VariesSpatially() ? BakeRoughness(material_, lobe, static_cast<std::uint32_t>(k))
                                                : std::vector<float>{});
  }
}

LightState Renderer::PrepareLight(Direction light) const {
  const Material& m = material_;
  LightState state;
  state.direction = light;
  state.vector = ToVector(light);
  const double intensity = m.output.LightScale();
  if (!heights_) {
    // Flat: irradiance is the same everywhere, and blurring a constant changes nothing.
    state.uniformIrradiance = intensity * std::max(0.0, state.vector.z);
    return state;
  }
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  if (m.heightField.shadows) {
    state.shadow.resize(texels);
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x)
        state.shadow[static_cast<std::size_t>(y) * m.width + x] = heights_->Shadowed(x, y, state.vector) ? 0.0f : 1.0f;
  }
  state.irradiance.resize(texels);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const std::size_t t = static_cast<std::size_t>(y) * m.width + x;
      const double cosine = std::max(0.0, glm::dot(heights_->Normal(x, y), state.vector));
      state.irradiance[t] =
          static_cast<float>(intensity * cosine * (state.shadow.empty() ? 1.0 : static_cast<double>(state.shadow[t])));
    }
  }
  if (m.subsurface.enabled) {
    const std::vector<float> blurred = GaussianBlur(state.irradiance, m.width, m.height, m.subsurface.radius);
    const double f = m.subsurface.fraction;
    for (std::size_t t = 0; t < texels; ++t)
      state.irradiance[t] = static_cast<float>((1.0 - f) * static_cast<double>(state.irradiance[t]) +
                                               f * static_cast<double>(blurred[t]));
  }
  return state;
}

void Renderer::Render(Direction view, const LightState& light, std::span<float> out) const {
  const Material& m = material_;
  const int channels = m.channels;
  BTF_CHECK_EQ(out.size(), static_cast<std::size_t>(m.width) * m.height * channels);
  const glm::dvec3 v = ToVector(view);
  const glm::dvec3& l = light.vector;
  const double intensity = m.output.LightScale();
  const bool exactView = heights_ && m.heightField.masking;
  std::vector<float> albedo(channels);
  float irradiance = 0.0f, visibility = 1.0f;
  for (int j = 0; j < m.height; ++j) {
    for (int i = 0; i < m.width; ++i) {
      std::span<float> px = out.subspan((static_cast<std::size_t>(j) * m.width + i) * channels, channels);
      glm::dvec3 normal(0, 0, 1);
      glm::dvec2 at(i, j);  // where the view ray meets the surface (parallax)
      if (heights_) {
        const glm::dvec2 p = m.heightField.parallax ? heights_->ViewLookup(i, j, v, exactView) : glm::dvec2(i, j);
        at = p;
        SampleMap(albedo_, m.width, m.height, channels, p.x, p.y, albedo.data());
        SampleMap(light.irradiance, m.width, m.height, 1, p.x, p.y, &irradiance);
        if (!light.shadow.empty()) SampleMap(light.shadow, m.width, m.height, 1, p.x, p.y, &visibility);
        if (m.heightField.normals) normal = heights_->Normal(p.x, p.y);
      } else {
        const std::size_t t = (static_cast<std::size_t>(j) * m.width + i) * channels;
        for (int c = 0; c < channels; ++c) albedo[c] = albedo_[t + c];
        irradiance = static_cast<float>(light.uniformIrradiance);
      }
      for (int c = 0; c < channels; ++c)
        px[c] = static_cast<float>(static_cast<double>(albedo[c] * irradiance) / std::numbers::pi);
      for (std::size_t c = 0; c < m.emission.size(); ++c) px[c] += m.emission[c];
      if (!m.specular.empty() && visibility > 0.0f) {
        for (std::size_t k = 0; k < m.specular.size(); ++k) {
          const SpecularLobe& lobe = m.specular[k];
          const double scale = intensity * static_cast<double>(visibility);
          if (roughness_[k].empty()) {
            AddSpecular(lobe, MakeFrame(normal, lobe.rotation), l, v, scale, px);
            continue;
          }
          float factor = 1.0f;
          SampleMap(roughness_[k], m.width, m.height, 1, at.x, at.y, &factor);
          SpecularLobe varied = lobe;
          varied.alphaX = std::clamp(lobe.alphaX * static_cast<double>(factor), 1e-3, 1.0);
          varied.alphaY = std::clamp(lobe.alphaY * static_cast<double>(factor), 1e-3, 1.0);
          AddSpecular(varied, MakeFrame(normal, lobe.rotation), l, v, scale, px);
        }
      }
    }
  }
}

std::vector<float> Renderer::Render(Direction view, Direction light) const {
  std::vector<float> out(static_cast<std::size_t>(material_.width) * material_.height * material_.channels);
  Render(view, PrepareLight(light), out);
  return out;
}

std::vector<float> RenderImage(const Material& material, Direction view, Direction light) {
  return Renderer(material).Render(view, light);
}

}  // namespace btf::synth
