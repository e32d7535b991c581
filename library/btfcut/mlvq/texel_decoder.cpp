// Chained indexing over unpacked codebooks: each node reconstructs its block of one texel and
// applies its token's scaling coefficient (or inverse colour transform) on the way back up.
#include "btfcut/mlvq/texel_decoder.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/symmetry.h"
#include "common/color_transforms.h"

namespace btf::mlvq {

TexelDecoder::TexelDecoder(const format::CodeBtf& code, const std::string& path)
    : code_(code), books_(format::UnpackCodebooks(path, code)) {
  code.Counts(counts_);
  samples_ = BlockSamples(counts_, 0);
  channels_ = code.material.Channels();
  planes_.resize(code.pipeline.planes);
  for (const auto& n : code.pipeline.nodes) planes_[n.plane].resize(samples_ * n.planeChannels);
}

void TexelDecoder::DecodeTexel(std::uint32_t x, std::uint32_t y, std::span<float> out) {
  if (x >= code_.material.width || y >= code_.material.height)
    throw InternalError("DecodeTexel: texel outside the material");
  if (out.size() != ValuesPerTexel()) throw InternalError("DecodeTexel: output size mismatch");
  const std::uint64_t texel = std::uint64_t{y} * code_.material.width + x;
  Decode(0, books_[0].Row(texel), 0);
  std::copy(planes_[0].begin(), planes_[0].end(), out.begin());
}

std::vector<float> TexelDecoder::DecodeAllTexels() {
  const std::uint64_t per = ValuesPerTexel();
  std::vector<float> out(code_.material.TexelCount() * per);
  for (std::uint32_t y = 0; y < code_.material.height; ++y) {
    for (std::uint32_t x = 0; x < code_.material.width; ++x) {
      DecodeTexel(x, y, std::span(out).subspan((std::uint64_t{y} * code_.material.width + x) * per, per));
    }
  }
  return out;
}

void TexelDecoder::Decode(std::uint32_t index, std::span<const std::uint32_t> token, std::uint64_t offset) {
  const NodeLayout& node = code_.pipeline.nodes[index];
  std::vector<float>& plane = planes_[node.plane];
  const std::uint64_t block = BlockSamples(counts_, node.depth);
  const auto scaleBlock = [&](float scale) {
    for (std::uint64_t s = offset; s < offset + block; ++s) {
      for (std::uint32_t c = 0; c < node.channelCount; ++c)
        plane[s * node.planeChannels + node.channelFirst + c] *= scale;
    }
  };
  const float scale = node.scaling ? WordToFloat(token[1]) : 1.0f;
  // The rotating and mirroring modifiers: the block is the stored one read through its symmetry.
  const auto applySymmetry = [&] {
    const Symmetry symmetry = TokenSymmetry(node, token);
    if (symmetry.Identity()) return;
    ApplySourceSamples(&plane[offset * node.planeChannels + node.channelFirst], node.planeChannels, node.channelCount,
                       SourceSamples(counts_, node.depth, symmetry));
  };
  switch (node.type) {
    case NodeType::kMaterials:
      Decode(node.children[0], token, offset);
      break;
    case NodeType::kFindOrPass:
    case NodeType::kLookup:
      Decode(node.children[0], books_[index].Row(token[0]), offset);
      applySymmetry();
      scaleBlock(scale);
      break;
    case NodeType::kFindOrSplit: {
      const auto row = books_[index].Row(token[0]);
      const std::size_t width = code_.pipeline.nodes[node.children[0]].token.size();
      const std::uint64_t sub = BlockSamples(counts_, node.depth + 1);
      for (std::uint32_t i = 0; i < counts_[node.depth]; ++i) {
        Decode(node.children[0], row.subspan(i * width, width), offset + i * sub);
      }
      applySymmetry();
      scaleBlock(scale);
      break;
    }
    case NodeType::kFindOrSave: {
      const auto row = books_[index].Row(token[0]);
      for (std::uint64_t s = 0; s < block; ++s) {
        for (std::uint32_t c = 0; c < node.channelCount; ++c) {
          plane[(offset + s) * node.planeChannels + node.channelFirst + c] =
              scale * WordToFloat(row[s * node.channelCount + c]);
        }
      }
      applySymmetry();
      break;
    }
    case NodeType::kSplitChannels: {
      std::size_t at = 0;
      for (std::uint32_t child : node.children) {
        const std::size_t width = code_.pipeline.nodes[child].token.size();
        Decode(child, token.subspan(at, width), offset);
        at += width;
      }
      break;
    }
    case NodeType::kTransform: {
      Decode(node.children[0], token, offset);
      const std::vector<float>& source = planes_[node.outputPlane];
      for (std::uint64_t s = offset; s < offset + block; ++s) {
        float* target = &plane[s * node.planeChannels + node.channelFirst];
        const float* in = &source[s * node.outputChannels];
        if (node.transform == BTF_TRANSFORM_IDENTITY) {
          for (std::uint32_t c = 0; c < node.channelCount; ++c) target[c] = in[c];
        } else {
          const auto v = shared::BtfApplyTransform(node.transform, 1, shared::BtfMakeColor3(in[0], in[1], in[2]));
          target[0] = v.c0;
          target[1] = v.c1;
          target[2] = v.c2;
        }
      }
      break;
    }
  }
}

}  // namespace btf::mlvq
