// The written codeBTF's texels decoded, for the quality pass: an MLVQ file through the decode
// reference (mlvq::TexelDecoder), a factor-coded one through factor::FactorDecoder. Values in the
// onionBTF's order (samples [thetaV][phiV][alpha][beta], channels innermost).
#pragma once

#include "btfcut/factor/factor_decoder.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/reference_decoder.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace btf::compress {

class DecodedTexels {
 public:
  // `code`: one material's view (format::SelectMaterial) of the file at `path`.
  DecodedTexels(const format::CodeBtf& code, const std::string& path);
  void Decode(std::uint32_t x, std::uint32_t y, std::span<float> out) const;

 private:
  std::uint32_t width_ = 0;
  std::unique_ptr<mlvq::TexelDecoder> mlvq_;
  std::unique_ptr<factor::FactorDecoder> factor_;
};

}  // namespace btf::compress
