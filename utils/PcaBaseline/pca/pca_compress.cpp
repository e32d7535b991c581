// The PCA baseline's compression: two passes over the onionBTF per channel (the SVD, then the fit
// against the quantized factors) so that only one channel's texel x sample matrix is in memory.
#include "pca/pca_compress.h"

#include "btfcut/errors.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/log.h"
#include "common/color_transforms.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#ifndef BTFCUT_VERSION
#define BTFCUT_VERSION "unknown"
#endif

namespace btf::pca {
namespace {

constexpr std::uint64_t kChunkBytes = 16u << 20;  // onionBTF texels read at once

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const char* TransformName(std::uint32_t transform) {
  return transform == BTF_TRANSFORM_YCBCR ? "ycbcr" : transform == BTF_TRANSFORM_LOGLUV ? "logluv" : "none";
}

// One channel (after the forward colour transform) as a texels x samples matrix.
factor::RowMatrix LoadChannel(format::OnionBtfReader& reader, const std::string& path, std::uint32_t channel,
                              std::uint32_t transform) {
  const format::OnionBtfHeader& h = reader.Header();
  const std::uint64_t texels = h.material.TexelCount(), samples = h.discretization.ValuesPerChannel();
  const std::uint32_t channels = h.material.Channels();
  factor::RowMatrix x(static_cast<Eigen::Index>(texels), static_cast<Eigen::Index>(samples));
  const std::uint64_t chunk = std::max<std::uint64_t>(1, kChunkBytes / (sizeof(float) * h.ValuesPerTexel()));
  std::vector<float> buffer(std::min(chunk, texels) * h.ValuesPerTexel());
  for (std::uint64_t first = 0; first < texels; first += chunk) {
    const std::uint64_t count = std::min(chunk, texels - first);
    reader.ReadLinear(first, count, std::span(buffer.data(), count * h.ValuesPerTexel()));
    for (std::uint64_t i = 0; i < count; ++i) {
      for (std::uint64_t s = 0; s < samples; ++s) {
        const float* v = buffer.data() + (i * samples + s) * channels;
        float value = v[channel];
        if (transform != BTF_TRANSFORM_IDENTITY) {
          const shared::BtfColor3 y = shared::BtfApplyTransform(transform, 0, shared::BtfMakeColor3(v[0], v[1], v[2]));
          value = channel == 0 ? y.c0 : channel == 1 ? y.c1 : y.c2;
        }
        if (!std::isfinite(value)) {
          throw DataError(path, "values",
                          fmt::format("texel {} sample {} channel {} is not finite", first + i, s, channel));
        }
        x(static_cast<Eigen::Index>(first + i), static_cast<Eigen::Index>(s)) = value;
      }
    }
  }
  return x;
}

// Quantizes `values` into codes[at..] with its own range; returns the dequantized values.
Eigen::VectorXf QuantizeVector(const Eigen::VectorXf& values, unsigned bits, format::PcaChannel& channel,
                               std::size_t rangeIndex, std::size_t at) {
  const std::span<const float> v(values.data(), static_cast<std::size_t>(values.size()));
  const format::QuantizedRange range = format::RangeOf(v);
  channel.ranges[rangeIndex] = range;
  const std::span<std::uint16_t> codes(channel.codes.data() + at, v.size());
  format::Quantize(v, range, bits, codes);
  Eigen::VectorXf out(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i) out[i] = format::Dequantize(codes[i], range, bits);
  return out;
}

struct ChannelFactors {
  format::QuantizedRange values;  // of the (transformed) input
  Eigen::RowVectorXf mean;
  factor::SvdResult svd;
  double energy = 0;  // squared Frobenius norm of the centred matrix
};

// Bytes of the file with K = 0 everywhere, and what each further component adds (the header's
// fields have fixed widths, so the size is linear in K).
std::pair<std::uint64_t, std::uint64_t> BudgetCosts(const format::PcaBtf& skeleton) {
  format::PcaBtf s = skeleton;
  for (format::PcaChannel& c : s.channels) {
    c.components = 0;
    c.ranges.assign(1, {});
  }
  const std::uint64_t base = format::PcaBtfFileBytes(s);
  s.channels[0].components = 1;
  s.channels[0].ranges.assign(3, {});
  return {base, format::PcaBtfFileBytes(s) - base};
}

}  // namespace

std::uint32_t ChooseTransform(const std::string& option, const MaterialInfo& material) {
  const bool rgb = material.Channels() == 3;
  if (option == "auto") {
    if (!rgb) return BTF_TRANSFORM_IDENTITY;
    return material.dynamicRange == DynamicRange::kHdr ? BTF_TRANSFORM_LOGLUV : BTF_TRANSFORM_YCBCR;
  }
  if (option == "none") return BTF_TRANSFORM_IDENTITY;
  if (option != "ycbcr" && option != "logluv") {
    throw UsageError(fmt::format("--transform {}: expected auto, none, ycbcr or logluv", option));
  }
  if (!rgb)
    throw UsageError(
        fmt::format("--transform {} needs 3 channels (RGB), the material has {}", option, material.Channels()));
  return option == "ycbcr" ? BTF_TRANSFORM_YCBCR : BTF_TRANSFORM_LOGLUV;
}

std::vector<std::uint32_t> AllocateComponents(const format::PcaBtf& skeleton,
                                              const std::vector<Eigen::VectorXd>& singularValues,
                                              std::uint32_t maxPerChannel, std::uint64_t targetBytes) {
  const auto [base, perComponent] = BudgetCosts(skeleton);
  if (base > targetBytes) {
    throw UsageError(fmt::format(
        "--bytes {}: the smallest pcaBTF of this material (the means alone, K = 0) has {} bytes", targetBytes, base));
  }
  std::vector<std::uint32_t> k(skeleton.channels.size(), 0);
  std::uint64_t bytes = base;
  while (bytes + perComponent <= targetBytes) {
    int best = -1;
    double bestValue = 0;
    for (std::size_t c = 0; c < k.size(); ++c) {
      if (k[c] < maxPerChannel && k[c] < singularValues[c].size() && singularValues[c][k[c]] > bestValue) {
        best = static_cast<int>(c);
        bestValue = singularValues[c][k[c]];
      }
    }
    if (best < 0) break;
    ++k[best];
    bytes += perComponent;
  }
  return k;
}

CompressResult Compress(const CompressOptions& options) {
  if (options.bits != 8 && options.bits != 16)
    throw UsageError(fmt::format("--bits {}: expected 8 or 16", options.bits));
  format::OnionBtfReader reader(options.input);
  const format::OnionBtfHeader& h = reader.Header();
  const std::uint32_t channels = h.material.Channels();
  const std::uint64_t side = std::min(h.material.TexelCount(), h.discretization.ValuesPerChannel());

  CompressResult result;
  result.transform = ChooseTransform(options.transform, h.material);
  format::PcaBtf pca;
  pca.material = h.material;
  pca.discretization = h.discretization;
  pca.sourceViews = h.sourceViews;
  pca.sourceLights = h.sourceLights;
  pca.transform = result.transform;
  pca.bits = static_cast<std::uint8_t>(options.bits);
  pca.channels.resize(channels);

  std::vector<std::uint32_t> target(channels, 0);
  const bool byBudget = options.components.empty();
  if (byBudget) {
    if (options.targetBytes == 0) throw UsageError("give --components K or --bytes N");
    // An upper bound for any one channel: all of the budget beyond the means spent on it.
    const auto [base, perComponent] = BudgetCosts(pca);
    const std::uint64_t most = options.targetBytes > base ? (options.targetBytes - base) / perComponent : 0;
    target.assign(channels, static_cast<std::uint32_t>(std::min(side, most)));
  } else {
    if (options.components.size() != 1 && options.components.size() != channels) {
      throw UsageError(
          fmt::format("--components: give one K or one per channel ({}), not {}", channels, options.components.size()));
    }
    for (std::uint32_t c = 0; c < channels; ++c) {
      target[c] = options.components.size() == 1 ? options.components[0] : options.components[c];
      if (target[c] > side) {
        throw UsageError(fmt::format("--components {} for channel {}: at most min(texels, samples) = min({}, {}) = {}",
                                     target[c], c, h.material.TexelCount(), h.discretization.ValuesPerChannel(), side));
      }
    }
  }

  // Pass 1: means and SVDs.
  auto start = std::chrono::steady_clock::now();
  std::vector<ChannelFactors> factors(channels);
  std::vector<Eigen::VectorXd> singularValues(channels);
  for (std::uint32_t c = 0; c < channels; ++c) {
    factor::RowMatrix x = LoadChannel(reader, options.input, c, result.transform);
    factors[c].values = {x.minCoeff(), x.maxCoeff()};
    factors[c].mean = x.colwise().mean();
    x.rowwise() -= factors[c].mean;
    factors[c].energy = x.cast<double>().squaredNorm();
    factors[c].svd = factor::TruncatedSvd(x, target[c], options.svd, options.seed + c);
    singularValues[c] = factors[c].svd.singularValues;
    log::Debug("channel {}: {} SVD, {} components, largest singular value {:.6g}", c, ToString(factors[c].svd.method),
               target[c], singularValues[c].size() ? singularValues[c][0] : 0.0);
  }
  result.svdSeconds = SecondsSince(start);
  // Provenance without the components (the header has them): known before the allocation, which
  // needs the header's exact size.
  std::string methods;
  for (const ChannelFactors& f : factors) {
    result.svdMethods.push_back(ToString(f.svd.method));
    methods += (methods.empty() ? "" : ",") + result.svdMethods.back();
  }
  pca.compressor = fmt::format("pca_baseline {}: bits={} transform={} svd={}", BTFCUT_VERSION, options.bits,
                               TransformName(result.transform), methods);
  result.components = byBudget
                          ? AllocateComponents(pca, singularValues, *std::max_element(target.begin(), target.end()),
                                               options.targetBytes)
                          : target;

  // Pass 2: quantize mean and basis, refit the coefficients to them (least squares), quantize those.
  start = std::chrono::steady_clock::now();
  for (std::uint32_t c = 0; c < channels; ++c) {
    const std::uint32_t k = result.components[c];
    format::PcaChannel& channel = pca.channels[c];
    channel.components = k;
    channel.values = factors[c].values;
    channel.ranges.assign(1 + 2 * std::size_t{k}, {});
    channel.codes.assign(pca.ChannelCodes(k), 0);
    const std::size_t samples = pca.Samples(), texels = pca.Texels();
    const Eigen::VectorXf mean = QuantizeVector(factors[c].mean.transpose(), options.bits, channel, 0, 0);
    Eigen::MatrixXf basis(static_cast<Eigen::Index>(samples), k);
    for (std::uint32_t j = 0; j < k; ++j) {
      basis.col(j) = QuantizeVector(factors[c].svd.basis.col(j), options.bits, channel, 1 + j, samples * (1 + j));
    }
    if (k > 0) {
      factor::RowMatrix x = LoadChannel(reader, options.input, c, result.transform);
      x.rowwise() -= mean.transpose();
      // The pseudo-inverse covers zero columns (rank below K): their coefficients become 0.
      const Eigen::MatrixXd gram = (basis.transpose() * basis).cast<double>();
      const Eigen::MatrixXd projected = (x * basis).cast<double>();
      const Eigen::MatrixXf coefficients =
          (projected * Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(gram).pseudoInverse()).cast<float>();
      for (std::uint32_t j = 0; j < k; ++j) {
        QuantizeVector(coefficients.col(j), options.bits, channel, 1 + k + j, samples * (1 + k) + texels * j);
      }
    }
    double kept = 0;
    for (std::uint32_t j = 0; j < k && j < factors[c].svd.singularValues.size(); ++j) {
      kept += factors[c].svd.singularValues[j] * factors[c].svd.singularValues[j];
    }
    result.retainedEnergy.push_back(factors[c].energy > 0 ? std::min(1.0, kept / factors[c].energy) : 1.0);
  }
  result.fitSeconds = SecondsSince(start);

  if (byBudget) BTF_CHECK(format::PcaBtfFileBytes(pca) <= options.targetBytes);
  start = std::chrono::steady_clock::now();
  format::WritePcaBtf(options.output, pca);
  result.writeSeconds = SecondsSince(start);
  result.fileBytes = format::PcaBtfFileBytes(pca);
  return result;
}

}  // namespace btf::pca
