// Texel CSV export. onionBTF and codeBTF rows also give the light direction the (alpha, beta)
// sample stands for, computed with the same Onion-Slices conversion the Resampler and Evaluator
// use; a codeBTF texel is decoded by the decode reference, so the two files' CSVs line up row by row.
#include "texel_dump.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/decoded_texels.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"

#include <numbers>

namespace btf::info {
namespace {

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

void CheckTexel(const std::string& path, const MaterialInfo& m, std::uint32_t x, std::uint32_t y) {
  if (x >= m.width || y >= m.height) {
    throw UsageError(fmt::format("texel ({}, {}) is outside {}'s {} x {} texels", x, y, path, m.width, m.height));
  }
}

std::string ChannelColumns(const MaterialInfo& m) {
  std::string header;
  for (const std::string& name : m.channelNames) header += "," + name;
  return header;
}

void AppendValues(std::string& csv, const float* values, std::uint32_t channels) {
  for (std::uint32_t c = 0; c < channels; ++c) csv += fmt::format(",{:.9g}", values[c]);
  csv += '\n';
}

std::string TempCsv(const std::string& path, std::uint32_t x, std::uint32_t y) {
  format::TempBtfReader reader(path);
  const auto& h = reader.Header();
  CheckTexel(path, h.material, x, y);
  std::vector<float> values(h.SamplesPerTexel());
  reader.ReadLinear(std::uint64_t{y} * h.material.width + x, 1, values);
  std::string csv =
      "view_elevation_deg,view_azimuth_deg,light_elevation_deg,light_azimuth_deg" + ChannelColumns(h.material) + "\n";
  for (std::size_t v = 0; v < h.views.size(); ++v) {
    for (std::size_t l = 0; l < h.lights.size(); ++l) {
      csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}", Degrees(h.views[v].elevation), Degrees(h.views[v].azimuth),
                         Degrees(h.lights[l].elevation), Degrees(h.lights[l].azimuth));
      AppendValues(csv, &values[h.SampleIndex(v, l, 0)], h.material.Channels());
    }
  }
  return csv;
}

// Rows of one texel on the Onion-Slices grid: values [viewAzimuth][viewElevation][alpha][beta][channel].
std::string GridCsv(const MaterialInfo& m, const format::OnionDiscretization& d, std::span<const float> values) {
  std::string csv = "view_elevation_deg,view_azimuth_deg,light_elevation_deg,light_azimuth_deg,alpha_deg,beta_deg" +
                    ChannelColumns(m) + "\n";
  const std::uint32_t channels = m.Channels();
  std::uint64_t sample = 0;
  for (std::size_t va = 0; va < d.viewAzimuths.size(); ++va) {
    for (std::size_t ve = 0; ve < d.viewElevations.size(); ++ve) {
      for (std::size_t a = 0; a < d.alphas.size(); ++a) {
        for (std::size_t b = 0; b < d.betas.size(); ++b, ++sample) {
          const geometry::Spherical light =
              geometry::OnionSlicesToSpherical(d.viewAzimuths[va], geometry::OnionSlices{d.alphas[a], d.betas[b]});
          csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}", Degrees(d.viewElevations[ve]),
                             Degrees(d.viewAzimuths[va]), Degrees(light.elevation), Degrees(light.azimuth),
                             Degrees(d.alphas[a]), Degrees(d.betas[b]));
          AppendValues(csv, &values[sample * channels], channels);
        }
      }
    }
  }
  return csv;
}

std::string OnionCsv(const std::string& path, std::uint32_t x, std::uint32_t y) {
  format::OnionBtfReader reader(path);
  const auto& h = reader.Header();
  CheckTexel(path, h.material, x, y);
  std::vector<float> values(h.ValuesPerTexel());
  reader.ReadLinear(std::uint64_t{y} * h.material.width + x, 1, values);
  return GridCsv(h.material, h.discretization, values);
}

// A codeBTF's texel as the decode reference gives it (format::DecodedTexels: mlvq::TexelDecoder or
// the factor decoder), on the onionBTF's grid.
std::string CodeCsv(const std::string& path, std::uint32_t x, std::uint32_t y, std::uint32_t material) {
  const format::CodeBtf file = format::ReadCodeBtf(path);
  if (material >= file.MaterialCount()) {
    throw UsageError(
        fmt::format("{} holds {} material(s): --material {} does not exist", path, file.MaterialCount(), material));
  }
  const format::CodeBtf code = format::SelectMaterial(file, material);
  CheckTexel(path, code.material, x, y);
  const format::DecodedTexels decoder(code, path);
  std::vector<float> values(decoder.ValuesPerTexel());
  decoder.Decode(x, y, values);
  return GridCsv(code.material, code.discretization, values);
}

}  // namespace

std::string TexelCsv(const std::string& path, std::uint32_t x, std::uint32_t y, std::uint32_t material) {
  const format::Kind kind = format::DetectKind(path);
  if (material != 0 && kind != format::Kind::kCodeBtf) {
    throw UsageError(fmt::format("{}: --material applies to codeBTF files only", path));
  }
  switch (kind) {
    case format::Kind::kTempBtf:
      return TempCsv(path, x, y);
    case format::Kind::kOnionBtf:
      return OnionCsv(path, x, y);
    case format::Kind::kCodeBtf:
      return CodeCsv(path, x, y, material);
    default:
      throw Error(fmt::format("{}: --texel works on tempBTF, onionBTF and codeBTF files", path));
  }
}

}  // namespace btf::info
