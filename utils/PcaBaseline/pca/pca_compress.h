// onionBTF -> pcaBTF: per channel (after an optional colour transform) the mean over the texels and
// a truncated SVD of the centred texel x sample matrix, quantized, with the coefficients refitted
// to the quantized mean and basis. Rank per channel fixed, or chosen to fit a byte budget.
#pragma once

#include "btfcut/factor/truncated_svd.h"

#include "btfcut/formats/pca_btf.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::pca {

struct CompressOptions {
  std::string input;   // onionBTF
  std::string output;  // pcaBTF
  // K for every channel (one value) or per channel; empty: choose by targetBytes.
  std::vector<std::uint32_t> components;
  std::uint64_t targetBytes = 0;   // with components empty: the largest file <= this many bytes
  unsigned bits = 8;               // 8 or 16 bits per code
  std::string transform = "auto";  // auto (YCbCr for LDR RGB, LogLuv for HDR RGB, else none), none, ycbcr, logluv
  factor::SvdMethod svd = factor::SvdMethod::kAuto;
  std::uint64_t seed = 1;  // randomized SVD
};

struct CompressResult {
  std::vector<std::uint32_t> components;  // per channel
  std::uint32_t transform = 0;            // BTF_TRANSFORM_*
  std::vector<std::string> svdMethods;    // per channel
  // Per channel: the share of the centred (transformed) energy the kept components carry.
  std::vector<double> retainedEnergy;
  std::uint64_t fileBytes = 0;
  double svdSeconds = 0, fitSeconds = 0, writeSeconds = 0;
};

// BTF_TRANSFORM_* for an option value and a material (UsageError for an impossible choice).
std::uint32_t ChooseTransform(const std::string& option, const MaterialInfo& material);

// Components per channel that fit `targetBytes` with the most retained energy: each further
// component costs the same bytes in every channel, so the next one goes to the channel whose next
// singular value is largest (zero singular values are never worth bytes). skeleton: the header of
// the file to be written (material, discretization, bits). Throws UsageError when even K = 0 does
// not fit.
std::vector<std::uint32_t> AllocateComponents(const format::PcaBtf& skeleton,
                                              const std::vector<Eigen::VectorXd>& singularValues,
                                              std::uint32_t maxPerChannel, std::uint64_t targetBytes);

CompressResult Compress(const CompressOptions& options);

}  // namespace btf::pca
