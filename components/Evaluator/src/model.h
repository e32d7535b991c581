// A codeBTF made ready for evaluation: the file read and validated (format::ReadCodeBtf), the
// codebooks unpacked (format::UnpackCodebooks) or, for a factor-coded file, its decoder built
// (factor::FactorDecoder), plus the checks the Evaluator's own paths rely on.
#pragma once

#include "btfcut/factor/factor_decoder.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "evaluator/evaluator_common.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace btf::eval {

struct Model {
  std::string path;
  format::CodeBtf code;                // the chosen material's view (format::SelectMaterial) of the file
  std::vector<std::string> materials;  // names of every material of the file, in order
  std::uint32_t materialIndex = 0;     // the chosen one
  std::vector<mlvq::Codebook> books;   // by node; empty for nodes without a codebook
  std::vector<float> axes[4];          // thetaV, phiV, alpha, beta sample coordinates (float)
  std::uint32_t counts[4] = {};
  // 1 / step of an axis whose samples are uniform (closed-form taps), 0 otherwise (BtfAxisIndex).
  float inverseSteps[4] = {};
  std::uint32_t width = 0, height = 0, channels = 0;
  std::uint64_t codebookBytes = 0;
  std::vector<mlvq::NodeSteps> steps;  // by node (mlvq::ComputeNodeSteps)
  // A factor-coded file's decoder (code.factor set; books, steps and the pipeline then empty).
  std::shared_ptr<const factor::FactorDecoder> factor;
};

// Throws DataError/IoError (btf::) for anything a decoder cannot trust, UsageError for a material
// the file does not hold. The material: `materialName` when not empty, else `materialIndex`.
Model LoadModel(const std::string& path, const std::string& materialName = "", std::uint32_t materialIndex = 0);

// The taps of one query, computed the same way by the C++ paths and the generated code.
using Coords = mlvq::QueryTaps;

// wrap: BTF_WRAP_*; interpolation: BTF_INTERP_*. Alpha and beta come from common/onion_slices.h.
Coords MakeCoords(const Model& m, float x, float y, float viewAzimuth, float viewElevation, float alpha, float beta,
                  int interpolation, int wrap);

// The taps a node with the rotating or mirroring modifier, and its subtree, read (mlvq::MapTaps).
inline Coords MapCoords(const Model& m, const Coords& query, const mlvq::NodeLayout& node, const std::uint32_t* token) {
  return mlvq::MapTaps(m.counts, query, node, token);
}

}  // namespace btf::eval
