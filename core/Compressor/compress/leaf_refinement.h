// Least-squares refinement of the codebooks after the greedy pass (the Lloyd/LBG centroid step,
// tokens kept): the first-match codebook keeps the first block that created an entry and the
// scale of the moment it matched, but every decoded sample is a leaf value times the scales on its
// path, so given the tokens the leaf rows, then each level's scales, can be set to the values that
// minimise the squared error of everything that decodes through them.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/pipeline_layout.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::compress {

class HeldTexels;

// One material of the set: its root codebook (one token per texel) and its input.
struct RefinementInput {
  const mlvq::Codebook* root = nullptr;
  format::OnionBtfReader* reader = nullptr;
  HeldTexels* held = nullptr;  // the decoded texels in memory (texel_groups.h), or null: the file
};

struct RefinementStep {
  std::string what;            // "leaves" or "scales of <node id>"
  std::uint64_t refined = 0;   // rows (leaves) or scale words set
  std::uint64_t unused = 0;    // rows / scale words nothing decodes through (kept)
  double objectiveBefore = 0;  // the step's weighted squared error before it (leaves only)
};

struct RefinementResult {
  bool applied = false;  // false: the pipeline has modifiers (see RefineCodebooks)
  std::vector<RefinementStep> steps;
  // By node index: a codebook with columns replaces that node's (empty: unchanged); and the
  // refined root of each material (empty: unchanged).
  std::vector<mlvq::Codebook> books;
  std::vector<mlvq::Codebook> roots;
};

enum class RefineMode { kOff, kLeaves, kLeavesAndScales };

// `books`: the codebook of each node (indexed by node, as the pipeline's; null for nodes without
// one; the root's is ignored, the roots come with `inputs`). Steps: the leaf rows (FindOrSave),
// then with kLeavesAndScales the scaling coefficients of each scaled node's tokens, deepest node
// first; each step is one pass over the inputs and is the exact least-squares solution for its
// parameters with the others fixed, so the weighted error never grows. A leaf value v decodes to
// g v, g the product of the scales on its path in its plane; its target is the input of that plane
// (the forward transform of input / the gain above the transform). Weights: the squared gain above
// a linear transform (YCbCr, identity: the error in the input is then the leaf's error times that
// gain, up to the transform's fixed matrix); planes after LogLuv are not refined (log luminance:
// a mean over shadowed and lit samples is near none of them). Scales stay >= 0 (radiance). Rows and
// scales nothing decodes through (or only in LogLuv planes) keep their values. Modifiers (rotated or mirrored tokens)
// are not supported: the result then says applied = false and nothing changes.
RefinementResult RefineCodebooks(const mlvq::PipelineLayout& layout, const std::uint32_t (&counts)[mlvq::kDimensions],
                                 std::span<const RefinementInput> inputs, std::span<const mlvq::Codebook* const> books,
                                 RefineMode mode);

}  // namespace btf::compress
