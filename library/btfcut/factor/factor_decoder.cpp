// The factor decoder's layout (built once from the codes) and its batched query loop.
#include "btfcut/factor/factor_decoder.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"
#include "evaluator/evaluator_common.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace btf::factor {
namespace {

constexpr std::uint32_t kCorners = 16;

std::uint32_t RoundUp(std::uint32_t n, std::uint32_t m) { return (n + m - 1) / m * m; }

float SignedSquareRoot(float v) { return std::copysign(std::sqrt(std::abs(v)), v); }
float SignedSquare(float v) { return v * std::abs(v); }

bool IsYCbCr(ColourDomain d) { return d == ColourDomain::kYCbCr || d == ColourDomain::kSquareRootYCbCr; }

// blend[b, b + kWidth) = the corners' rows weighed and summed, corners in order (the same bits for
// any block width). The block's sums stay in registers across the corners: with the corners outer
// and the columns inner GCC jammed two corners into a scalar loop that stored and reloaded every
// sum (measured: the decode's hot spot).
template <std::uint32_t kWidth, typename Code>
inline void BlendBlock(const Code* const* rows, const float* weights, std::uint32_t corners, std::uint32_t b,
                       float* blend) {
  float acc[kWidth] = {};
  for (std::uint32_t k = 0; k < corners; ++k) {
    const Code* row = rows[k] + b;
    const float w = weights[k];
    for (std::uint32_t j = 0; j < kWidth; ++j) acc[j] += w * static_cast<float>(row[j]);
  }
  for (std::uint32_t j = 0; j < kWidth; ++j) blend[b + j] = acc[j];
}

}  // namespace

void ToColourDomain(ColourDomain domain, std::span<float> v) {
  if (!IsYCbCr(domain)) return;
  if (domain == ColourDomain::kSquareRootYCbCr)
    for (float& x : v.first(3)) x = SignedSquareRoot(x);
  const shared::BtfColor3 c = shared::BtfRgbToYCbCr(shared::BtfMakeColor3(v[0], v[1], v[2]));
  v[0] = c.c0, v[1] = c.c1, v[2] = c.c2;
}

void FromColourDomain(ColourDomain domain, std::span<float> v) {
  if (!IsYCbCr(domain)) return;
  const shared::BtfColor3 c = shared::BtfYCbCrToRgb(shared::BtfMakeColor3(v[0], v[1], v[2]));
  v[0] = c.c0, v[1] = c.c1, v[2] = c.c2;
  if (domain == ColourDomain::kSquareRootYCbCr)
    for (float& x : v.first(3)) x = SignedSquare(x);
}

// One query's taps: the texels it reads (1 or 4, with their bilinear weights) and its angular corners.
struct FactorDecoder::Corners {
  std::uint32_t samples[kCorners];
  float weights[kCorners];
  std::uint32_t corners = 0;
  std::uint32_t texels[4];
  float texelWeights[2];  // x, y
  bool spatial = false;
};

FactorDecoder::FactorDecoder(std::span<const CodedChannel> channels, ColourDomain domain, FactorAxes axes)
    : domain_(domain), axes_(std::move(axes)), channels_(static_cast<std::uint32_t>(channels.size())) {
  if (channels.empty()) throw UsageError("factor decoder: no channels");
  if (IsYCbCr(domain) && channels_ != 3) {
    throw UsageError(fmt::format("factor decoder: a YCbCr domain needs 3 channels, not {}", channels_));
  }
  std::uint64_t samples = 1;
  for (int j = 0; j < 4; ++j) {
    if (axes_.axes[j].empty()) throw UsageError(fmt::format("factor decoder: axis {} has no samples", j));
    counts_[j] = static_cast<std::uint32_t>(axes_.axes[j].size());
    samples *= counts_[j];
  }
  const std::uint64_t texels = std::uint64_t{axes_.width} * axes_.height;
  if (texels == 0 || texels > std::numeric_limits<std::uint32_t>::max() ||
      samples > std::numeric_limits<std::uint32_t>::max()) {
    throw UsageError("factor decoder: no texels, or more texels or samples than 32-bit indices reach");
  }
  texels_ = static_cast<std::uint32_t>(texels);
  samples_ = static_cast<std::uint32_t>(samples);
  first_.push_back(0);
  bool fits16 = true;
  for (const CodedChannel& c : channels) {
    if (c.texels != texels_ || c.samples != samples_ || c.meanCodes.size() != samples_ ||
        c.basisCodes.size() != std::size_t{c.Components()} * samples_ ||
        c.coefficientCodes.size() != std::size_t{c.Components()} * texels_) {
      throw UsageError(fmt::format("factor decoder: a channel of {} texels x {} samples does not fit {} x {}", c.texels,
                                   c.samples, texels_, samples_));
    }
    for (std::int32_t code : c.basisCodes) fits16 = fits16 && code >= -32768 && code <= 32767;
    const std::uint64_t next = std::uint64_t{first_.back()} + RoundUp(1 + c.Components(), kLanes);
    if (next > (1u << 20)) throw UsageError("factor decoder: too many components");
    first_.push_back(static_cast<std::uint32_t>(next));
    offsets_.push_back(c.meanMinimum);
  }
  columns_ = first_.back();
  // Column first_[c] is the mean (code times quantum), then the channel's K components; padding 0.
  std::vector<float> basis(std::size_t{samples_} * columns_, 0.0f);
  weights_.assign(std::size_t{texels_} * columns_, 0.0f);
  for (std::uint32_t c = 0; c < channels_; ++c) {
    const CodedChannel& ch = channels[c];
    const std::uint32_t k0 = first_[c];
    const float quantum = static_cast<float>((double{ch.meanMaximum} - double{ch.meanMinimum}) / 255.0);
    for (std::uint32_t s = 0; s < samples_; ++s) {
      float* row = basis.data() + std::size_t{s} * columns_ + k0;
      row[0] = ch.meanCodes[s];
      for (std::uint32_t k = 0; k < ch.Components(); ++k)
        row[1 + k] = static_cast<float>(ch.basisCodes[std::size_t{k} * samples_ + s]);
    }
    for (std::uint32_t t = 0; t < texels_; ++t) {
      float* row = weights_.data() + std::size_t{t} * columns_ + k0;
      row[0] = quantum;
      for (std::uint32_t k = 0; k < ch.Components(); ++k)
        row[1 + k] = ch.scales[k] * static_cast<float>(ch.coefficientCodes[std::size_t{k} * texels_ + t]);
    }
  }
  if (fits16) {
    basis16_.assign(basis.begin(), basis.end());
  } else {
    basisFloat_ = std::move(basis);
  }
}

std::uint64_t FactorDecoder::Bytes() const {
  return basis16_.size() * sizeof(std::int16_t) + (basisFloat_.size() + weights_.size()) * sizeof(float);
}

void FactorDecoder::DecodeTexel(const float* blend, std::uint32_t texel, float* out) const {
  const float* weights = weights_.data() + std::size_t{texel} * columns_;
  for (std::uint32_t c = 0; c < channels_; ++c) {
    float partial[kLanes] = {};
    for (std::uint32_t k = first_[c]; k < first_[c + 1]; k += kLanes) {
      for (std::uint32_t j = 0; j < kLanes; ++j) partial[j] += weights[k + j] * blend[k + j];
    }
    float value = offsets_[c];
    for (std::uint32_t j = 0; j < kLanes; ++j) value += partial[j];
    out[c] = value;
  }
  FromColourDomain(domain_, std::span<float>(out, channels_));
}

void FactorDecoder::DecodeSample(std::uint32_t texel, std::uint32_t sample, std::span<float> out) const {
  if (texel >= texels_ || sample >= samples_ || out.size() != channels_) {
    throw UsageError(fmt::format("factor decoder: texel {} / sample {} outside {} x {}, or out not {} floats", texel,
                                 sample, texels_, samples_, channels_));
  }
  std::vector<float> row(columns_);
  SampleRow(sample, row.data());
  DecodeTexel(row.data(), texel, out.data());
}

void FactorDecoder::DecodeTexelSamples(std::uint32_t texel, std::span<float> out) const {
  if (texel >= texels_ || out.size() != std::size_t{samples_} * channels_) {
    throw UsageError(fmt::format("factor decoder: texel {} outside {}, or out not {} x {} floats", texel, texels_,
                                 samples_, channels_));
  }
  std::vector<float> row(columns_);
  for (std::uint32_t s = 0; s < samples_; ++s) {
    SampleRow(s, row.data());
    DecodeTexel(row.data(), texel, out.data() + std::size_t{s} * channels_);
  }
}

void FactorDecoder::SampleRow(std::uint32_t sample, float* row) const {
  for (std::uint32_t k = 0; k < columns_; ++k) {
    row[k] = IntegerBasis() ? static_cast<float>(basis16_[std::size_t{sample} * columns_ + k])
                            : basisFloat_[std::size_t{sample} * columns_ + k];
  }
}

mlvq::QueryTaps FactorDecoder::MakeTaps(const float* q, int interpolation, int wrap) const {
  const int nearest = interpolation == BTF_INTERP_NEAREST;
  // The Evaluator's conversions (the fast Onion-Slices one on every path, as pca_decode.h).
  mlvq::QueryTaps t;
  t.x = shared::BtfTexelTaps(q[0], axes_.width, wrap, interpolation == BTF_INTERP_FULL);
  t.y = shared::BtfTexelTaps(q[1], axes_.height, wrap, interpolation == BTF_INTERP_FULL);
  const shared::BtfOnionSlicesF light = shared::BtfSphericalToOnionSlicesFastF(q[2], q[5], q[4]);
  const float coordinates[4] = {q[2], q[3], light.alpha, light.beta};
  for (int j = 0; j < 4; ++j) {
    t.d[j] = shared::BtfAxisTaps(axes_.axes[j].data(), counts_[j], coordinates[j], j == 0, nearest);
  }
  return t;
}

void FactorDecoder::MakeCorners(const mlvq::QueryTaps& t, int interpolation, Corners& r) const {
  const bool nearest = interpolation == BTF_INTERP_NEAREST;
  r.corners = nearest ? 1 : kCorners;
  for (std::uint32_t corner = 0; corner < r.corners; ++corner) {
    float weight = 1.0f;
    std::uint32_t s = 0;
    for (int j = 0; j < 4; ++j) {
      const bool upper = (corner >> j) & 1u;
      s = s * counts_[j] + (upper ? t.d[j].i1 : t.d[j].i0);
      if (!nearest) weight *= upper ? t.d[j].w : 1.0f - t.d[j].w;
    }
    r.samples[corner] = s;
    r.weights[corner] = weight;
  }
  r.spatial = interpolation == BTF_INTERP_FULL;
  r.texels[0] = t.y.i0 * axes_.width + t.x.i0;
  r.texels[1] = t.y.i0 * axes_.width + t.x.i1;
  r.texels[2] = t.y.i1 * axes_.width + t.x.i0;
  r.texels[3] = t.y.i1 * axes_.width + t.x.i1;
  r.texelWeights[0] = t.x.w;
  r.texelWeights[1] = t.y.w;
}

template <typename Code>
void FactorDecoder::EvaluateRange(const Code* basis, const mlvq::QueryTaps* taps, std::size_t count, int interpolation,
                                  float* out) const {
  constexpr std::size_t kLine = 64;  // bytes per cache line
  const std::size_t rowBytes = std::size_t{columns_} * sizeof(Code);
  Corners batch[kBatch];
  std::vector<float> blend(columns_);
  std::vector<float> texel(4 * std::size_t{channels_});
  std::vector<float> corner(channels_);
  // Square roots are not linear: their corners are blended as values, each corner decoded to the
  // material's channels first (as the onionBTF's own sampler blends), at 16 weighings a texel.
  // The other domains are linear, so blending the basis rows once serves every texel.
  const bool blendValues = domain_ == ColourDomain::kSquareRootYCbCr && interpolation != BTF_INTERP_NEAREST;
  for (std::size_t begin = 0; begin < count; begin += kBatch) {
    const std::size_t n = std::min(kBatch, count - begin);
    // Every row of the batch requested before any is read: their misses overlap.
    for (std::size_t i = 0; i < n; ++i) {
      Corners& c = batch[i];
      MakeCorners(taps[begin + i], interpolation, c);
      for (std::uint32_t k = 0; k < c.corners; ++k) {
        const char* row = reinterpret_cast<const char*>(basis + std::size_t{c.samples[k]} * columns_);
        for (std::size_t b = 0; b < rowBytes; b += kLine) __builtin_prefetch(row + b);
      }
      for (std::uint32_t t = 0; t < (c.spatial ? 4u : 1u); ++t) {
        const char* row = reinterpret_cast<const char*>(weights_.data() + std::size_t{c.texels[t]} * columns_);
        for (std::size_t b = 0; b < columns_ * sizeof(float); b += kLine) __builtin_prefetch(row + b);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Corners& c = batch[i];
      // The corners' rows blended: 16 columns at a time, then 8 (columns are a multiple of kLanes).
      const Code* rows[kCorners];
      for (std::uint32_t k = 0; k < c.corners; ++k) rows[k] = basis + std::size_t{c.samples[k]} * columns_;
      float* o = out + (begin + i) * channels_;
      if (blendValues) {
        for (std::uint32_t t = 0; t < (c.spatial ? 4u : 1u); ++t) {
          float* value = c.spatial ? texel.data() + t * channels_ : o;
          std::fill(value, value + channels_, 0.0f);
          for (std::uint32_t k = 0; k < c.corners; ++k) {
            for (std::uint32_t j = 0; j < columns_; ++j) blend[j] = static_cast<float>(rows[k][j]);
            DecodeTexel(blend.data(), c.texels[t], corner.data());
            for (std::uint32_t ch = 0; ch < channels_; ++ch) value[ch] += c.weights[k] * corner[ch];
          }
        }
        if (c.spatial) Lerp(texel.data(), c.texelWeights, o);
        continue;
      }
      std::uint32_t column = 0;
      for (; column + 2 * kLanes <= columns_; column += 2 * kLanes) {
        BlendBlock<2 * kLanes>(rows, c.weights, c.corners, column, blend.data());
      }
      for (; column < columns_; column += kLanes) BlendBlock<kLanes>(rows, c.weights, c.corners, column, blend.data());
      if (!c.spatial) {
        DecodeTexel(blend.data(), c.texels[0], o);
        continue;
      }
      // 6D: the four texels in the material's channels, then the Evaluator's bilinear lerp.
      for (std::uint32_t t = 0; t < 4; ++t) DecodeTexel(blend.data(), c.texels[t], texel.data() + t * channels_);
      Lerp(texel.data(), c.texelWeights, o);
    }
  }
}

void FactorDecoder::Lerp(const float* texels, const float* weights, float* out) const {
  for (std::uint32_t ch = 0; ch < channels_; ++ch) {
    float a = texels[ch], b = texels[channels_ + ch], e = texels[2 * channels_ + ch], f = texels[3 * channels_ + ch];
    a = a + weights[0] * (b - a);
    e = e + weights[0] * (f - e);
    out[ch] = a + weights[1] * (e - a);
  }
}

void FactorDecoder::EvaluateTapsUnchecked(const mlvq::QueryTaps* taps, std::size_t count, int interpolation,
                                          float* out) const {
  if (IntegerBasis()) return EvaluateRange(basis16_.data(), taps, count, interpolation, out);
  EvaluateRange(basisFloat_.data(), taps, count, interpolation, out);
}

void FactorDecoder::EvaluateTaps(std::span<const mlvq::QueryTaps> taps, int interpolation, std::span<float> out) const {
  if (out.size() != taps.size() * channels_) throw UsageError("factor decoder: out must hold taps x channels floats");
  if (interpolation < BTF_INTERP_NEAREST || interpolation > BTF_INTERP_FULL) {
    throw UsageError(fmt::format("factor decoder: interpolation {} unknown", interpolation));
  }
  const auto inside = [](const shared::BtfTaps& t, std::uint32_t n) { return t.i0 < n && t.i1 < n; };
  for (const mlvq::QueryTaps& t : taps) {
    bool ok = inside(t.x, axes_.width) && inside(t.y, axes_.height);
    for (int j = 0; j < 4; ++j) ok = ok && inside(t.d[j], counts_[j]);
    if (!ok) throw UsageError("factor decoder: a tap lies outside the texels or the angular grid");
  }
  EvaluateTapsUnchecked(taps.data(), taps.size(), interpolation, out.data());
}

void FactorDecoder::Evaluate(std::span<const float> queries, int interpolation, int wrap, std::span<float> out,
                             unsigned threads) const {
  if (queries.size() % kQueryFloats != 0) throw UsageError("factor decoder: queries must hold 6 floats each");
  const std::size_t count = queries.size() / kQueryFloats;
  if (out.size() != count * channels_) throw UsageError("factor decoder: out must hold queries x channels floats");
  if (interpolation < BTF_INTERP_NEAREST || interpolation > BTF_INTERP_FULL || wrap < BTF_WRAP_TILE ||
      wrap > BTF_WRAP_CLAMP) {
    throw UsageError(fmt::format("factor decoder: interpolation {} or wrap {} unknown", interpolation, wrap));
  }
  // Taps a chunk at a time (the conversions' taps are inside the grids by construction).
  const auto work = [&](std::size_t a, std::size_t b) {
    constexpr std::size_t kChunk = 1024;
    std::vector<mlvq::QueryTaps> taps(kChunk);
    for (std::size_t begin = a; begin < b; begin += kChunk) {
      const std::size_t n = std::min(kChunk, b - begin);
      for (std::size_t i = 0; i < n; ++i)
        taps[i] = MakeTaps(queries.data() + (begin + i) * kQueryFloats, interpolation, wrap);
      EvaluateTapsUnchecked(taps.data(), n, interpolation, out.data() + begin * channels_);
    }
  };
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(count / 1024 + 1)));
  if (threads == 1) return work(0, count);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
  for (auto& t : pool) t.join();
}

}  // namespace btf::factor
