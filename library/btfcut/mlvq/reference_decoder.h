// The decode reference (thesis 3.7, 6.4.1.3; issue 16.2): what a codeBTF's tokens and codebooks
// mean, written once in C++. Two operations walk the same tree with the same token reads
// (TokenRow, TokenScale, TokenSymmetry), the same leaf layout and the same inverse transforms:
//  - TexelDecoder: a texel's whole block at every grid sample (the Compressor's quality pass,
//    btfinfo --texel, btfexport, the ground truth of the tests);
//  - PointDecoder: one query at interpolated taps (the Evaluator's reference path, against which
//    its batched C++ path and its generated OpenCL are tested).
// At the nearest taps of a grid sample PointDecoder gives TexelDecoder's value for it
// (tests/library/mlvq/reference_decoder_test.cpp, every sample of every texel): the two cannot drift.
// What is not here on purpose: the fast paths (components/Evaluator's BatchDecoder, the generated
// OpenCL, the Compressor's cached reconstruction in compress/nodes/) are tested against this.
#pragma once

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/pipeline_layout.h"
#include "common/color_transforms.h"
#include "evaluator/evaluator_common.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::mlvq {

// The codebook row a token selects, and its scaling coefficient (1 without the scaling modifier).
inline std::uint32_t TokenRow(const std::uint32_t* token) { return token[0]; }
inline float TokenScale(const NodeLayout& node, const std::uint32_t* token) {
  return node.scaling ? WordToFloat(token[1]) : 1.0f;
}

// A Transform node's way back up for one sample: `in` holds the child plane's outputChannels
// values, the node's channels of `out` (from channelFirst) receive the inverse transform.
void InverseTransformSample(const NodeLayout& node, const float* in, float* out);

// A Transform whose inverse is not affine (LogLuv: luminance is stored as its logarithm). Below it
// a query's interpolation must not happen in the stored space: thesis 6.4.3 lerps every node's
// values in that node's own space, which for LogLuv blends log-luminance, i.e. takes the geometric
// mean of neighbouring samples, and renders HDR materials dark where neighbouring directions differ
// (measured on slate_hdr: 4D renders 45 % darker on average than the onionBTF they came from,
// nearest ones 7 %). So the point decoder evaluates such a node's subtree at each corner of the
// dimensions below it (nearest taps there), inverts each corner, and blends in linear RGB with the
// corners' weights, as the onionBTF's own sampler does. Affine transforms (YCbCr) commute with the
// blend and keep the one interpolated evaluation.
inline bool BlendsAfterInverse(const NodeLayout& node) {
  return node.type == NodeType::kTransform && node.transform == BTF_TRANSFORM_LOGLUV;
}

// What a node's row is indexed with: the token words of its (first) child (a split's stride
// between taps) and, per dimension, the samples one step of it spans in the node's block.
struct NodeSteps {
  std::uint32_t childWidth = 0;
  std::array<std::uint64_t, kDimensions> strides{};
};
std::vector<NodeSteps> ComputeNodeSteps(const PipelineLayout& layout, const std::uint32_t (&counts)[kDimensions]);

// The taps of one query: texel x and y, and each angular dimension in layout order.
struct QueryTaps {
  shared::BtfTaps x, y;
  shared::BtfTaps d[kDimensions];
};

// Corner `corner` of the dimensions from `depth` on (bit j: dimension depth + j at its upper tap):
// those taps collapsed onto it (i0 = i1, weight 0), the others as they are; and its weight, 1 times
// each dimension's factor in dimension order (the order of a leaf's corner weights).
QueryTaps CornerTaps(const QueryTaps& taps, std::uint32_t depth, std::uint32_t corner);
float CornerWeight(const QueryTaps& taps, std::uint32_t depth, std::uint32_t corner);

// The taps a node with the rotating or mirroring modifier, and its subtree, read its stored block
// at (token: the node's own token; common/azimuth_symmetry.h).
QueryTaps MapTaps(const std::uint32_t (&counts)[kDimensions], const QueryTaps& query, const NodeLayout& node,
                  const std::uint32_t* token);

// Whole texels by chained indexing over unpacked codebooks.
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

// One query at a time, interpolating inside the tree: a split lerps its two taps' children, a leaf
// sums its corners, each node scales and inverse-transforms what its subtree gave. Thread-safe
// (the caller brings the scratch).
class PointDecoder {
 public:
  // books: by node (format::UnpackCodebooks), kept by reference; width: the material's texels per row.
  PointDecoder(const PipelineLayout& layout, std::span<const Codebook> books,
               const std::uint32_t (&counts)[kDimensions], std::uint32_t width);
  // Floats of scratch one thread needs for Evaluate.
  std::size_t ScratchSize() const { return scratchSize_; }
  // out: the root plane's channels. interpolation: BTF_INTERP_*.
  void Evaluate(const QueryTaps& taps, int interpolation, float* out, float* scratch) const;

 private:
  void Eval(std::uint32_t node, const std::uint32_t* token, const QueryTaps& query, int interpolation, float* out,
            float* scratch) const;

  const PipelineLayout& layout_;
  std::span<const Codebook> books_;
  std::uint32_t counts_[kDimensions] = {};
  std::uint32_t width_ = 0;
  std::vector<NodeSteps> steps_;        // by node
  std::vector<std::size_t> scratchAt_;  // by node: where its own scratch floats start
  std::size_t scratchSize_ = 0;
};

}  // namespace btf::mlvq
