// Rotated and mirrored synthetic texels for the modifiers' tests: the variants are built through
// the library's sample maps, the header through WriteSyntheticOnion's discretization.
#include "rotated_onion.h"

#include "btfcut/formats/onion_btf.h"

#include <random>

namespace btf::test {

RotatedOnion WriteRotatedOnion(const std::string& path, std::uint32_t width, std::uint32_t height,
                               const std::uint32_t (&counts)[4], std::uint32_t kinds, double azimuthJitter) {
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
  }
  const std::uint64_t texels = std::uint64_t{width} * height;
  r.onion.values.assign(texels * samples * channels, 0.0f);
  for (std::uint64_t t = 0; t < texels; ++t) {
    const auto kind = static_cast<std::uint32_t>(t % kinds);
    // Every rotation and both mirror states turn up; the first texel of each kind is plain.
    const mlvq::Symmetry s = t < kinds ? mlvq::Symmetry{}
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
