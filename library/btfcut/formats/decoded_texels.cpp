// Decoding a written codeBTF's texels by its codec (decoded_texels.h).
#include "btfcut/formats/decoded_texels.h"

#include "btfcut/formats/factor_section.h"

namespace btf::format {

DecodedTexels::DecodedTexels(const CodeBtf& code, const std::string& path)
    : width_(code.material.width), valuesPerTexel_(code.discretization.ValuesPerChannel() * code.material.Channels()) {
  if (!code.factor) {
    mlvq_ = std::make_unique<mlvq::TexelDecoder>(code, path);
    return;
  }
  factor::FactorAxes axes = FactorAxesOf(code.material, code.discretization);
  factor_ = std::make_unique<factor::FactorDecoder>(code.factor->channels, code.factor->domain, std::move(axes));
}

void DecodedTexels::Decode(std::uint32_t x, std::uint32_t y, std::span<float> out) const {
  if (mlvq_) return mlvq_->DecodeTexel(x, y, out);
  factor_->DecodeTexelSamples(y * width_ + x, out);
}

}  // namespace btf::format
