// Defaults and consistency checks of a Material, shared by the XML loader and code-built materials.
// Cross-field rules live here once so that both paths reject the same things.
#include "synth/material.h"

#include "btfcut/errors.h"
#include "synth/material_check.h"

#include <fmt/format.h>
#include <cmath>

namespace btf::synth {

double OutputParams::LightScale() const { return intensity * std::exp2(exposure); }

Material DefaultMaterial(int width, int height, int channels) {
  Material material;
  material.width = width;
  material.height = height;
  material.channels = channels;
  material.albedo.colorA.assign(channels, 0.5f);
  material.albedo.colorB.assign(channels, 0.5f);
  material.views = MakeDirections(Ubo81Rings());
  material.lights = material.views;
  if (channels != 3) {
    material.output.layout = Layout::kUtia;
    material.output.format = ImageFormat::kExr;
  }
  return material;
}

std::string FindProblem(const Material& m) {
  if (m.width < 1 || m.height < 1 || m.width > 16384 || m.height > 16384)
    return fmt::format("size {}x{} is outside 1..16384", m.width, m.height);
  if (m.channels < 1 || m.channels > 64) return fmt::format("channels {} is outside 1..64", m.channels);
  const auto sized = [&](const std::vector<float>& v) { return static_cast<int>(v.size()) == m.channels; };
  if (m.albedo.pattern != Pattern::kImage && (!sized(m.albedo.colorA) || !sized(m.albedo.colorB)))
    return fmt::format("albedo colours need {} values (one per channel)", m.channels);
  if (m.albedo.pattern == Pattern::kImage && m.albedo.file.empty()) return "albedo image without a file";
  if (!(m.albedo.scale > 0) || m.albedo.octaves < 1) return "albedo scale and octaves must be positive";
  if (m.albedo.logMix) {
    if (m.albedo.pattern == Pattern::kConstant || m.albedo.pattern == Pattern::kImage)
      return "albedo mix=\"log\" needs a pattern that mixes two colours (noise, weave or tiles)";
    for (const auto* colors : {&m.albedo.colorA, &m.albedo.colorB})
      for (float c : *colors)
        if (!(c > 0)) return "albedo mix=\"log\" needs colorA and colorB > 0 in every channel";
  }
  if (!m.emission.empty()) {
    if (!sized(m.emission)) return fmt::format("emission colour needs {} values (one per channel)", m.channels);
    for (float e : m.emission)
      if (!(e >= 0) || !std::isfinite(e)) return "emission must be finite and >= 0";
  }
  if (m.heightField.enabled) {
    const HeightFieldParams& h = m.heightField;
    if (h.pattern == Pattern::kConstant || h.pattern == Pattern::kImage)
      return "height field pattern must be noise, weave or tiles";
    if (!(h.amplitude >= 0) || !(h.scale > 0) || h.octaves < 1)
      return "height field amplitude, scale and octaves must be positive";
    if (h.masking && !h.parallax) return "height field masking needs parallax";
  }
  for (const SpecularLobe& lobe : m.specular) {
    if (!sized(lobe.color)) return fmt::format("specular colour needs {} values", m.channels);
    if (lobe.model == LobeModel::kGgx && !(lobe.alphaX > 0 && lobe.alphaY > 0))
      return "GGX roughness alphaX, alphaY must be > 0";
    if (lobe.model == LobeModel::kLafortune && !(lobe.exponent >= 0)) return "Lafortune exponent must be >= 0";
  }
  if (m.subsurface.enabled && (!(m.subsurface.radius > 0) || m.subsurface.fraction < 0 || m.subsurface.fraction > 1))
    return "subsurface radius must be > 0 and fraction in 0..1";
  if (const std::string p = FindOutputProblem(m.output, m.channels); !p.empty()) return p;
  if (m.views.empty() || m.lights.empty()) return "the view and light sets must not be empty";
  for (const auto* set : {&m.views, &m.lights}) {
    for (const Direction& d : *set) {
      if (!(d.elevation >= 0) || d.elevation > std::acos(0.0) + 1e-9)
        return "direction elevations must be within 0..90 degrees";
    }
  }
  const auto inRange = [&](const DirectionPair& p) {
    return p.view >= 0 && p.view < static_cast<int>(m.views.size()) && p.light >= 0 &&
           p.light < static_cast<int>(m.lights.size());
  };
  for (const auto* list : {&m.defects.missing, &m.defects.duplicates}) {
    for (const DirectionPair& p : *list) {
      if (!inRange(p)) return fmt::format("defect direction (view {}, light {}) is not in the set", p.view, p.light);
    }
  }
  if (m.defects.noiseSigma < 0) return "noise sigma must be >= 0";
  if (m.defects.jpegQuality < 1 || m.defects.jpegQuality > 100) return "JPEG quality must be in 1..100";
  return {};
}

std::string FindOutputProblem(const OutputParams& o, int channels) {
  const bool fits = (o.layout == Layout::kUbo2003 && o.format == ImageFormat::kJpeg) ||
                    (o.layout == Layout::kUtia && (o.format == ImageFormat::kPng || o.format == ImageFormat::kExr)) ||
                    (o.layout == Layout::kAtrium && o.format == ImageFormat::kHdr);
  if (!fits) return "format does not belong to the layout (ubo2003: jpg, utia: png or exr, atrium: hdr)";
  if (channels != 3 && o.format != ImageFormat::kExr)
    return fmt::format("{} channels can only be written as EXR (layout utia, format exr)", channels);
  if (o.colorSpace == ColorSpace::kXyz && (o.format != ImageFormat::kExr || channels != 3))
    return "colorSpace xyz needs format exr and 3 channels";
  if (!o.channelNames.empty() && static_cast<int>(o.channelNames.size()) != channels)
    return fmt::format("channelNames needs {} names", channels);
  if (!o.channelNames.empty() && o.format != ImageFormat::kExr) return "channelNames is for EXR only";
  if (!(o.gamma > 0)) return "gamma must be > 0";
  if (!(o.intensity > 0) || !std::isfinite(o.LightScale())) return "light intensity must be > 0 and finite";
  return {};
}

void Validate(const Material& material) {
  if (const std::string problem = FindProblem(material); !problem.empty())
    throw Error(fmt::format("material '{}': {}", material.name, problem));
}

}  // namespace btf::synth
