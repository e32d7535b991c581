// Reference decoding of whole texels from a codeBTF by chained indexing (thesis 3.7, 6.4.1.3) on
// the CPU: the ground truth for the Evaluator's generated kernels and for the Compressor's tests.
#pragma once

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/codebook.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::mlvq {

class TexelDecoder {
 public:
  // Unpacks and validates the codebooks (format::UnpackCodebooks): safe for untrusted files.
  TexelDecoder(const format::CodeBtf& code, const std::string& path);
  // Values per texel: [thetaV][phiV][alpha][beta][channel], as in the onionBTF.
  std::uint64_t ValuesPerTexel() const { return samples_ * channels_; }
  void DecodeTexel(std::uint32_t x, std::uint32_t y, std::span<float> out);
  // Every texel, row by row (texel y * width + x), each ValuesPerTexel() values as DecodeTexel's.
  std::vector<float> DecodeAllTexels();

 private:
  void Decode(std::uint32_t node, std::span<const std::uint32_t> token, std::uint64_t offset);
  const format::CodeBtf& code_;
  std::vector<Codebook> books_;
  std::uint32_t counts_[kDimensions] = {};
  std::uint64_t samples_ = 0;
  std::uint32_t channels_ = 0;
  std::vector<std::vector<float>> planes_;  // one texel per plane, [sample][plane channel]
};

}  // namespace btf::mlvq
