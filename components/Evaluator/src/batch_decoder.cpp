// Two passes over the visit plan per batch: down (pre-order) every visit's token pointer for every
// query, prefetching the rows its node reads; up (reverse pre-order) every visit's values from its
// children's, with mlvq::PointDecoder::Eval's arithmetic (the decode reference) in its order (lerp a + w (b - a),
// corners summed from 0 in corner order, the scale last), so that both paths give the same floats.
#include "batch_decoder.h"

#include "btfcut/errors.h"
#include "btfcut/util/target_clones.h"
#include "common/color_transforms.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace btf::eval {

using mlvq::NodeType;

namespace {

void Prefetch(const void* address) { __builtin_prefetch(address, 0, 3); }

}  // namespace

BatchDecoder::BatchDecoder(const Model& model, int interpolation) : model_(model) {
  const auto& nodes = model.code.pipeline.nodes;
  if (nodes.empty() || nodes[0].type != NodeType::kMaterials || nodes[0].channelFirst != 0 ||
      nodes[0].channelCount != model.channels) {
    throw InternalError("BatchDecoder: the root must be Materials over every channel");
  }
  Plan(0, -1, Source::kNone, 0, 0, -1, interpolation);
}

std::uint32_t BatchDecoder::Plan(std::uint32_t node, std::int32_t parent, Source source, std::uint32_t tap,
                                 std::uint32_t offset, std::int64_t valueAt, int mode, bool corner) {
  const auto& nodes = model_.code.pipeline.nodes;
  const mlvq::NodeLayout& n = nodes[node];
  const auto index = static_cast<std::uint32_t>(visits_.size());
  const std::uint32_t inherited = parent < 0 ? 0 : visits_[static_cast<std::size_t>(parent)].slot;
  Visit v{.node = node,
          .parent = parent,
          .source = source,
          .tap = tap,
          .offset = offset,
          .slot = n.HasSymmetry() || corner ? slots_++ : inherited,
          .mode = mode,
          .corner = corner};
  if (valueAt >= 0) {
    v.value = static_cast<std::uint32_t>(valueAt);  // the parent's block (or its channels): combined in place
  } else {
    v.value = valueFloats_;
    valueFloats_ += n.channelCount * static_cast<std::uint32_t>(kBatch);
  }
  visits_.push_back(v);
  // Children whose values the parent keeps as they are (or changes in place) write into its block.
  const std::int64_t shared = v.value;
  std::vector<std::uint32_t> children;
  const bool interpolate = mode != BTF_INTERP_NEAREST;
  switch (n.type) {
    case NodeType::kMaterials: {
      const std::uint32_t corners = mode == BTF_INTERP_FULL ? 4 : 1;
      for (std::uint32_t k = 0; k < corners; ++k) {
        children.push_back(Plan(n.children[0], index, Source::kTexel, k, 0, k == 0 ? shared : -1, mode));
      }
      break;
    }
    case NodeType::kFindOrPass:
    case NodeType::kLookup:
      children.push_back(Plan(n.children[0], index, Source::kRow, 0, 0, shared, mode));
      break;
    case NodeType::kFindOrSplit:
      children.push_back(Plan(n.children[0], index, Source::kSplit, 0, 0, shared, mode));
      if (interpolate) children.push_back(Plan(n.children[0], index, Source::kSplit, 1, 0, -1, mode));
      break;
    case NodeType::kFindOrSave:
      break;
    case NodeType::kSplitChannels: {
      std::uint32_t at = 0;
      for (std::uint32_t child : n.children) {
        const std::int64_t channels = nodes[child].channelFirst - n.channelFirst;
        children.push_back(Plan(child, index, Source::kOffset, 0, at, shared + channels * std::int64_t{kBatch}, mode));
        at += static_cast<std::uint32_t>(nodes[child].token.size());
      }
      break;
    }
    case NodeType::kTransform:
      if (interpolate && mlvq::BlendsAfterInverse(n)) {
        // The subtree at every corner below, nearest there, each into a block of its own.
        for (std::uint32_t k = 0; k < 1u << (mlvq::kDimensions - n.depth); ++k) {
          children.push_back(Plan(n.children[0], index, Source::kSame, k, 0, -1, BTF_INTERP_NEAREST, true));
        }
        break;
      }
      // In place per query: all three inputs are read before the outputs are written.
      children.push_back(
          Plan(n.children[0], index, Source::kSame, 0, 0, n.outputChannels == n.channelCount ? shared : -1, mode));
      break;
  }
  visits_[index].children = std::move(children);
  return index;
}

BatchDecoder::Scratch BatchDecoder::MakeScratch() const {
  Scratch s;
  s.tokens.resize(visits_.size() * kBatch);
  s.rows.resize(visits_.size() * kBatch);
  s.coords.resize(std::size_t{slots_} * kBatch);
  s.values.resize(valueFloats_);
  return s;
}

void BatchDecoder::FindTokens(const Visit& v, std::uint32_t index, std::size_t n, Scratch& s) const {
  const auto& nodes = model_.code.pipeline.nodes;
  const mlvq::NodeLayout& node = nodes[v.node];
  const std::uint32_t** tokens = s.tokens.data() + std::size_t{index} * kBatch;
  const Coords* coords = s.coords.data() + std::size_t{v.slot} * kBatch;
  if (v.parent >= 0) {
    const Visit& p = visits_[static_cast<std::size_t>(v.parent)];
    const std::uint32_t** parentTokens = s.tokens.data() + static_cast<std::size_t>(v.parent) * kBatch;
    const std::uint32_t** parentRows = s.rows.data() + static_cast<std::size_t>(v.parent) * kBatch;
    const Coords* parentCoords = s.coords.data() + std::size_t{p.slot} * kBatch;
    switch (v.source) {
      case Source::kNone:
        break;
      case Source::kTexel: {
        // Materials' rows, one per texel: the only source that reads the parent's codebook itself.
        const std::uint32_t* words = model_.books[p.node].words.data();
        const std::uint64_t columns = model_.books[p.node].columns;
        for (std::size_t q = 0; q < n; ++q) {
          const Coords& c = parentCoords[q];
          const std::uint32_t tx = (v.tap & 1u) ? c.x.i1 : c.x.i0, ty = (v.tap & 2u) ? c.y.i1 : c.y.i0;
          tokens[q] = words + (std::uint64_t{ty} * model_.width + tx) * columns;
        }
        break;
      }
      case Source::kRow:
        for (std::size_t q = 0; q < n; ++q) tokens[q] = parentRows[q];
        break;
      case Source::kSplit: {
        const std::uint32_t depth = nodes[p.node].depth, width = model_.steps[p.node].childWidth;
        for (std::size_t q = 0; q < n; ++q) {
          const shared::BtfTaps& t = parentCoords[q].d[depth];
          tokens[q] = parentRows[q] + std::uint64_t{v.tap ? t.i1 : t.i0} * width;
        }
        break;
      }
      case Source::kOffset:
        for (std::size_t q = 0; q < n; ++q) tokens[q] = parentTokens[q] + v.offset;
        break;
      case Source::kSame:
        for (std::size_t q = 0; q < n; ++q) tokens[q] = parentTokens[q];
        break;
    }
    // Own coordinates: the parent's collapsed onto a LogLuv corner, then mapped by a symmetry.
    Coords* own = s.coords.data() + std::size_t{v.slot} * kBatch;
    const Coords* from = parentCoords;
    if (v.corner) {
      for (std::size_t q = 0; q < n; ++q) own[q] = mlvq::CornerTaps(parentCoords[q], nodes[p.node].depth, v.tap);
      from = own;
    }
    if (node.HasSymmetry()) {
      for (std::size_t q = 0; q < n; ++q) own[q] = MapCoords(model_, from[q], node, tokens[q]);
    }
  }
  // The rows this node reads, found once (its children and its values start from them) and
  // requested now: they are needed next.
  // Locals, not members read in the loops: a pointer stored into `rows` might alias them.
  const std::uint32_t* const words = model_.books[v.node].words.data();
  const std::uint64_t columns = model_.books[v.node].columns;
  const std::uint32_t** rows = s.rows.data() + std::size_t{index} * kBatch;
  switch (node.type) {
    case NodeType::kFindOrPass:
    case NodeType::kLookup:
      for (std::size_t q = 0; q < n; ++q) {
        rows[q] = words + std::uint64_t{tokens[q][0]} * columns;
        Prefetch(rows[q]);
      }
      break;
    case NodeType::kFindOrSplit: {
      const std::uint32_t width = model_.steps[v.node].childWidth;
      for (std::size_t q = 0; q < n; ++q) {
        const std::uint32_t* row = rows[q] = words + std::uint64_t{tokens[q][0]} * columns;
        const shared::BtfTaps& t = coords[q].d[node.depth];
        Prefetch(row + std::uint64_t{t.i0} * width);
        Prefetch(row + std::uint64_t{t.i1} * width);
      }
      break;
    }
    case NodeType::kFindOrSave:
      // The leaf's row start only: prefetching the corners' samples (the taps' offsets computed
      // here a second time) cost more than it saved (4D on stone_rough 128^2, 19.3 MB codebooks:
      // coherent 1.23x, random 1.05x without it, in-cache codebooks 1.15-1.18x); the row start
      // alone, one line of the bundled leaves' 1-2, gains 1.14-1.17x per CPU-second there.
      for (std::size_t q = 0; q < n; ++q) {
        rows[q] = words + std::uint64_t{tokens[q][0]} * columns;
        Prefetch(rows[q]);
      }
      break;
    default:
      break;
  }
}

namespace {

// One query's FindOrSave block: the corners' weighted values summed from 0 in corner order, then
// scaled (the reference's order). kChannels > 0: that many channels in registers; 0: `count`.
// kDims > 0: the leaf's dimensions (4 - depth) known at compile time, so the corner and weight
// loops unroll; 0: `4 - depth`. The weight of a corner is 1 times each dimension's factor in
// dimension order, as in the reference, so unrolling changes no rounding.
template <std::uint32_t kChannels, std::uint32_t kDims, bool kInterpolate>
void SumCorners(const std::uint32_t* row, const Coords& c, std::uint32_t depth, std::uint32_t count,
                const std::array<std::uint64_t, 4>& strides, const float* scale, float* out, float* acc) {
  const std::uint32_t channels = kChannels > 0 ? kChannels : count;
  const std::uint32_t dims = kDims > 0 ? kDims : 4 - depth;
  const std::uint32_t corners = kInterpolate ? 1u << dims : 1u;
  float local[kChannels > 0 ? kChannels : 1];
  float* sum = kChannels > 0 ? local : acc;
  for (std::uint32_t k = 0; k < channels; ++k) sum[k] = 0.0f;
  for (std::uint32_t corner = 0; corner < corners; ++corner) {
    float weight = 1.0f;
    std::uint64_t sample = 0;
    for (std::uint32_t j = 0; j < dims; ++j) {
      const shared::BtfTaps& t = c.d[depth + j];
      const bool upper = (corner >> j) & 1u;
      sample += std::uint64_t{upper ? t.i1 : t.i0} * strides[depth + j];
      if (kInterpolate) weight = weight * (upper ? t.w : 1.0f - t.w);
    }
    const std::uint32_t* values = row + sample * channels;
    for (std::uint32_t k = 0; k < channels; ++k) sum[k] = sum[k] + weight * mlvq::WordToFloat(values[k]);
  }
  for (std::uint32_t k = 0; k < channels; ++k) out[k * BatchDecoder::kBatch] = scale ? sum[k] * *scale : sum[k];
}

}  // namespace

void BatchDecoder::LeafValues(const Visit& v, std::uint32_t index, std::size_t n, Scratch& s) const {
  const mlvq::NodeLayout& node = model_.code.pipeline.nodes[v.node];
  const std::uint32_t* const* tokens = s.tokens.data() + std::size_t{index} * kBatch;
  const std::uint32_t* const* rows = s.rows.data() + std::size_t{index} * kBatch;
  const Coords* coords = s.coords.data() + std::size_t{v.slot} * kBatch;
  float* out = s.values.data() + v.value;
  const std::uint32_t count = node.channelCount;
  const bool interpolate = v.mode != BTF_INTERP_NEAREST;
  const auto& strides = model_.steps[v.node].strides;
  std::vector<float> wide(count > 3 ? count : 0);  // multispectral leaves only: no allocation per batch
  // One instantiation per channel count, leaf dimension count and mode, so that the corner sums
  // inline into the loop and unroll (the bundled pipelines' leaves: 1 or 2 channels, 1 dimension).
  const auto each = [&](auto channels, auto dims, auto interpolating) {
    for (std::size_t q = 0; q < n; ++q) {
      const std::uint32_t* row = rows[q];
      float scale = 1.0f;
      if (node.scaling) scale = mlvq::WordToFloat(tokens[q][1]);
      SumCorners<decltype(channels)::value, decltype(dims)::value, decltype(interpolating)::value>(
          row, coords[q], node.depth, count, strides, node.scaling ? &scale : nullptr, out + q, wide.data());
    }
  };
  const auto withDims = [&](auto channels) {
    using D1 = std::integral_constant<std::uint32_t, 1>;
    using D2 = std::integral_constant<std::uint32_t, 2>;
    using Dn = std::integral_constant<std::uint32_t, 0>;
    if (!interpolate) return each(channels, Dn{}, std::false_type{});  // one corner whatever the depth
    switch (4 - node.depth) {
      case 1:
        return each(channels, D1{}, std::true_type{});
      case 2:
        return each(channels, D2{}, std::true_type{});
      default:
        return each(channels, Dn{}, std::true_type{});
    }
  };
  switch (count) {
    case 1:
      withDims(std::integral_constant<std::uint32_t, 1>{});
      break;
    case 2:
      withDims(std::integral_constant<std::uint32_t, 2>{});
      break;
    case 3:
      withDims(std::integral_constant<std::uint32_t, 3>{});
      break;
    default:
      withDims(std::integral_constant<std::uint32_t, 0>{});
      break;
  }
}

BTFCUT_AVX2_CLONES void BatchDecoder::Combine(const Visit& v, std::uint32_t index, std::size_t n, Scratch& s) const {
  const mlvq::NodeLayout& node = model_.code.pipeline.nodes[v.node];
  const std::uint32_t* const* tokens = s.tokens.data() + std::size_t{index} * kBatch;
  const Coords* coords = s.coords.data() + std::size_t{v.slot} * kBatch;
  float* out = s.values.data() + v.value;
  const std::uint32_t count = node.channelCount;
  const auto child = [&](std::size_t k) __attribute__((always_inline)) {
    return s.values.data() + visits_[v.children[k]].value;
  };
  const auto scale = [&]() __attribute__((always_inline)) {
    if (!node.scaling) return;
    for (std::size_t q = 0; q < n; ++q) {
      const float f = mlvq::WordToFloat(tokens[q][1]);
      for (std::uint32_t k = 0; k < count; ++k) out[k * kBatch + q] = out[k * kBatch + q] * f;
    }
  };
  // a + w (b - a) into `into`, per channel, w per query.
  const auto lerp = [&](float* into, const float* a, const float* b, auto weight) __attribute__((always_inline)) {
    for (std::uint32_t k = 0; k < count; ++k) {
      for (std::size_t q = 0; q < n; ++q) {
        const float x = a[k * kBatch + q];
        into[k * kBatch + q] = x + weight(q) * (b[k * kBatch + q] - x);
      }
    }
  };
  // The first child (and SplitChannels' every child) wrote into this visit's block (Plan).
  switch (node.type) {
    case NodeType::kMaterials:
      if (v.children.size() == 4) {
        // Reference: out = c0; lerp(out, c1, x.w); lerp(c2, c3, x.w); lerp(out, c2, y.w).
        lerp(
            out, out, child(1), [&](std::size_t q) __attribute__((always_inline)) { return coords[q].x.w; });
        lerp(
            child(2), child(2), child(3), [&](std::size_t q) __attribute__((always_inline)) { return coords[q].x.w; });
        lerp(
            out, out, child(2), [&](std::size_t q) __attribute__((always_inline)) { return coords[q].y.w; });
      }
      break;
    case NodeType::kFindOrPass:
    case NodeType::kLookup:
      scale();
      break;
    case NodeType::kFindOrSplit:
      if (v.children.size() == 2)
        lerp(
            out, out,
            child(1), [&](std::size_t q) __attribute__((always_inline)) { return coords[q].d[node.depth].w; });
      scale();
      break;
    case NodeType::kFindOrSave:
      LeafValues(v, index, n, s);
      break;
    case NodeType::kSplitChannels:
      break;
    case NodeType::kTransform: {
      if (v.children.size() > 1) {
        // The LogLuv blend (mlvq::BlendsAfterInverse): each corner inverted, then summed from 0
        // with its weight in corner order, as the reference does.
        for (std::uint32_t k = 0; k < count; ++k) std::fill_n(out + k * kBatch, n, 0.0f);
        for (std::uint32_t corner = 0; corner < v.children.size(); ++corner) {
          const float* in = child(corner);
          for (std::size_t q = 0; q < n; ++q) {
            const shared::BtfColor3 c = shared::BtfApplyTransform(
                node.transform, 1, shared::BtfMakeColor3(in[q], in[kBatch + q], in[2 * kBatch + q]));
            const float w = mlvq::CornerWeight(coords[q], node.depth, corner);
            out[q] = out[q] + w * c.c0;
            out[kBatch + q] = out[kBatch + q] + w * c.c1;
            out[2 * kBatch + q] = out[2 * kBatch + q] + w * c.c2;
          }
        }
        break;
      }
      const float* in = child(0);
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        if (in != out) {
          for (std::uint32_t k = 0; k < count; ++k) std::memcpy(out + k * kBatch, in + k * kBatch, n * sizeof(float));
        }
        break;
      }
      // The kind a constant in each loop, so that the YCbCr matrix loop has no branch and vectorises.
      const auto inverse = [&](auto kind) __attribute__((always_inline)) {
        for (std::size_t q = 0; q < n; ++q) {
          const shared::BtfColor3 c =
              shared::BtfApplyTransform(kind, 1, shared::BtfMakeColor3(in[q], in[kBatch + q], in[2 * kBatch + q]));
          out[q] = c.c0;
          out[kBatch + q] = c.c1;
          out[2 * kBatch + q] = c.c2;
        }
      };
      if (node.transform == BTF_TRANSFORM_YCBCR) {
        inverse(std::integral_constant<unsigned, BTF_TRANSFORM_YCBCR>{});
      } else {
        inverse(node.transform);
      }
      break;
    }
  }
}

void BatchDecoder::Evaluate(std::size_t n, float* out, Scratch& s) const {
  if (n > kBatch) throw InternalError("BatchDecoder::Evaluate: more queries than a batch");
  for (std::uint32_t i = 0; i < visits_.size(); ++i) FindTokens(visits_[i], i, n, s);
  for (std::uint32_t i = static_cast<std::uint32_t>(visits_.size()); i-- > 0;) Combine(visits_[i], i, n, s);
  const float* root = s.values.data() + visits_[0].value;
  const std::uint32_t channels = model_.channels;
  for (std::size_t q = 0; q < n; ++q) {
    for (std::uint32_t k = 0; k < channels; ++k) out[q * channels + k] = root[k * kBatch + q];
  }
}

}  // namespace btf::eval
