#include "btfcut/factor/transform_coding.h"

#include "btfcut/errors.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace btf::factor {
namespace {

// Codes are rounded into 31 bits; beyond that the step is far below the values' precision.
constexpr double kLargestCode = 1 << 30;

std::int32_t Code(double value, double step) {
  const double code = std::nearbyint(value / step);
  if (!(std::abs(code) <= kLargestCode)) {
    throw Error(fmt::format("factor: step {:g} is too small for a value of {:g} (its code would not fit 31 bits)", step,
                            value));
  }
  return static_cast<std::int32_t>(code);
}

void QuantizeMean(const Eigen::VectorXd& mean, CodedChannel& coded) {
  const double lo = mean.size() ? mean.minCoeff() : 0.0;
  const double hi = mean.size() ? mean.maxCoeff() : 0.0;
  coded.meanMinimum = static_cast<float>(lo);
  coded.meanMaximum = static_cast<float>(hi);
  coded.meanCodes.assign(static_cast<std::size_t>(mean.size()), 0);
  if (!(coded.meanMaximum > coded.meanMinimum)) return;  // constant: every code 0 decodes to it
  const double quantum = (double{coded.meanMaximum} - double{coded.meanMinimum}) / 255.0;
  for (Eigen::Index s = 0; s < mean.size(); ++s) {
    const double code = std::nearbyint((mean[s] - double{coded.meanMinimum}) / quantum);
    coded.meanCodes[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(std::clamp(code, 0.0, 255.0));
  }
}

Eigen::VectorXd DecodedMean(const CodedChannel& coded) {
  Eigen::VectorXd mean(coded.samples);
  for (std::uint32_t s = 0; s < coded.samples; ++s) mean[s] = coded.Mean(s);
  return mean;
}

void CheckFinite(const RowMatrix& x) {
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    for (Eigen::Index s = 0; s < x.cols(); ++s) {
      if (!std::isfinite(x(t, s)))
        throw Error(fmt::format("factor: texel {} sample {} is not finite ({})", t, s, x(t, s)));
    }
  }
}

// Deflated size of codes stored at the smallest of 8, 16, 32 bits (little-endian) that holds them.
std::uint64_t DeflatedSize(const std::int32_t* codes, std::size_t count) {
  std::int64_t largest = 0;
  for (std::size_t i = 0; i < count; ++i) largest = std::max<std::int64_t>(largest, std::abs(std::int64_t{codes[i]}));
  const std::size_t width = largest <= 127 ? 1 : largest <= 32767 ? 2 : 4;
  std::vector<unsigned char> raw(count * width);
  for (std::size_t i = 0; i < count; ++i) {
    const auto bits = static_cast<std::uint32_t>(codes[i]);
    for (std::size_t b = 0; b < width; ++b) raw[i * width + b] = static_cast<unsigned char>(bits >> (8 * b));
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> out(size);
  if (compress2(out.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK) {
    throw Error("factor: zlib could not deflate a component's codes");
  }
  return size;
}

}  // namespace

CodedChannel EncodeChannel(const RowMatrix& x, const TransformCodingOptions& options) {
  if (!(std::isfinite(options.step) && options.step > 0)) {
    throw Error(fmt::format("factor: step {} must be finite and positive", options.step));
  }
  CheckFinite(x);
  CodedChannel coded;
  coded.texels = static_cast<std::uint32_t>(x.rows());
  coded.samples = static_cast<std::uint32_t>(x.cols());
  coded.step = options.step;
  const Eigen::VectorXd mean = x.cast<double>().colwise().mean().transpose();  // lazy: no double copy
  QuantizeMean(mean, coded);
  if (x.size() == 0) return coded;

  // The components are those of the exactly centred matrix; the coefficients are fitted to the
  // matrix less the 8-bit mean the decoder will add, so they absorb the mean's rounding too.
  const RowMatrix centred = (x.cast<double>().rowwise() - mean.transpose()).cast<float>();
  const std::uint64_t side = std::min<std::uint64_t>(coded.texels, coded.samples);
  const auto wanted =
      static_cast<std::uint32_t>(options.maxComponents ? std::min<std::uint64_t>(options.maxComponents, side) : side);
  const SvdResult svd = TruncatedSvd(centred, wanted, options.svd, options.seed);

  // Basis codes of sigma v, in descending sigma; the first component that rounds to zero
  // everywhere (or has no direction: sigma 0) ends the list, as every later one is smaller.
  std::vector<std::int32_t> basis;
  std::vector<double> sigmas;
  for (std::uint32_t k = 0; k < wanted; ++k) {
    const double sigma = svd.singularValues[k];
    if (!(sigma > 0) || svd.basis.col(k).isZero(0)) break;
    std::vector<std::int32_t> codes(coded.samples);
    bool any = false;
    for (std::uint32_t s = 0; s < coded.samples; ++s) {
      codes[s] = Code(sigma * double{svd.basis(s, k)}, options.step);
      any = any || codes[s] != 0;
    }
    if (!any) break;
    basis.insert(basis.end(), codes.begin(), codes.end());
    sigmas.push_back(sigma);
  }
  const auto count = static_cast<Eigen::Index>(sigmas.size());
  if (count == 0) return coded;

  // The quantized basis (K x samples, about the unit vectors v) and the least-squares coefficients
  // against it: C = X B^T (B B^T)^+ on X = x - decoded mean. A pseudo-inverse, because rounding
  // can leave two small components nearly dependent.
  // The texels x samples products in float (sums of ~1e4 terms: relative error ~1e-6, far below
  // any step), the K x K system in double.
  Eigen::MatrixXf quantizedBasis(count, coded.samples);
  for (Eigen::Index k = 0; k < count; ++k) {
    for (std::uint32_t s = 0; s < coded.samples; ++s) {
      quantizedBasis(k, s) =
          static_cast<float>(basis[static_cast<std::size_t>(k) * coded.samples + s] * options.step / sigmas[k]);
    }
  }
  const Eigen::RowVectorXf decodedMean = DecodedMean(coded).transpose().cast<float>();
  const Eigen::MatrixXd projections =
      ((x.rowwise() - decodedMean) * quantizedBasis.transpose()).cast<double>();  // texels x K
  const Eigen::MatrixXd gram = (quantizedBasis * quantizedBasis.transpose()).cast<double>();
  const Eigen::MatrixXd coefficients =
      projections * Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(gram).pseudoInverse();

  coded.basisCodes = std::move(basis);
  coded.coefficientCodes.resize(static_cast<std::size_t>(count) * coded.texels);
  for (Eigen::Index k = 0; k < count; ++k) {
    coded.scales.push_back(static_cast<float>(options.step * options.step / sigmas[k]));
    coded.singularValues.push_back(static_cast<float>(sigmas[k]));
    for (std::uint32_t t = 0; t < coded.texels; ++t) {
      coded.coefficientCodes[static_cast<std::size_t>(k) * coded.texels + t] = Code(coefficients(t, k), options.step);
    }
  }
  return coded;
}

RowMatrix DecodeChannel(const CodedChannel& coded) {
  RowMatrix values = DecodedMean(coded).transpose().cast<float>().replicate(coded.texels, 1);
  for (std::uint32_t k = 0; k < coded.Components(); ++k) {
    const Eigen::Map<const Eigen::VectorXi> b(coded.basisCodes.data() + std::size_t{k} * coded.samples, coded.samples);
    const Eigen::Map<const Eigen::VectorXi> c(coded.coefficientCodes.data() + std::size_t{k} * coded.texels,
                                              coded.texels);
    values.noalias() += (coded.scales[k] * c.cast<float>()) * b.cast<float>().transpose();
  }
  return values;
}

std::uint64_t CodedBytes(const CodedChannel& coded) {
  std::uint64_t bytes = coded.samples + 8;
  for (std::uint32_t k = 0; k < coded.Components(); ++k) {
    bytes += DeflatedSize(coded.basisCodes.data() + std::size_t{k} * coded.samples, coded.samples);
    bytes += DeflatedSize(coded.coefficientCodes.data() + std::size_t{k} * coded.texels, coded.texels);
    bytes += 8;
  }
  return bytes;
}

}  // namespace btf::factor
