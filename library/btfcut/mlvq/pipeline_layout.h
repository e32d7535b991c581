// The decode-side description of an MLVQ pipeline (thesis 6.3.3.6, 6.4.1): node types, ids,
// connections, regions, token and codebook-entry layouts. Shared by the Compressor and Evaluator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace btf::mlvq {

// Stored as u8 in codeBTF files: never renumber.
enum class NodeType : std::uint8_t {
  kMaterials = 0,      // root: one token per texel (6.3.5.5)
  kFindOrPass = 1,     // search, else pass the whole block to the child (6.3.5.1)
  kFindOrSave = 2,     // terminal: search, else store the raw block (6.3.5.2)
  kFindOrSplit = 3,    // search, else split the block along the next dimension (6.3.5.3)
  kLookup = 4,         // stores every child token, returns its index (6.3.5.4)
  kSplitChannels = 5,  // routes channel groups to different children (6.3.5.6)
  kTransform = 6,      // colour transform of the block (6.3.5.7)
};
const char* ToString(NodeType type);
bool HasCodebook(NodeType type);

// The four angular dimensions in split order (6.3.3.1); depth d means d of them were split off.
inline constexpr std::uint32_t kDimensions = 4;
const char* DimensionName(std::uint32_t dimension);  // "viewAzimuth" (thetaV), ...

// What one 32-bit word of a token or codebook entry holds. Stored as u8: never renumber.
enum class FieldKind : std::uint8_t {
  kIndex = 0,     // a row of node `node`'s codebook
  kScale = 1,     // a scaling coefficient (f32) produced by node `node`
  kValue = 2,     // a raw data value (f32) of plane channel `node` (FindOrSave entries)
  kRotation = 3,  // view-azimuth steps of node `node`'s rotating modifier (integer 0..n-1)
  kMirror = 4,    // node `node`'s mirroring modifier (integer 0 or 1)
};
inline constexpr std::uint8_t kLastFieldKind = 4;
// Integers are packed as minimum-bits integers, the other kinds are floats (quantized).
inline bool IsIntegerField(FieldKind kind) {
  return kind == FieldKind::kIndex || kind == FieldKind::kRotation || kind == FieldKind::kMirror;
}

struct Field {
  FieldKind kind = FieldKind::kIndex;
  std::uint32_t node = 0;  // see FieldKind
  bool operator==(const Field&) const = default;
};

struct NodeLayout {
  NodeType type = NodeType::kLookup;
  std::string id;                       // from the config; "Materials" for the root
  std::vector<std::uint32_t> children;  // node indices; SplitChannels: one per output, in order
  std::uint32_t depth = 0;              // angular dimensions split before this node's block
  std::uint32_t plane = 0;              // data plane the node reads (0 = input; Transforms add)
  std::uint32_t planeChannels = 0;      // channels of that plane
  std::uint32_t channelFirst = 0;       // the node's channel range within the plane
  std::uint32_t channelCount = 0;
  std::uint32_t transform = 0;         // Transform: BTF_TRANSFORM_* of common/color_transforms.h
  std::uint32_t outputPlane = 0;       // Transform: the plane its child reads
  std::uint32_t outputChannels = 0;    // Transform: channels of that plane
  std::vector<std::uint32_t> outputs;  // SplitChannels: channels of each child, in order
  bool scaling = false;                // the token carries a scaling coefficient
  bool rotate = false;                 // ... a view-azimuth rotation (blocks at depth 0)
  bool mirror = false;                 // ... a mirror flag (blocks that still contain alpha)
  std::vector<Field> token;            // what the node returns to its parent
  std::vector<Field> entry;            // one codebook row (empty: no codebook)
  bool operator==(const NodeLayout&) const = default;

  // FindOrSplit splits dimension `depth`; every other node keeps its parent's depth.
  bool Splits() const { return type == NodeType::kFindOrSplit; }
  // Token words of the modifiers: [index, scale?, rotation?, mirror?].
  bool HasSymmetry() const { return rotate || mirror; }
  std::size_t RotationWord() const { return scaling ? 2 : 1; }
  std::size_t MirrorWord() const { return RotationWord() + (rotate ? 1 : 0); }
};

struct PipelineLayout {
  std::vector<NodeLayout> nodes;  // nodes[0] is the Materials root
  std::uint32_t planes = 1;       // data planes (1 + number of Transform nodes)
  bool operator==(const PipelineLayout&) const = default;
};

// Samples of a block at `depth` for dimension sizes `counts` (thetaV, phiV, alpha, beta).
std::uint64_t BlockSamples(const std::uint32_t (&counts)[kDimensions], std::uint32_t depth);

// Called with the index of the first node breaking a rule and a sentence; must throw.
using LayoutErrorHandler = void (*)(void* user, std::uint32_t node, const std::string& message);

// Derives everything below the given type, id, children, transform, outputChannels, outputs and
// scaling of each node: depth, planes, channel ranges, token and entry layouts. Rules: a tree
// rooted at node 0 (the only Materials node), each node reached exactly once, FindOrSave without
// children, SplitChannels with one child per output and outputs summing to its channels, other
// nodes with exactly one child, at most 4 splits, colour transforms on exactly 3 channels,
// modifiers (scaling, rotation, mirror) only on FindOr* nodes, rotation only at depth 0 (the block
// holds the view azimuth), mirror only at depth <= 2 (the block holds alpha).
void ResolvePipelineLayout(PipelineLayout& layout, const std::uint32_t (&counts)[kDimensions],
                           std::uint32_t inputChannels, LayoutErrorHandler onError, void* user);

// Throws DataError (file `path`) unless the stored layout is exactly what ResolvePipelineLayout
// derives from its own structural fields (a reader's check of untrusted input).
void ValidatePipelineLayout(const std::string& path, const PipelineLayout& layout,
                            const std::uint32_t (&counts)[kDimensions], std::uint32_t inputChannels);

}  // namespace btf::mlvq
