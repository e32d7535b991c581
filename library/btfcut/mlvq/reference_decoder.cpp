// Each node type's meaning, for whole blocks (TexelDecoder::Decode) and for one query
// (PointDecoder::Eval). Both apply, on the way back up, the symmetry of the token first and its
// scale last; leaves are [sample][channel] float words; a Transform inverts per sample.
#include "btfcut/mlvq/reference_decoder.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/symmetry.h"
#include "common/azimuth_symmetry.h"
#include "common/color_transforms.h"

#include <algorithm>

namespace btf::mlvq {

void InverseTransformSample(const NodeLayout& node, const float* in, float* out) {
  float* target = out + node.channelFirst;
  if (node.transform == BTF_TRANSFORM_IDENTITY) {
    for (std::uint32_t c = 0; c < node.channelCount; ++c) target[c] = in[c];
    return;
  }
  const shared::BtfColor3 v = shared::BtfApplyTransform(node.transform, 1, shared::BtfMakeColor3(in[0], in[1], in[2]));
  target[0] = v.c0;
  target[1] = v.c1;
  target[2] = v.c2;
}

std::vector<NodeSteps> ComputeNodeSteps(const PipelineLayout& layout, const std::uint32_t (&counts)[kDimensions]) {
  const auto& nodes = layout.nodes;
  std::vector<NodeSteps> steps(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    if (!n.children.empty()) steps[i].childWidth = static_cast<std::uint32_t>(nodes[n.children[0]].token.size());
    std::uint64_t stride = 1;
    for (int k = kDimensions - 1; k >= 0; --k) {
      steps[i].strides[static_cast<std::size_t>(k)] = stride;
      if (static_cast<std::uint32_t>(k) >= n.depth) stride *= counts[k];
    }
  }
  return steps;
}

QueryTaps CornerTaps(const QueryTaps& taps, std::uint32_t depth, std::uint32_t corner) {
  QueryTaps c = taps;
  for (std::uint32_t j = 0; depth + j < kDimensions; ++j) {
    shared::BtfTaps& t = c.d[depth + j];
    const std::uint32_t i = (corner >> j) & 1u ? t.i1 : t.i0;
    t = shared::BtfMakeTaps(i, i, 0.0f);
  }
  return c;
}

float CornerWeight(const QueryTaps& taps, std::uint32_t depth, std::uint32_t corner) {
  float weight = 1.0f;
  for (std::uint32_t j = 0; depth + j < kDimensions; ++j) {
    const shared::BtfTaps& t = taps.d[depth + j];
    weight = weight * ((corner >> j) & 1u ? t.w : 1.0f - t.w);
  }
  return weight;
}

QueryTaps MapTaps(const std::uint32_t (&counts)[kDimensions], const QueryTaps& query, const NodeLayout& node,
                  const std::uint32_t* token) {
  QueryTaps c = query;
  const unsigned rotation = node.rotate ? token[node.RotationWord()] : 0u;
  const unsigned mirror = node.mirror ? token[node.MirrorWord()] : 0u;
  if (node.depth == 0) {
    c.d[0].i0 = shared::BtfAzimuthSource(c.d[0].i0, counts[0], rotation, mirror);
    c.d[0].i1 = shared::BtfAzimuthSource(c.d[0].i1, counts[0], rotation, mirror);
  }
  c.d[2].i0 = shared::BtfAlphaSource(c.d[2].i0, counts[2], mirror);
  c.d[2].i1 = shared::BtfAlphaSource(c.d[2].i1, counts[2], mirror);
  return c;
}

// ---- whole texels -------------------------------------------------------------------------------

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
  const float scale = TokenScale(node, token.data());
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
      Decode(node.children[0], books_[index].Row(TokenRow(token.data())), offset);
      applySymmetry();
      scaleBlock(scale);
      break;
    case NodeType::kFindOrSplit: {
      const auto row = books_[index].Row(TokenRow(token.data()));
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
      const auto row = books_[index].Row(TokenRow(token.data()));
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
        InverseTransformSample(node, &source[s * node.outputChannels], &plane[s * node.planeChannels]);
      }
      break;
    }
  }
}

// ---- one query ----------------------------------------------------------------------------------

PointDecoder::PointDecoder(const PipelineLayout& layout, std::span<const Codebook> books,
                           const std::uint32_t (&counts)[kDimensions], std::uint32_t width)
    : layout_(layout), books_(books), width_(width), steps_(ComputeNodeSteps(layout, counts)) {
  std::copy(std::begin(counts), std::end(counts), counts_);
  if (books.size() != layout.nodes.size()) throw InternalError("PointDecoder: not one codebook slot per node");
  scratchAt_.resize(layout.nodes.size());
  for (std::size_t i = 0; i < layout.nodes.size(); ++i) {
    const NodeLayout& n = layout.nodes[i];
    scratchAt_[i] = scratchSize_;
    // Every node of a tree is active at most once at a time: a fixed slice per node suffices.
    scratchSize_ += n.type == NodeType::kTransform ? n.outputChannels : 3 * std::size_t{n.planeChannels};
  }
}

void PointDecoder::Evaluate(const QueryTaps& taps, int interpolation, float* out, float* scratch) const {
  std::fill_n(out, layout_.nodes[0].planeChannels, 0.0f);
  Eval(0, nullptr, taps, interpolation, out, scratch);
}

void PointDecoder::Eval(std::uint32_t index, const std::uint32_t* token, const QueryTaps& query, int interpolation,
                        float* out, float* scratch) const {
  const NodeLayout& node = layout_.nodes[index];
  // The rotating and mirroring modifiers: this node and its subtree read the stored block through
  // the token's symmetry, i.e. at the mapped taps.
  QueryTaps mapped;
  if (node.HasSymmetry()) mapped = MapTaps(counts_, query, node, token);
  const QueryTaps& c = node.HasSymmetry() ? mapped : query;
  const NodeSteps& steps = steps_[index];
  const std::uint32_t first = node.channelFirst;
  const std::uint32_t count = node.channelCount;
  float* tmp = scratch + scratchAt_[index];
  const auto lerpInto = [&](float* a, const float* b, float w) {
    for (std::uint32_t k = first; k < first + count; ++k) a[k] = a[k] + w * (b[k] - a[k]);
  };
  const auto scale = [&]() {
    if (!node.scaling) return;
    const float s = TokenScale(node, token);
    for (std::uint32_t k = first; k < first + count; ++k) out[k] = out[k] * s;
  };
  const bool interpolate = interpolation != BTF_INTERP_NEAREST;
  const Codebook& book = books_[index];
  const auto entry = [&](const std::uint32_t* t) {
    return book.words.data() + std::uint64_t{TokenRow(t)} * book.columns;
  };
  switch (node.type) {
    case NodeType::kMaterials: {
      const std::uint32_t child = node.children[0];
      const auto row = [&](std::uint32_t tx, std::uint32_t ty) {
        return book.words.data() + (std::uint64_t{ty} * width_ + tx) * book.columns;
      };
      Eval(child, row(c.x.i0, c.y.i0), c, interpolation, out, scratch);
      if (interpolation == BTF_INTERP_FULL) {
        float* b = tmp;
        float* cc = tmp + node.planeChannels;
        float* d = tmp + 2 * std::size_t{node.planeChannels};
        Eval(child, row(c.x.i1, c.y.i0), c, interpolation, b, scratch);
        Eval(child, row(c.x.i0, c.y.i1), c, interpolation, cc, scratch);
        Eval(child, row(c.x.i1, c.y.i1), c, interpolation, d, scratch);
        lerpInto(out, b, c.x.w);
        lerpInto(cc, d, c.x.w);
        lerpInto(out, cc, c.y.w);
      }
      break;
    }
    case NodeType::kFindOrPass:
    case NodeType::kLookup:
      Eval(node.children[0], entry(token), c, interpolation, out, scratch);
      scale();
      break;
    case NodeType::kFindOrSplit: {
      const std::uint32_t* row = entry(token);
      const shared::BtfTaps& t = c.d[node.depth];
      Eval(node.children[0], row + std::uint64_t{t.i0} * steps.childWidth, c, interpolation, out, scratch);
      if (interpolate) {
        Eval(node.children[0], row + std::uint64_t{t.i1} * steps.childWidth, c, interpolation, tmp, scratch);
        lerpInto(out, tmp, t.w);
      }
      scale();
      break;
    }
    case NodeType::kFindOrSave: {
      const std::uint32_t* row = entry(token);
      const std::uint32_t dims = kDimensions - node.depth;
      const std::uint32_t corners = interpolate ? 1u << dims : 1u;
      for (std::uint32_t k = 0; k < count; ++k) out[first + k] = 0.0f;
      for (std::uint32_t corner = 0; corner < corners; ++corner) {
        const float weight = interpolate ? CornerWeight(c, node.depth, corner) : 1.0f;
        std::uint64_t sample = 0;
        for (std::uint32_t j = 0; j < dims; ++j) {
          const shared::BtfTaps& t = c.d[node.depth + j];
          sample += std::uint64_t{(corner >> j) & 1u ? t.i1 : t.i0} * steps.strides[node.depth + j];
        }
        const std::uint32_t* values = row + sample * count;
        for (std::uint32_t k = 0; k < count; ++k) out[first + k] = out[first + k] + weight * WordToFloat(values[k]);
      }
      scale();
      break;
    }
    case NodeType::kSplitChannels: {
      std::size_t at = 0;
      for (std::uint32_t child : node.children) {
        Eval(child, token + at, c, interpolation, out, scratch);
        at += layout_.nodes[child].token.size();
      }
      break;
    }
    case NodeType::kTransform:
      if (!interpolate || !BlendsAfterInverse(node)) {
        Eval(node.children[0], token, c, interpolation, tmp, scratch);
        InverseTransformSample(node, tmp, out);
        break;
      }
      // Blended in linear RGB, corner by corner (BlendsAfterInverse).
      for (std::uint32_t k = 0; k < count; ++k) out[first + k] = 0.0f;
      for (std::uint32_t corner = 0; corner < 1u << (kDimensions - node.depth); ++corner) {
        Eval(node.children[0], token, CornerTaps(c, node.depth, corner), BTF_INTERP_NEAREST, tmp, scratch);
        const shared::BtfColor3 v =
            shared::BtfApplyTransform(node.transform, 1, shared::BtfMakeColor3(tmp[0], tmp[1], tmp[2]));
        const float w = CornerWeight(c, node.depth, corner);
        out[first + 0] = out[first + 0] + w * v.c0;
        out[first + 1] = out[first + 1] + w * v.c1;
        out[first + 2] = out[first + 2] + w * v.c2;
      }
      break;
  }
}

}  // namespace btf::mlvq
