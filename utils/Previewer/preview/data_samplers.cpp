// TempBTF and OnionBTF samplers: the references against which compressed data are judged, so
// every lookup is a plain weighted sum of stored values (no normalisation tricks).
#include "preview/data_samplers.h"

#include "btfcut/errors.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/log.h"

#include <algorithm>
#include <cmath>

namespace btf::preview {
namespace {

void CheckBudget(const std::string& file, std::uint64_t values, std::uint64_t budget) {
  const std::uint64_t bytes = values * sizeof(float);
  if (bytes / sizeof(float) != values || bytes > budget)
    throw Error(
        fmt::format("{}: the sampler holds the whole BTF as floats ({:.1f} MiB), more than its memory "
                    "budget of {:.1f} MiB (raise <Sampler memory=...>)",
                    file, static_cast<double>(bytes) / 1048576.0, static_cast<double>(budget) / 1048576.0));
}

template <typename Reader>
std::vector<float> LoadAll(const std::string& file, Reader& reader, std::uint64_t texels,
                           std::uint64_t valuesPerTexel) {
  std::vector<float> data(texels * valuesPerTexel);
  // In slices, so a huge file does not need a second full-size buffer inside the reader.
  const std::uint64_t step = std::max<std::uint64_t>(1, (std::uint64_t{64} << 20) / (valuesPerTexel * 4));
  for (std::uint64_t t = 0; t < texels; t += step) {
    const std::uint64_t n = std::min(step, texels - t);
    reader.ReadLinear(t, n, std::span<float>(data.data() + t * valuesPerTexel, n * valuesPerTexel));
  }
  // A NaN or infinity would reach the images (and MSSIM) through every filter tap that meets it.
  const auto bad = std::find_if(data.begin(), data.end(), [](float v) { return !std::isfinite(v); });
  if (bad != data.end()) {
    const auto index = static_cast<std::uint64_t>(bad - data.begin());
    throw DataError(file, "samples",
                    fmt::format("value {} of texel {} is {}: not a finite value", index % valuesPerTexel,
                                index / valuesPerTexel, *bad));
  }
  return data;
}

const char* SpatialName(SpatialFilter f) { return f == SpatialFilter::kNearest ? "nearest texel" : "bilinear texels"; }

}  // namespace

TempBtfSampler::TempBtfSampler(TempBtfSamplerOptions options)
    : options_(std::move(options)),
      header_(format::TempBtfReader(options_.file).Header()),
      views_(header_.views),
      lights_(header_.lights) {
  format::TempBtfReader reader(options_.file);
  CheckBudget(options_.file, header_.material.TexelCount() * header_.SamplesPerTexel(), options_.memoryBudget);
  data_ = LoadAll(options_.file, reader, header_.material.TexelCount(), header_.SamplesPerTexel());
  info_.name = "tempBTF";
  info_.channelNames = header_.material.channelNames;
  info_.texture = {static_cast<int>(header_.material.width), static_cast<int>(header_.material.height)};
  info_.foreshortening = options_.foreshortening;
  double maxLight = 0.0;
  for (const auto& l : header_.lights) maxLight = std::max(maxLight, l.elevation);
  info_.fadeAboveElevation = options_.fadeAboveElevation.value_or(std::min(maxLight, geometry::kHalfPi));
}

std::string TempBtfSampler::Describe() const {
  return fmt::format(
      "tempBTF {}: {}, {} directions{}", options_.file, SpatialName(options_.spatial),
      options_.directions == DirectionFilter::kNearest ? "nearest" : "Shepard",
      options_.directions == DirectionFilter::kNearest ? "" : fmt::format(" (k = {})", options_.neighbours));
}

void TempBtfSampler::Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const {
  const std::uint32_t channels = info_.Channels();
  const std::uint64_t perTexel = header_.SamplesPerTexel();
  const std::uint64_t lightCount = header_.lights.size();
  int vi[DirectionSet::kMaxNeighbours], li[DirectionSet::kMaxNeighbours];
  float vw[DirectionSet::kMaxNeighbours], lw[DirectionSet::kMaxNeighbours];
  for (std::size_t q = 0; q < coords.size(); ++q) {
    const BtfCoordinate& c = coords[q];
    float* o = out.data() + q * channels;
    std::fill(o, o + channels, 0.0f);
    const TexelWeights tw = SpatialWeights(c.x, c.y, info_.texture.width, info_.texture.height, options_.spatial);
    const int nv = views_.Weights(glm::dvec3(c.view), options_.directions, options_.neighbours, vi, vw);
    const int nl = lights_.Weights(glm::dvec3(c.light), options_.directions, options_.neighbours, li, lw);
    for (int t = 0; t < tw.count; ++t) {
      const float* texel = data_.data() + tw.texel[t] * perTexel;
      for (int v = 0; v < nv; ++v) {
        for (int l = 0; l < nl; ++l) {
          const float w = tw.weight[t] * vw[v] * lw[l];
          const float* s = texel + (static_cast<std::uint64_t>(vi[v]) * lightCount + li[l]) * channels;
          for (std::uint32_t ch = 0; ch < channels; ++ch) o[ch] += w * s[ch];
        }
      }
    }
  }
}

OnionBtfSampler::OnionBtfSampler(OnionBtfSamplerOptions options)
    : options_(std::move(options)), header_(format::OnionBtfReader(options_.file).Header()) {
  format::OnionBtfReader reader(options_.file);
  CheckBudget(options_.file, header_.material.TexelCount() * header_.ValuesPerTexel(), options_.memoryBudget);
  const auto& d = header_.discretization;
  const auto sorted = [](const std::vector<double>& v) {
    return std::is_sorted(v.begin(), v.end()) && std::adjacent_find(v.begin(), v.end()) == v.end();
  };
  if (!sorted(d.viewAzimuths) || !sorted(d.viewElevations) || !sorted(d.alphas) || !sorted(d.betas))
    throw DataError(options_.file, "discretization", "the grid coordinates must increase strictly along each axis");
  if (d.viewAzimuths.front() < 0 || d.viewAzimuths.back() >= geometry::kTwoPi)
    throw DataError(options_.file, "discretization.viewAzimuths", "view azimuths must lie in [0, 2 pi)");
  data_ = LoadAll(options_.file, reader, header_.material.TexelCount(), header_.ValuesPerTexel());
  info_.name = "onionBTF";
  info_.channelNames = header_.material.channelNames;
  info_.texture = {static_cast<int>(header_.material.width), static_cast<int>(header_.material.height)};
  info_.foreshortening = options_.foreshortening;
  info_.fadeAboveElevation =
      options_.fadeAboveElevation.value_or(OnionBtfSamplerOptions::kDefaultFadeDeg * geometry::kPi / 180.0);
}

std::string OnionBtfSampler::Describe() const {
  return fmt::format("onionBTF {}: {}, {} over (viewAzimuth, viewElevation, alpha, beta)", options_.file,
                     SpatialName(options_.spatial),
                     options_.angular == OnionFilter::kNearest ? "nearest" : "multilinear");
}

void OnionBtfSampler::Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const {
  const std::uint32_t channels = info_.Channels();
  const auto& d = header_.discretization;
  const std::uint64_t perTexel = header_.ValuesPerTexel();
  const std::uint64_t nE = d.viewElevations.size(), nA = d.alphas.size(), nB = d.betas.size();
  const bool nearest = options_.angular == OnionFilter::kNearest;
  for (std::size_t q = 0; q < coords.size(); ++q) {
    const BtfCoordinate& c = coords[q];
    float* o = out.data() + q * channels;
    std::fill(o, o + channels, 0.0f);
    const geometry::Spherical view = geometry::CartesianToSpherical(glm::dvec3(c.view));
    const geometry::OnionSlices slices = geometry::LightToOnionSlices(view.azimuth, glm::dvec3(c.light));
    AxisWeights ax[4] = {WrappedAxis(d.viewAzimuths, view.azimuth, geometry::kTwoPi),
                         ClampedAxis(d.viewElevations, view.elevation), ClampedAxis(d.alphas, slices.alpha),
                         ClampedAxis(d.betas, slices.beta)};
    if (nearest) {
      for (auto& a : ax) a = Nearest(a);
    }
    const TexelWeights tw = SpatialWeights(c.x, c.y, info_.texture.width, info_.texture.height, options_.spatial);
    for (int corner = 0; corner < 16; ++corner) {
      float w = 1.0f;
      std::uint64_t idx[4];
      for (int k = 0; k < 4; ++k) {
        const bool upper = (corner >> k) & 1;
        w *= upper ? ax[k].t : 1.0f - ax[k].t;
        idx[k] = static_cast<std::uint64_t>(upper ? ax[k].i1 : ax[k].i0);
      }
      if (w == 0.0f) continue;
      const std::uint64_t offset = (((idx[0] * nE + idx[1]) * nA + idx[2]) * nB + idx[3]) * channels;
      for (int t = 0; t < tw.count; ++t) {
        const float* s = data_.data() + tw.texel[t] * perTexel + offset;
        const float wt = w * tw.weight[t];
        for (std::uint32_t ch = 0; ch < channels; ++ch) o[ch] += wt * s[ch];
      }
    }
  }
}

}  // namespace btf::preview
