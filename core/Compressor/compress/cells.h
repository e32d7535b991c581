// The cell manager and cell queue (6.3.4.3-4): which texels are available, reserved for the
// current stage or processed, and the order a stage visits them in (sequential, random, Halton).
#pragma once

#include "compress/compressor_config.h"

#include <cstdint>
#include <vector>

namespace btf::compress {

class CellManager {
 public:
  enum class State : std::uint8_t { kAvailable, kReserved, kProcessed };
  CellManager(std::uint32_t width, std::uint32_t height);
  std::uint32_t Width() const { return width_; }
  std::uint32_t Height() const { return height_; }
  std::uint64_t Count() const { return states_.size(); }
  std::uint64_t Available() const { return available_; }
  State At(std::uint64_t texel) const { return states_.at(texel); }
  void Reserve(std::uint64_t texel);        // InternalError unless available
  void MarkProcessed(std::uint64_t texel);  // InternalError unless reserved: never twice
  std::uint64_t Processed() const { return processed_; }

 private:
  std::uint32_t width_, height_;
  std::vector<State> states_;
  std::uint64_t available_ = 0;
  std::uint64_t processed_ = 0;
};

// Texels for one stage, as many as the stage asks for (clamped to what is still available:
// "rest" takes all of them), in the stage's order. The Halton sequence (bases 2, 3) continues
// across stages, so later stages fill the gaps of earlier ones.
class CellQueue {
 public:
  std::vector<std::uint64_t> Fill(CellManager& cells, const StageConfig& stage);
  std::uint64_t HaltonIndex() const { return haltonIndex_; }

 private:
  std::uint64_t haltonIndex_ = 1;  // index 0 is the point (0, 0)
};

// The radical inverse of `index` in `base` (the Halton sequence's coordinates).
double RadicalInverse(std::uint64_t index, std::uint32_t base);
// Texels a stage asks for out of `total`: a count, ceil(fraction * total), or all.
std::uint64_t StageTexels(const StageConfig& stage, std::uint64_t total);

}  // namespace btf::compress
