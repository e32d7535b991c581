// Small BTF files for the Previewer tests: tempBTFs rendered by the Synthesizer (the ground truth
// the samplers must reproduce) and onionBTFs with chosen grids and values.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "synth/renderer.h"

#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace btf::preview::test {

// Writes `material` as an f32 linear tempBTF at its own views and lights.
inline format::TempBtfHeader WriteSynthTempBtf(const synth::Material& material, const std::string& path) {
  format::TempBtfHeader header;
  header.material.name = material.name;
  header.material.source = "previewer test";
  header.material.width = static_cast<std::uint32_t>(material.width);
  header.material.height = static_cast<std::uint32_t>(material.height);
  for (int c = 0; c < material.channels; ++c)
    header.material.channelNames.push_back(material.channels == 3 ? std::string(1, "RGB"[c]) : "S" + std::to_string(c));
  header.encoding = {SampleType::kF32, Transfer::kLinear, 2.2f};
  header.views = material.views;
  header.lights = material.lights;
  const synth::Renderer renderer(material);
  const std::size_t texels = header.material.TexelCount();
  std::vector<float> records(texels * header.SamplesPerTexel());
  for (std::size_t v = 0; v < header.views.size(); ++v) {
    for (std::size_t l = 0; l < header.lights.size(); ++l) {
      const std::vector<float> image = renderer.Render(header.views[v], header.lights[l]);
      for (std::size_t t = 0; t < texels; ++t)
        for (int c = 0; c < material.channels; ++c)
          records[t * header.SamplesPerTexel() + header.SampleIndex(v, l, static_cast<std::uint32_t>(c))] =
              image[t * static_cast<std::size_t>(material.channels) + static_cast<std::size_t>(c)];
    }
  }
  format::TempBtfWriter writer(path, header);
  writer.AppendRaw(std::as_bytes(std::span(records)));
  writer.Commit();
  return header;
}

// value(texel, azimuthIndex, elevationIndex, alphaIndex, betaIndex, channel)
using OnionValue = std::function<float(std::size_t, std::size_t, std::size_t, std::size_t, std::size_t, std::uint32_t)>;

inline format::OnionBtfHeader WriteOnionBtf(const std::string& path, int width, int height, std::uint32_t channels,
                                            const format::OnionDiscretization& grid, const OnionValue& value) {
  format::OnionBtfHeader header;
  header.material.name = "onion-test";
  header.material.source = "previewer test";
  header.material.width = static_cast<std::uint32_t>(width);
  header.material.height = static_cast<std::uint32_t>(height);
  for (std::uint32_t c = 0; c < channels; ++c)
    header.material.channelNames.push_back(channels == 3 ? std::string(1, "RGB"[c]) : "S" + std::to_string(c));
  header.encoding = {SampleType::kF32, Transfer::kLinear, 2.2f};
  header.discretization = grid;
  header.resampler = "test";
  std::vector<float> values(header.material.TexelCount() * header.ValuesPerTexel());
  for (std::size_t t = 0; t < header.material.TexelCount(); ++t)
    for (std::size_t a = 0; a < grid.viewAzimuths.size(); ++a)
      for (std::size_t e = 0; e < grid.viewElevations.size(); ++e)
        for (std::size_t al = 0; al < grid.alphas.size(); ++al)
          for (std::size_t b = 0; b < grid.betas.size(); ++b)
            for (std::uint32_t c = 0; c < channels; ++c)
              values[t * header.ValuesPerTexel() + header.ValueIndex(a, e, al, b, c)] = value(t, a, e, al, b, c);
  format::OnionBtfWriter writer(path, header);
  writer.AppendLinear(values);
  writer.Commit();
  return header;
}

// A compressor config whose pipeline never matches (no node searches: search="none"; the
// Compressor reports RMSE 0), so the codeBTF holds the onionBTF itself. Not threshold="1" with a
// search: that compares every block with every entry before saving it (2.3 G comparisons for the
// 8 x 8 default material, 36 s in Release and 150 s under ASan, against 2.4 and 17 s).
inline void WriteLosslessConfig(const std::string& path) {
  std::ofstream(path) << R"(<BTFCut version="1.0"><Compressor>
  <OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>
  <Compute backend="cpu"/>
  <Pipeline root="P4">
    <CompareUnit id="ssim" type="SSIM" k1="0.01" k2="0.03" range="1"/>
    <Node id="P4" type="FindOrSplit" compare="ssim" search="none" child="P3" threshold="1"/>
    <Node id="P3" type="FindOrSplit" compare="ssim" search="none" child="P2" threshold="1"/>
    <Node id="P2" type="FindOrSplit" compare="ssim" search="none" child="P1" threshold="1"/>
    <Node id="P1" type="FindOrSave" compare="ssim" search="none" threshold="1"/>
  </Pipeline>
  <Stages><Stage name="all" texels="rest" order="sequential"/></Stages>
  <CodeBTF><Target>BTFCUT_ARG2</Target><Options optimizeCodebooks="false" floatBits="16"/></CodeBTF>
</Compressor></BTFCut>
)";
}

}  // namespace btf::preview::test
