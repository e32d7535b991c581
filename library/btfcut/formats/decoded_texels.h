// A codeBTF's texels decoded whole, whichever its codec (the Compressor's quality pass, the study's
// ground truth, btfinfo's texel dump): an MLVQ file through the decode reference
// (mlvq::TexelDecoder), a factor-coded one through factor::FactorDecoder. Values in the onionBTF's
// order (samples [thetaV][phiV][alpha][beta], channels innermost).
#pragma once

#include "btfcut/factor/factor_decoder.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/reference_decoder.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace btf::format {

class DecodedTexels {
 public:
  // `code`: one material's view (format::SelectMaterial) of the file at `path`.
  DecodedTexels(const CodeBtf& code, const std::string& path);
  std::uint64_t ValuesPerTexel() const { return valuesPerTexel_; }
  void Decode(std::uint32_t x, std::uint32_t y, std::span<float> out) const;

 private:
  std::uint32_t width_ = 0;
  std::uint64_t valuesPerTexel_ = 0;
  std::unique_ptr<mlvq::TexelDecoder> mlvq_;
  std::unique_ptr<factor::FactorDecoder> factor_;
};

}  // namespace btf::format
