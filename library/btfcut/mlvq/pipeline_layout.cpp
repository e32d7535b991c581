// Derivation and validation of pipeline layouts: one set of structural rules for the Compressor
// (errors at the config's file:line) and for readers of untrusted codeBTF files (DataError).
#include "btfcut/mlvq/pipeline_layout.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"

#include <fmt/format.h>

namespace btf::mlvq {

const char* ToString(NodeType type) {
  switch (type) {
    case NodeType::kMaterials:
      return "Materials";
    case NodeType::kFindOrPass:
      return "FindOrPass";
    case NodeType::kFindOrSave:
      return "FindOrSave";
    case NodeType::kFindOrSplit:
      return "FindOrSplit";
    case NodeType::kLookup:
      return "Lookup";
    case NodeType::kSplitChannels:
      return "SplitChannels";
    case NodeType::kTransform:
      return "Transform";
  }
  return "?";
}

bool HasCodebook(NodeType type) { return type != NodeType::kSplitChannels && type != NodeType::kTransform; }

const char* DimensionName(std::uint32_t dimension) {
  static const char* const kNames[kDimensions] = {"viewAzimuth", "viewElevation", "alpha", "beta"};
  return dimension < kDimensions ? kNames[dimension] : "none";
}

std::uint64_t BlockSamples(const std::uint32_t (&counts)[kDimensions], std::uint32_t depth) {
  std::uint64_t samples = 1;
  for (std::uint32_t d = depth; d < kDimensions; ++d) samples *= counts[d];
  return samples;
}

namespace {

bool IsCompareNode(NodeType type) {
  return type == NodeType::kFindOrPass || type == NodeType::kFindOrSave || type == NodeType::kFindOrSplit;
}

struct Resolver {
  PipelineLayout& layout;
  const std::uint32_t (&counts)[kDimensions];
  LayoutErrorHandler onError;
  void* user;
  std::vector<bool> seen;
  std::uint32_t planes = 1;

  [[noreturn]] void Fail(std::uint32_t node, const std::string& message) {
    onError(user, node, message);
    throw InternalError("layout error handler returned");
  }

  // Assigns the region of `index` (given by its parent) and recurses; tokens are built on return.
  void Visit(std::uint32_t index, std::uint32_t depth, std::uint32_t plane, std::uint32_t planeChannels,
             std::uint32_t first, std::uint32_t count) {
    if (index >= layout.nodes.size()) Fail(index, "child index out of range");
    if (seen[index]) Fail(index, "is reached twice: the pipeline must be a tree (a cycle or a shared child)");
    seen[index] = true;
    NodeLayout& node = layout.nodes[index];
    if (index != 0 && node.type == NodeType::kMaterials)
      Fail(index, "Materials is the automatic root and cannot be used inside the pipeline");
    if (depth > kDimensions) Fail(index, "is below more than 4 splits");
    if (node.scaling && !IsCompareNode(node.type))
      Fail(index, fmt::format("a {} node carries no scaling coefficient", ToString(node.type)));
    if (node.HasSymmetry() && !IsCompareNode(node.type)) {
      Fail(index, fmt::format("a {} node has no codebook search to rotate or mirror", ToString(node.type)));
    }
    if (node.rotate && depth != 0) {
      Fail(index,
           fmt::format("rotate needs the view azimuth in the node's block, but the node is below the viewAzimuth "
                       "split (depth {}; only nodes above the first FindOrSplit can rotate)",
                       depth));
    }
    if (node.mirror && depth > 2) {
      Fail(index,
           "mirror needs alpha in the node's block, but the node is below the alpha split (its blocks are beta rows)");
    }
    node.depth = depth;
    node.plane = plane;
    node.planeChannels = planeChannels;
    node.channelFirst = first;
    node.channelCount = count;
    node.token.clear();
    node.entry.clear();

    const auto requireChildren = [&](std::size_t n) {
      if (node.children.size() != n) {
        Fail(index, fmt::format("a {} node needs {} child node{}, it has {}", ToString(node.type), n, n == 1 ? "" : "s",
                                node.children.size()));
      }
    };
    const auto ownToken = [&] {
      node.token.push_back({FieldKind::kIndex, index});
      if (node.scaling) node.token.push_back({FieldKind::kScale, index});
      if (node.rotate) node.token.push_back({FieldKind::kRotation, index});
      if (node.mirror) node.token.push_back({FieldKind::kMirror, index});
    };

    switch (node.type) {
      case NodeType::kMaterials:
      case NodeType::kLookup:
      case NodeType::kFindOrPass: {
        requireChildren(1);
        Visit(node.children[0], depth, plane, planeChannels, first, count);
        node.entry = layout.nodes[node.children[0]].token;
        if (node.type != NodeType::kMaterials) ownToken();
        break;
      }
      case NodeType::kFindOrSplit: {
        requireChildren(1);
        if (depth >= kDimensions) Fail(index, "FindOrSplit has no dimension left to split (all 4 are split above it)");
        Visit(node.children[0], depth + 1, plane, planeChannels, first, count);
        const auto& childToken = layout.nodes[node.children[0]].token;
        for (std::uint32_t i = 0; i < counts[depth]; ++i)
          node.entry.insert(node.entry.end(), childToken.begin(), childToken.end());
        ownToken();
        break;
      }
      case NodeType::kFindOrSave: {
        requireChildren(0);
        const std::uint64_t samples = BlockSamples(counts, depth);
        if (samples * count > (1u << 24)) Fail(index, "FindOrSave blocks of more than 2^24 values are not supported");
        for (std::uint64_t s = 0; s < samples; ++s) {
          for (std::uint32_t c = 0; c < count; ++c) node.entry.push_back({FieldKind::kValue, first + c});
        }
        ownToken();
        break;
      }
      case NodeType::kSplitChannels: {
        if (node.outputs.empty()) Fail(index, "SplitChannels needs at least one output");
        requireChildren(node.outputs.size());
        std::uint32_t sum = 0;
        for (std::uint32_t n : node.outputs) {
          if (n == 0) Fail(index, "a SplitChannels output must have at least one channel");
          sum += n;
        }
        if (sum != count)
          Fail(index, fmt::format("SplitChannels outputs cover {} channels, its input has {}", sum, count));
        std::uint32_t at = first;
        for (std::size_t k = 0; k < node.children.size(); ++k) {
          Visit(node.children[k], depth, plane, planeChannels, at, node.outputs[k]);
          at += node.outputs[k];
          const auto& t = layout.nodes[node.children[k]].token;
          node.token.insert(node.token.end(), t.begin(), t.end());
        }
        break;
      }
      case NodeType::kTransform: {
        requireChildren(1);
        if (node.transform > BTF_TRANSFORM_LOGLUV) Fail(index, fmt::format("unknown transform {}", node.transform));
        if (node.transform != BTF_TRANSFORM_IDENTITY && count != 3) {
          Fail(index, fmt::format("the colour transform needs exactly 3 channels, its input has {}", count));
        }
        node.outputChannels = count;
        node.outputPlane = planes++;
        Visit(node.children[0], depth, node.outputPlane, count, 0, count);
        node.token = layout.nodes[node.children[0]].token;
        break;
      }
    }
  }
};

}  // namespace

void ResolvePipelineLayout(PipelineLayout& layout, const std::uint32_t (&counts)[kDimensions],
                           std::uint32_t inputChannels, LayoutErrorHandler onError, void* user) {
  Resolver resolver{layout, counts, onError, user, std::vector<bool>(layout.nodes.size(), false)};
  if (layout.nodes.empty() || layout.nodes[0].type != NodeType::kMaterials)
    resolver.Fail(0, "node 0 must be the Materials root");
  resolver.Visit(0, 0, 0, inputChannels, 0, inputChannels);
  for (std::uint32_t i = 0; i < layout.nodes.size(); ++i) {
    if (!resolver.seen[i]) resolver.Fail(i, "is not reachable from the root (not connected to the pipeline)");
  }
  layout.planes = resolver.planes;
}

void ValidatePipelineLayout(const std::string& path, const PipelineLayout& layout,
                            const std::uint32_t (&counts)[kDimensions], std::uint32_t inputChannels) {
  struct Context {
    const std::string* path;
    const PipelineLayout* layout;
  } context{&path, &layout};
  PipelineLayout derived = layout;
  ResolvePipelineLayout(
      derived, counts, inputChannels,
      [](void* user, std::uint32_t node, const std::string& message) {
        const auto* c = static_cast<Context*>(user);
        const std::string id = node < c->layout->nodes.size() ? c->layout->nodes[node].id : "?";
        throw DataError(*c->path, fmt::format("pipeline node {} '{}'", node, id), message);
      },
      &context);
  if (!(derived == layout)) {
    for (std::size_t i = 0; i < layout.nodes.size(); ++i) {
      if (!(derived.nodes[i] == layout.nodes[i])) {
        throw DataError(path, fmt::format("pipeline node {} '{}'", i, layout.nodes[i].id),
                        "its stored region, token or entry layout contradicts the pipeline structure");
      }
    }
    throw DataError(path, "pipeline planes", "contradict the pipeline structure");
  }
}

}  // namespace btf::mlvq
