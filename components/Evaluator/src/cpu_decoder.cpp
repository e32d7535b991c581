// Each node type's evaluation in C++; code_generator.cpp emits the same steps as OpenCL C, so a
// change here needs the same change there (the equality test on PoCL catches a mismatch).
#include "cpu_decoder.h"

#include "common/color_transforms.h"

#include <cstring>

namespace btf::eval {

using mlvq::NodeType;

CpuDecoder::CpuDecoder(const Model& model) : model_(model) {
  const auto& nodes = model.code.pipeline.nodes;
  info_.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    NodeInfo& info = info_[i];
    info.scratch = scratchSize_;
    // Every node of a tree is active at most once at a time: a fixed slice per node suffices.
    if (n.type == NodeType::kTransform) {
      scratchSize_ += n.outputChannels;
    } else {
      scratchSize_ += 3 * std::size_t{n.planeChannels};
    }
  }
}

void CpuDecoder::Evaluate(const Coords& c, int interpolation, float* out, float* scratch) const {
  std::memset(out, 0, sizeof(float) * model_.channels);
  Eval(0, nullptr, c, interpolation, out, scratch);
}

void CpuDecoder::Eval(std::uint32_t index, const std::uint32_t* token, const Coords& query, int interpolation,
                      float* out, float* scratch) const {
  const mlvq::NodeLayout& node = model_.code.pipeline.nodes[index];
  // The rotating and mirroring modifiers: this node and its subtree read the stored block through
  // the token's symmetry, i.e. at the mapped taps (common/azimuth_symmetry.h).
  Coords mapped;
  if (node.HasSymmetry()) mapped = MapCoords(model_, query, node, token);
  const Coords& c = node.HasSymmetry() ? mapped : query;
  const NodeInfo& info = info_[index];
  const NodeSteps& steps = model_.steps[index];
  const std::uint32_t first = node.channelFirst;
  const std::uint32_t count = node.channelCount;
  float* tmp = scratch + info.scratch;
  const auto lerpInto = [&](float* a, const float* b, float w) {
    for (std::uint32_t k = first; k < first + count; ++k) a[k] = a[k] + w * (b[k] - a[k]);
  };
  const auto scale = [&]() {
    if (!node.scaling) return;
    float s;
    std::memcpy(&s, &token[1], sizeof s);
    for (std::uint32_t k = first; k < first + count; ++k) out[k] = out[k] * s;
  };
  const bool interpolate = interpolation != BTF_INTERP_NEAREST;
  const mlvq::Codebook& book = model_.books[index];
  switch (node.type) {
    case NodeType::kMaterials: {
      const std::uint32_t child = node.children[0];
      const auto row = [&](std::uint32_t tx, std::uint32_t ty) {
        return book.words.data() + (std::uint64_t{ty} * model_.width + tx) * book.columns;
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
      Eval(node.children[0], book.words.data() + std::uint64_t{token[0]} * book.columns, c, interpolation, out,
           scratch);
      scale();
      break;
    case NodeType::kFindOrSplit: {
      const std::uint32_t* row = book.words.data() + std::uint64_t{token[0]} * book.columns;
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
      const std::uint32_t* row = book.words.data() + std::uint64_t{token[0]} * book.columns;
      const std::uint32_t dims = 4 - node.depth;
      const std::uint32_t corners = interpolate ? 1u << dims : 1u;
      for (std::uint32_t k = 0; k < count; ++k) out[first + k] = 0.0f;
      for (std::uint32_t corner = 0; corner < corners; ++corner) {
        float weight = 1.0f;
        std::uint64_t sample = 0;
        for (std::uint32_t j = 0; j < dims; ++j) {
          const shared::BtfTaps& t = c.d[node.depth + j];
          const bool upper = (corner >> j) & 1u;
          sample += std::uint64_t{upper ? t.i1 : t.i0} * steps.strides[node.depth + j];
          if (interpolate) weight = weight * (upper ? t.w : 1.0f - t.w);
        }
        const std::uint32_t* values = row + sample * count;
        for (std::uint32_t k = 0; k < count; ++k) {
          float v;
          std::memcpy(&v, &values[k], sizeof v);
          out[first + k] = out[first + k] + weight * v;
        }
      }
      scale();
      break;
    }
    case NodeType::kSplitChannels: {
      std::size_t at = 0;
      for (std::uint32_t child : node.children) {
        Eval(child, token + at, c, interpolation, out, scratch);
        at += model_.code.pipeline.nodes[child].token.size();
      }
      break;
    }
    case NodeType::kTransform: {
      Eval(node.children[0], token, c, interpolation, tmp, scratch);
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        for (std::uint32_t k = 0; k < count; ++k) out[first + k] = tmp[k];
      } else {
        const shared::BtfColor3 v =
            shared::BtfApplyTransform(node.transform, 1, shared::BtfMakeColor3(tmp[0], tmp[1], tmp[2]));
        out[first + 0] = v.c0;
        out[first + 1] = v.c1;
        out[first + 2] = v.c2;
      }
      break;
    }
  }
}

}  // namespace btf::eval
