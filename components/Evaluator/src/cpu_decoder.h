// The C++ decode path: chained indexing of one query over the unpacked codebooks with the same
// taps, operation order and transforms as the generated OpenCL code (reference and fallback).
#pragma once

#include "model.h"

#include <cstdint>
#include <vector>

namespace btf::eval {

class CpuDecoder {
 public:
  explicit CpuDecoder(const Model& model);
  // Floats of scratch one thread needs for Evaluate.
  std::size_t ScratchSize() const { return scratchSize_; }
  // out: the material's channels. interpolation: BTF_INTERP_*.
  void Evaluate(const Coords& c, int interpolation, float* out, float* scratch) const;

 private:
  struct NodeInfo {
    std::size_t scratch = 0;  // this node's own scratch floats start here
  };
  void Eval(std::uint32_t node, const std::uint32_t* token, const Coords& query, int interpolation, float* out,
            float* scratch) const;

  const Model& model_;
  std::vector<NodeInfo> info_;
  std::size_t scratchSize_ = 0;
};

}  // namespace btf::eval
