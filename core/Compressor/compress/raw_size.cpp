// The raw size of a material (raw_size.h).
#include "compress/raw_size.h"

#include <fmt/format.h>

namespace btf::compress {

RawSize RawSizeOf(const CompressorConfig& config, const format::OnionBtfHeader& header) {
  RawSize r;
  std::uint64_t samplesPerTexel = 0;
  if (config.sourceViews && config.sourceLights) {
    samplesPerTexel = r.sourceSamples = config.sourceViews * config.sourceLights;
    r.basis = fmt::format("views x lights = {} x {} from <RawSize>", config.sourceViews, config.sourceLights);
  } else if (header.sourceViews && header.sourceLights) {
    samplesPerTexel = r.sourceSamples = std::uint64_t{header.sourceViews} * header.sourceLights;
    r.basis = fmt::format("views x lights = {} x {} measured (from the onionBTF header)", header.sourceViews,
                          header.sourceLights);
  } else {
    samplesPerTexel = header.discretization.ValuesPerChannel();
    r.basis = fmt::format(
        "the onionBTF does not record its source's views x lights: the onion discretization's {} samples per texel "
        "stand in for them (set <RawSize views=\"..\" lights=\"..\"/> for the thesis' convention)",
        samplesPerTexel);
  }
  const bool hdr = header.material.dynamicRange == DynamicRange::kHdr;
  r.bytes = samplesPerTexel * header.material.TexelCount() * header.material.Channels() * (hdr ? 2 : 1);
  return r;
}

}  // namespace btf::compress
