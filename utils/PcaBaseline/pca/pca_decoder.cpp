// Dequantization into pca_decode.h's layout (basis sample-major, so that one sample's K weights are
// contiguous), and the C++ loops over the shared per-query functions.
#include "pca/pca_decoder.h"

#include "btfcut/errors.h"
#include "pca/pca_decode.h"

#include <algorithm>
#include <thread>

namespace btf::pca {
namespace {

shared::BtfPcaView ViewOf(const PcaDecoder& d) {
  shared::BtfPcaView m;
  m.mean = d.Mean().data();
  m.basis = d.Basis().data();
  m.coefficients = d.Coefficients().data();
  m.prefix = d.Prefix().data();
  m.limits = d.Limits().data();
  m.samples = static_cast<unsigned>(d.Samples());
  m.texels = static_cast<unsigned>(d.Texels());
  m.channels = d.Channels();
  m.transform = d.Transform();
  return m;
}

}  // namespace

PcaDecoder::PcaDecoder(const format::PcaBtf& pca)
    : channels_(pca.material.Channels()),
      width_(pca.material.width),
      height_(pca.material.height),
      transform_(pca.transform),
      samples_(pca.Samples()),
      texels_(pca.Texels()) {
  // pca_decode.h indexes with 32-bit texel and sample numbers.
  if (samples_ > 0xffffffffu || texels_ > 0xffffffffu) throw Error("pcaBTF too large for the decoder's 32-bit indices");
  prefix_.assign(channels_ + 1, 0);
  for (std::uint32_t c = 0; c < channels_; ++c) {
    const std::uint64_t next = std::uint64_t{prefix_[c]} + pca.channels[c].components;
    if (next > 0xffffffffu) throw Error("pcaBTF has too many components for the decoder");
    prefix_[c + 1] = static_cast<std::uint32_t>(next);
  }
  mean_.resize(samples_ * channels_);
  basis_.resize(samples_ * prefix_[channels_]);
  coefficients_.resize(texels_ * prefix_[channels_]);
  const unsigned bits = pca.bits;
  for (std::uint32_t c = 0; c < channels_; ++c) {
    const format::PcaChannel& ch = pca.channels[c];
    limits_.push_back(ch.values.minimum);
    limits_.push_back(ch.values.maximum);
    const std::uint32_t count = ch.components;
    const std::uint16_t* codes = ch.codes.data();
    for (std::uint64_t s = 0; s < samples_; ++s)
      mean_[c * samples_ + s] = format::Dequantize(codes[s], ch.ranges[0], bits);
    codes += samples_;
    float* basis = basis_.data() + samples_ * prefix_[c];
    for (std::uint32_t k = 0; k < count; ++k, codes += samples_) {
      for (std::uint64_t s = 0; s < samples_; ++s)
        basis[s * count + k] = format::Dequantize(codes[s], ch.ranges[1 + k], bits);
    }
    float* coefficients = coefficients_.data() + texels_ * prefix_[c];
    for (std::uint32_t k = 0; k < count; ++k, codes += texels_) {
      for (std::uint64_t t = 0; t < texels_; ++t) {
        coefficients[t * count + k] = format::Dequantize(codes[t], ch.ranges[1 + count + k], bits);
      }
    }
  }
  const std::vector<double>* axes[4] = {&pca.discretization.viewAzimuths, &pca.discretization.viewElevations,
                                        &pca.discretization.alphas, &pca.discretization.betas};
  for (int j = 0; j < 4; ++j) {
    counts_[j] = static_cast<std::uint32_t>(axes[j]->size());
    for (double v : *axes[j]) axes_.push_back(static_cast<float>(v));  // the Evaluator's float axes
  }
}

std::uint64_t PcaDecoder::FactorBytes() const {
  return sizeof(float) * (mean_.size() + basis_.size() + coefficients_.size() + limits_.size()) +
         sizeof(std::uint32_t) * prefix_.size();
}

void PcaDecoder::DecodeSamples(std::span<const std::uint32_t> texels, std::span<const std::uint32_t> samples,
                               std::span<float> out) const {
  if (texels.size() != samples.size() || out.size() != texels.size() * channels_) {
    throw UsageError("DecodeSamples: texels, samples and out sizes do not match");
  }
  const shared::BtfPcaView m = ViewOf(*this);
  const float weight = 1.0f;
  for (std::size_t i = 0; i < texels.size(); ++i) {
    if (texels[i] >= texels_ || samples[i] >= samples_) {
      throw UsageError(fmt::format("lookup {}: texel {} / sample {} outside the {} texels / {} samples", i, texels[i],
                                   samples[i], texels_, samples_));
    }
    shared::BtfPcaTexelValues(m, texels[i], &samples[i], &weight, 1, out.data() + i * channels_);
  }
}

void PcaDecoder::DecodeTexel(std::uint32_t texel, std::span<float> out) const {
  if (texel >= texels_ || out.size() != samples_ * channels_)
    throw UsageError("DecodeTexel: texel or out size out of range");
  const shared::BtfPcaView m = ViewOf(*this);
  const float weight = 1.0f;
  for (std::uint32_t s = 0; s < samples_; ++s)
    shared::BtfPcaTexelValues(m, texel, &s, &weight, 1, out.data() + s * channels_);
}

void PcaDecoder::Evaluate(std::span<const float> queries, Interpolation interpolation, Wrap wrap, std::span<float> out,
                          unsigned threads) const {
  if (queries.size() % kQueryFloats != 0) throw UsageError("Evaluate: queries must hold 6 floats each");
  const std::size_t count = queries.size() / kQueryFloats;
  if (out.size() != count * channels_) throw UsageError("Evaluate: out must hold queries x channels floats");
  const shared::BtfPcaView m = ViewOf(*this);
  const auto work = [&](std::size_t begin, std::size_t end) {
    std::vector<float> scratch(3 * std::size_t{channels_});
    for (std::size_t i = begin; i < end; ++i) {
      shared::BtfPcaEvaluate(m, axes_.data(), counts_, width_, height_, queries.data() + i * kQueryFloats,
                             static_cast<int>(interpolation), static_cast<int>(wrap), out.data() + i * channels_,
                             scratch.data());
    }
  };
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(count / 1024 + 1)));
  if (threads == 1) return work(0, count);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
  for (auto& t : pool) t.join();
}

}  // namespace btf::pca
