// Tiny onionBTF fixtures and decode helpers of the PCA baseline tests.
#include "pca_test_data.h"

#include "pca/pca_decoder.h"

#include "btfcut/formats/pca_btf.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace btf::test {
namespace {

std::vector<double> Steps(std::uint32_t n, double lo, double hi) {
  std::vector<double> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  return v;
}

}  // namespace

format::OnionBtfHeader TinyOnionHeader(std::uint32_t width, std::uint32_t height, const std::uint32_t (&counts)[4],
                                       std::uint32_t channels, bool hdr) {
  constexpr double kPi = std::numbers::pi;
  format::OnionBtfHeader h;
  h.material.name = "pca-fixture";
  h.material.source = "pca baseline test";
  h.material.width = width;
  h.material.height = height;
  if (channels == 3) {
    h.material.channelNames = {"R", "G", "B"};
  } else {
    for (std::uint32_t c = 0; c < channels; ++c) h.material.channelNames.push_back("band" + std::to_string(c));
  }
  h.material.dynamicRange = hdr ? DynamicRange::kHdr : DynamicRange::kLdr;
  h.encoding = SampleEncoding{SampleType::kF32, Transfer::kLinear, 2.2f};
  h.discretization.viewAzimuths = Steps(counts[0], 0.0, 2 * kPi * (counts[0] - 1) / std::max(1u, counts[0]));
  h.discretization.viewElevations = Steps(counts[1], 0.0, 1.3);
  h.discretization.alphas = Steps(counts[2], -1.4, 1.4);
  h.discretization.betas = Steps(counts[3], -1.4, 1.4);
  h.resampler = "fixture";
  h.sourceViews = 20;
  h.sourceLights = 30;
  return h;
}

std::vector<float> LowRankValues(const format::OnionBtfHeader& h, std::uint32_t rank, float lo, float hi,
                                 unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::uint64_t texels = h.material.TexelCount(), samples = h.discretization.ValuesPerChannel();
  const std::uint32_t channels = h.material.Channels();
  // value = lo + (hi - lo) * (base[s,c] + sum_r a[t,r] f[r][s,c]) / (1 + rank), all terms in [0, 1].
  std::vector<double> base(samples * channels), f(rank * samples * channels), a(texels * rank);
  for (double& v : base) v = u(rng);
  for (double& v : f) v = u(rng);
  for (double& v : a) v = u(rng);
  std::vector<float> values(texels * samples * channels);
  for (std::uint64_t t = 0; t < texels; ++t) {
    for (std::uint64_t i = 0; i < samples * channels; ++i) {
      double v = base[i];
      for (std::uint32_t r = 0; r < rank; ++r) v += a[t * rank + r] * f[r * samples * channels + i];
      values[t * samples * channels + i] =
          static_cast<float>(double{lo} + (double{hi} - double{lo}) * v / (1.0 + rank));
    }
  }
  return values;
}

void WriteOnion(const std::string& path, const format::OnionBtfHeader& header, const std::vector<float>& values) {
  format::OnionBtfWriter writer(path, header);
  writer.AppendLinear(values);
  writer.Commit();
}

pca::CompressResult CompressFile(const std::string& onion, const std::string& pca, pca::CompressOptions options) {
  options.input = onion;
  options.output = pca;
  return pca::Compress(options);
}

std::vector<float> WriteAndCompress(const std::string& dir, const format::OnionBtfHeader& header, std::uint32_t rank,
                                    float lo, float hi, const pca::CompressOptions& options) {
  std::vector<float> values = LowRankValues(header, rank, lo, hi);
  WriteOnion(dir + "/m.onionBTF", header, values);
  CompressFile(dir + "/m.onionBTF", dir + "/m.pcaBTF", options);
  return values;
}

std::vector<float> DecodeAll(const std::string& pcaPath) {
  const format::PcaBtf pca = format::ReadPcaBtf(pcaPath);
  const pca::PcaDecoder decoder(pca);
  const std::uint64_t perTexel = decoder.Samples() * decoder.Channels();
  std::vector<float> out(decoder.Texels() * perTexel);
  for (std::uint32_t t = 0; t < decoder.Texels(); ++t)
    decoder.DecodeTexel(t, std::span(out).subspan(t * perTexel, perTexel));
  return out;
}

double Rmse(const std::vector<float>& a, const std::vector<float>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    e += d * d;
  }
  return std::sqrt(e / static_cast<double>(a.size()));
}

double MaxAbs(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, std::abs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
  return m;
}

}  // namespace btf::test
