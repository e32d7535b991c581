// Texel-by-texel decoding against the onionBTF (streamed: one texel of each in memory).
#include "pca/pca_quality.h"

#include "btfcut/errors.h"
#include "btfcut/formats/onion_btf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace btf::pca {

RawSize RawBytes(const format::PcaBtf& pca) {
  const std::uint64_t perSample = pca.material.dynamicRange == DynamicRange::kHdr ? 2 : 1;
  RawSize raw;
  std::uint64_t directions = 0;
  if (pca.sourceViews && pca.sourceLights) {
    directions = std::uint64_t{pca.sourceViews} * pca.sourceLights;
    raw.basis =
        fmt::format("views x lights = {} x {} measured (from the onionBTF header)", pca.sourceViews, pca.sourceLights);
  } else {
    directions = pca.Samples();
    raw.basis = fmt::format(
        "the onionBTF did not record its source's views x lights: the onion discretization's {} samples "
        "per texel stand in for them",
        directions);
  }
  raw.bytes = directions * pca.Texels() * pca.material.Channels() * perSample;
  return raw;
}

Quality CompareWithOnion(const PcaDecoder& decoder, const format::PcaBtf& pca, const std::string& onionPath) {
  format::OnionBtfReader reader(onionPath);
  const format::OnionBtfHeader& h = reader.Header();
  if (h.material.width != pca.material.width || h.material.height != pca.material.height ||
      h.material.Channels() != pca.material.Channels()) {
    throw DataError(
        onionPath, "material",
        fmt::format("{} x {} texels of {} channels, the pcaBTF has {} x {} of {}", h.material.width, h.material.height,
                    h.material.Channels(), pca.material.width, pca.material.height, pca.material.Channels()));
  }
  if (!(h.discretization == pca.discretization)) {
    throw DataError(onionPath, "discretization", "differs from the pcaBTF's: not the onionBTF it was compressed from");
  }
  std::vector<float> input(h.ValuesPerTexel()), decoded(h.ValuesPerTexel());
  double error = 0, energy = 0, peak = 0, maxAbs = 0;
  for (std::uint64_t t = 0; t < h.material.TexelCount(); ++t) {
    reader.ReadLinear(t, 1, input);
    decoder.DecodeTexel(static_cast<std::uint32_t>(t), decoded);
    for (std::size_t i = 0; i < input.size(); ++i) {
      const double x = input[i], d = static_cast<double>(decoded[i]) - x;
      if (!std::isfinite(d)) throw Error(fmt::format("texel {} value {}: the decoded value is not finite", t, i));
      error += d * d;
      energy += x * x;
      peak = std::max(peak, x);
      maxAbs = std::max(maxAbs, std::abs(d));
    }
  }
  Quality q;
  q.values = h.ValuesPerTexel() * h.material.TexelCount();
  q.rmse = std::sqrt(error / static_cast<double>(q.values));
  q.relativeRmse = energy > 0 ? std::sqrt(error / energy) : 0.0;
  q.maxAbsError = maxAbs;
  q.psnrDb = q.rmse > 0 && peak > 0 ? 20.0 * std::log10(peak / q.rmse) : std::numeric_limits<double>::infinity();
  return q;
}

void DecodeToOnion(const PcaDecoder& decoder, const format::PcaBtf& pca, const std::string& pcaPath,
                   const std::string& outPath) {
  format::OnionBtfHeader h;
  h.material = pca.material;
  h.encoding = SampleEncoding{SampleType::kF32, Transfer::kLinear, 2.2f};
  h.discretization = pca.discretization;
  h.resampler = fmt::format("decoded from pcaBTF {} ({})", pcaPath, pca.compressor);
  h.sourceViews = pca.sourceViews;
  h.sourceLights = pca.sourceLights;
  format::OnionBtfWriter writer(outPath, h);
  std::vector<float> texel(writer.Header().ValuesPerTexel());
  for (std::uint64_t t = 0; t < pca.Texels(); ++t) {
    decoder.DecodeTexel(static_cast<std::uint32_t>(t), texel);
    writer.AppendLinear(texel);
  }
  writer.Commit();
}

}  // namespace btf::pca
