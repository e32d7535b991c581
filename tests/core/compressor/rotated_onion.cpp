// Rotated and mirrored synthetic texels for the modifiers' tests: the variants are built through
// the library's sample maps, the header through WriteSyntheticOnion's discretization.
#include "rotated_onion.h"

#include "btfcut/formats/onion_btf.h"

#include <algorithm>
#include <random>

namespace btf::test {

RotatedOnion WriteRotatedOnion(const std::string& path, std::uint32_t width, std::uint32_t height,
                               const std::uint32_t (&counts)[4], std::uint32_t kinds, double azimuthJitter,
                               bool mirrorPairs) {
  RotatedOnion r;
  r.onion = WriteSyntheticOnion(path, width, height, counts);  // the header; the values follow
  format::OnionBtfHeader header = r.onion.header;
  header.discretization.viewAzimuths[1] += azimuthJitter;
  const std::uint64_t samples = mlvq::BlockSamples(counts, 0);
  const std::uint32_t channels = 3;
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(0.05f, 0.95f);
  std::vector<std::vector<float>> base(kinds, std::vector<float>(samples * channels));
  for (auto& b : base) {
    for (auto& v : b) v = unit(random);
    if (!mirrorPairs) continue;
    // Sample index ((a * nE + e) * nAlpha + j) * nBeta + k; mirrors copy from lower indices.
    const auto at = [&](std::uint32_t a, std::uint32_t e, std::uint32_t j, std::uint32_t k) {
      return (((std::uint64_t{a} * counts[1] + e) * counts[2] + j) * counts[3] + k) * channels;
    };
    for (std::uint32_t a = 0; a < counts[0]; ++a)
      for (std::uint32_t e = 0; e < counts[1]; ++e)
        for (std::uint32_t j = 0; j < counts[2]; ++j)
          for (std::uint32_t k = 0; k < counts[3]; ++k) {
            if (a % 2 == 0 && e % 2 == 0) continue;
            const std::uint64_t from = a % 2 ? at(a - 1, e, counts[2] - 1 - j, k) : at(a, e - 1, counts[2] - 1 - j, k);
            std::copy_n(&b[from], channels, &b[at(a, e, j, k)]);
          }
  }
  const std::uint64_t texels = std::uint64_t{width} * height;
  r.onion.values.assign(texels * samples * channels, 0.0f);
  for (std::uint64_t t = 0; t < texels; ++t) {
    const auto kind = static_cast<std::uint32_t>(t % kinds);
    // Every rotation and both mirror states turn up; the first texel of each kind is plain.
    const mlvq::Symmetry s =
        t < kinds ? mlvq::Symmetry{}
                  : mlvq::Symmetry{static_cast<std::uint32_t>((t * 5) % counts[0]), (t / kinds) % 2 == 1};
    r.kinds.push_back(kind);
    r.symmetries.push_back(s);
    const auto source = mlvq::SourceSamples(counts, 0, s);
    float* out = &r.onion.values[t * samples * channels];
    for (std::uint64_t i = 0; i < samples; ++i) {
      for (std::uint32_t c = 0; c < channels; ++c) out[i * channels + c] = base[kind][source[i] * channels + c];
    }
  }
  format::OnionBtfWriter writer(path, header);
  writer.AppendLinear(r.onion.values);
  writer.Commit();
  r.onion.header = writer.Header();
  return r;
}

}  // namespace btf::test
