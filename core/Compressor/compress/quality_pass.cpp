// The quality pass (quality_pass.h).
#include "compress/quality_pass.h"

#include "btfcut/formats/decoded_texels.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace btf::compress {

// `code` is the material's view (format::SelectMaterial) of the file at `codePath`. The texels in
// kTexelGroups groups on the process's threads, the groups' sums added in order.
QualitySums MeasureQuality(const format::CodeBtf& code, const std::string& codePath, format::OnionBtfReader& onion,
                           HeldTexels* held) {
  SharedTexelReader reader(onion, held);
  const auto& header = reader.Header();
  const std::uint64_t perTexel = header.ValuesPerTexel();
  const std::uint32_t channels = header.material.Channels();
  const std::uint64_t samples = perTexel / channels;
  const std::uint64_t texels = header.material.TexelCount();
  // L of the SSIM constants: the input's largest value (1 for LDR data in 0..1).
  std::vector<double> peaks(kTexelGroups, 0.0);
  ForTexelGroups([&](std::size_t firstGroup, std::size_t lastGroup) {
    for (std::size_t g = firstGroup; g < lastGroup; ++g) {
      reader.Visit(TexelGroup(texels, g), [&](std::uint64_t, std::span<const float> input) {
        for (float v : input) peaks[g] = std::max(peaks[g], static_cast<double>(v));
      });
    }
  });
  double peak = *std::max_element(peaks.begin(), peaks.end());
  // An all-black input has no scale of its own; constants of 0 would make every SSIM 0 / 0 (NaN in
  // the report). The nominal LDR range keeps a black reconstruction at SSIM 1.
  if (!(peak > 0)) peak = 1;
  const double c1 = (0.01 * peak) * (0.01 * peak), c2 = (0.03 * peak) * (0.03 * peak);
  std::vector<QualitySums> groups(kTexelGroups);
  ForTexelGroups([&](std::size_t firstGroup, std::size_t lastGroup) {
    const format::DecodedTexels decoder(code, codePath);
    std::vector<float> decoded(perTexel);
    for (std::size_t g = firstGroup; g < lastGroup; ++g) {
      QualitySums& q = groups[g];
      reader.Visit(TexelGroup(texels, g), [&](std::uint64_t t, std::span<const float> input) {
        decoder.Decode(static_cast<std::uint32_t>(t % header.material.width),
                       static_cast<std::uint32_t>(t / header.material.width), decoded);
        for (std::uint32_t c = 0; c < channels; ++c) {
          double mx = 0, my = 0;
          for (std::uint64_t s = 0; s < samples; ++s) {
            mx += input[s * channels + c];
            my += decoded[s * channels + c];
          }
          mx /= static_cast<double>(samples);
          my /= static_cast<double>(samples);
          double vx = 0, vy = 0, cxy = 0;
          for (std::uint64_t s = 0; s < samples; ++s) {
            const double x = input[s * channels + c], y = decoded[s * channels + c];
            vx += (x - mx) * (x - mx);
            vy += (y - my) * (y - my);
            cxy += (x - mx) * (y - my);
            q.error += (x - y) * (x - y);
            q.energy += x * x;
          }
          vx /= static_cast<double>(samples);
          vy /= static_cast<double>(samples);
          cxy /= static_cast<double>(samples);
          q.ssim += ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
        }
      });
    }
  });
  QualitySums q;
  for (const QualitySums& g : groups) q.Add(g);
  q.values = static_cast<double>(perTexel) * static_cast<double>(header.material.TexelCount());
  q.ssimTerms = static_cast<double>(channels) * static_cast<double>(header.material.TexelCount());
  return q;
}

}  // namespace btf::compress
