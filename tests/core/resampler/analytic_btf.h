// Small tempBTF files from an analytic reflectance, written with TempBtfWriter: exact ground truth
// at any (view, light) direction for the Resampler's tests.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/geometry/coordinates.h"
#include "btfcut/geometry/onion_slices.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace btf::test {

// The 81 directions of UBO2003: rings 0 (1), 15 (6), 30 (12), 45 (18), 60 (20), 75 (24) degrees.
inline std::vector<SphericalDirection> Ubo81() {
  std::vector<SphericalDirection> directions;
  const int rings[][2] = {{0, 1}, {15, 6}, {30, 12}, {45, 18}, {60, 20}, {75, 24}};
  for (const auto& ring : rings) {
    for (int i = 0; i < ring[1]; ++i)
      directions.push_back({ring[0] * std::numbers::pi / 180.0, 2.0 * std::numbers::pi * i / ring[1]});
  }
  return directions;
}

// Smooth in the view and light unit vectors, different per texel and channel, above 1 (HDR).
inline float AnalyticValue(const SphericalDirection& view, const SphericalDirection& light, std::uint64_t texel,
                           std::uint32_t channel) {
  const glm::dvec3 v = geometry::SphericalToCartesian(view);
  const glm::dvec3 l = geometry::SphericalToCartesian(light);
  const double scale = 1.0 + 0.25 * static_cast<double>(texel % 7) + 0.5 * channel;
  return static_cast<float>(scale * (0.6 + 0.8 * l.z + 0.3 * v.z + 0.4 * (l.x * v.x + l.y * v.y) + 0.2 * l.x));
}

using ValueFunction = float (*)(const SphericalDirection& view, const SphericalDirection& light, std::uint64_t texel,
                                std::uint32_t channel);

struct AnalyticBtf {
  ValueFunction value = AnalyticValue;
  std::uint32_t width = 3;
  std::uint32_t height = 2;
  std::uint32_t channels = 3;
  DynamicRange range = DynamicRange::kHdr;
  std::vector<SphericalDirection> views = Ubo81();
  std::vector<SphericalDirection> lights = Ubo81();
};

inline format::TempBtfHeader WriteAnalyticBtf(const std::string& path, const AnalyticBtf& spec) {
  format::TempBtfHeader header;
  header.material.name = "analytic";
  header.material.source = "tests/core/resampler";
  header.material.width = spec.width;
  header.material.height = spec.height;
  for (std::uint32_t c = 0; c < spec.channels; ++c)
    header.material.channelNames.push_back(spec.channels == 3 ? std::string(1, "RGB"[c]) : "band" + std::to_string(c));
  header.material.colorSpace = spec.channels == 3 ? "linear-rec709" : "spectral";
  header.material.dynamicRange = spec.range;
  header.encoding = SampleEncoding{SampleType::kF32, Transfer::kLinear, 2.2f};
  header.views = spec.views;
  header.lights = spec.lights;
  format::TempBtfWriter writer(path, header);
  std::vector<float> record(header.SamplesPerTexel());
  for (std::uint64_t t = 0; t < header.material.TexelCount(); ++t) {
    for (std::size_t v = 0; v < spec.views.size(); ++v)
      for (std::size_t l = 0; l < spec.lights.size(); ++l)
        for (std::uint32_t c = 0; c < spec.channels; ++c)
          record[header.SampleIndex(v, l, c)] = spec.value(spec.views[v], spec.lights[l], t, c);
    writer.AppendRaw({reinterpret_cast<const std::byte*>(record.data()), record.size() * sizeof(float)});
  }
  writer.Commit();
  return header;
}

// Calls f(view, light, texel, channel, value) for every value of the onionBTF at `path`, with the
// grid point's view and light as directions.
template <typename F>
void ForEachOnionValue(const std::string& path, F&& f) {
  format::OnionBtfReader reader(path);
  const format::OnionBtfHeader& h = reader.Header();
  const auto& d = h.discretization;
  std::vector<float> values(h.material.TexelCount() * h.ValuesPerTexel());
  reader.ReadLinear(0, h.material.TexelCount(), values);
  for (std::uint64_t t = 0; t < h.material.TexelCount(); ++t)
    for (std::size_t a = 0; a < d.viewAzimuths.size(); ++a)
      for (std::size_t e = 0; e < d.viewElevations.size(); ++e)
        for (std::size_t i = 0; i < d.alphas.size(); ++i)
          for (std::size_t j = 0; j < d.betas.size(); ++j) {
            const geometry::Spherical view{d.viewElevations[e], d.viewAzimuths[a]};
            const geometry::Spherical light = geometry::OnionSlicesToSpherical(view.azimuth, {d.alphas[i], d.betas[j]});
            for (std::uint32_t c = 0; c < h.material.Channels(); ++c)
              f(view, light, t, c, values[t * h.ValuesPerTexel() + h.ValueIndex(a, e, i, j, c)]);
          }
}

}  // namespace btf::test
