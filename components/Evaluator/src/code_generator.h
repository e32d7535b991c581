// Dynamic code generation (thesis 6.4.1.1): every pipeline node contributes declarations, globals
// and functions (Evaluate_<NodeID>); the master template data/OpenCL/evaluator/evaluate_btf.cl
// places them and provides EvaluateBTF and the buffer and image kernels.
#pragma once

#include "model.h"

#include <string>
#include <vector>

namespace btf::eval {

// What one node contributes.
struct NodeCode {
  std::string declarations;    // prototypes, structures
  std::string globals;         // members of BtfGlobals (pointers to the node's codebook)
  std::string parameters;      // kernel parameters carrying those globals
  std::string initialization;  // copies the parameters into BtfGlobals
  std::string functions;       // Evaluate_<NodeID> and helpers
};

// How many queries one work-item evaluates at most (its private arrays grow with it).
constexpr std::uint32_t kMaxQueriesPerItem = 64;

struct GeneratedProgram {
  std::string source;
  std::uint32_t queriesPerItem = 1;  // queries each work-item evaluates, side by side
  // Nodes whose codebook is a kernel parameter, in parameter order (before the fixed ones).
  std::vector<std::uint32_t> bufferNodes;
  std::vector<std::string> functionNames;  // per node
};

// interpolation: BTF_INTERP_*; queriesPerItem: 1 to kMaxQueriesPerItem.
GeneratedProgram GenerateProgram(const Model& model, int interpolation, std::uint32_t queriesPerItem = 1);

}  // namespace btf::eval
