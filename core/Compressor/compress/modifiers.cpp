// Variant tables and the two data movements of the rotating and mirroring modifiers: scattering
// input blocks into every variant (search) and gathering a row into its variant (reconstruction).
#include "compress/modifiers.h"

#include "btfcut/errors.h"

#include <algorithm>

namespace btf::compress {

Variants Variants::For(const mlvq::NodeLayout& node, const std::uint32_t (&counts)[mlvq::kDimensions]) {
  Variants v;
  v.samples = mlvq::BlockSamples(counts, node.depth);
  const std::uint32_t rotations = node.rotate ? counts[0] : 1;
  for (std::uint32_t m = 0; m < (node.mirror ? 2u : 1u); ++m) {
    for (std::uint32_t r = 0; r < rotations; ++r) v.symmetries.push_back({r, m != 0});
  }
  v.count = static_cast<std::uint32_t>(v.symmetries.size());
  if (v.count > 1) {
    for (const mlvq::Symmetry& s : v.symmetries) {
      const auto map = mlvq::SourceSamples(counts, node.depth, s);
      v.source.insert(v.source.end(), map.begin(), map.end());
    }
  }
  return v;
}

std::uint32_t Variants::IndexOf(mlvq::Symmetry symmetry) const {
  for (std::uint32_t i = 0; i < count; ++i) {
    if (symmetries[i] == symmetry) return i;
  }
  throw InternalError("a token's symmetry is not one of the node's variants");
}

std::vector<float> ScatterIntoVariants(std::span<const float> blocks, std::size_t blockCount,
                                       std::uint32_t valuesPerSample, const Variants& variants) {
  const std::uint64_t block = variants.samples * valuesPerSample;
  if (blocks.size() < blockCount * block) throw InternalError("ScatterIntoVariants: input too small");
  std::vector<float> out(blockCount * variants.count * block);
  for (std::size_t b = 0; b < blockCount; ++b) {
    const float* in = blocks.data() + b * block;
    for (std::uint32_t v = 0; v < variants.count; ++v) {
      float* to = out.data() + (b * variants.count + v) * block;
      if (variants.count == 1) {
        std::copy_n(in, block, to);
        continue;
      }
      const auto source = variants.Source(v);
      for (std::uint64_t s = 0; s < variants.samples; ++s) {
        std::copy_n(in + s * valuesPerSample, valuesPerSample, to + std::uint64_t{source[s]} * valuesPerSample);
      }
    }
  }
  return out;
}

void ApplyVariant(float* data, std::uint64_t stride, std::uint32_t channels, const Variants& variants,
                  std::uint32_t variant) {
  if (variant != 0) mlvq::ApplySourceSamples(data, stride, channels, variants.Source(variant));
}

}  // namespace btf::compress
