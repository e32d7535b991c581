// Texel bookkeeping: states guard against compressing a texel twice; the orders are deterministic
// (a seeded mt19937_64 for random) so that runs are reproducible.
#include "compress/cells.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace btf::compress {

CellManager::CellManager(std::uint32_t width, std::uint32_t height)
    : width_(width),
      height_(height),
      states_(std::uint64_t{width} * height, State::kAvailable),
      available_(states_.size()) {}

void CellManager::Reserve(std::uint64_t texel) {
  if (states_.at(texel) != State::kAvailable) throw InternalError(fmt::format("texel {} reserved twice", texel));
  states_[texel] = State::kReserved;
  --available_;
}

void CellManager::MarkProcessed(std::uint64_t texel) {
  if (states_.at(texel) != State::kReserved) {
    throw InternalError(fmt::format("texel {} processed without a reservation (or twice)", texel));
  }
  states_[texel] = State::kProcessed;
  ++processed_;
}

double RadicalInverse(std::uint64_t index, std::uint32_t base) {
  double result = 0, scale = 1.0 / base;
  while (index > 0) {
    result += static_cast<double>(index % base) * scale;
    index /= base;
    scale /= base;
  }
  return result;
}

std::uint64_t StageTexels(const StageConfig& stage, std::uint64_t total) {
  switch (stage.amount) {
    case StageConfig::Amount::kCount:
      return stage.count;
    case StageConfig::Amount::kFraction:
      return static_cast<std::uint64_t>(std::ceil(stage.fraction * static_cast<double>(total) - 1e-9));
    case StageConfig::Amount::kRest:
      return total;
  }
  return 0;
}

std::vector<std::uint64_t> CellQueue::Fill(CellManager& cells, const StageConfig& stage) {
  const std::uint64_t want = std::min(StageTexels(stage, cells.Count()), cells.Available());
  std::vector<std::uint64_t> queue;
  queue.reserve(want);
  const auto take = [&](std::uint64_t texel) {
    if (queue.size() < want && cells.At(texel) == CellManager::State::kAvailable) {
      cells.Reserve(texel);
      queue.push_back(texel);
    }
  };
  switch (stage.order) {
    case TexelOrder::kSequential:
      for (std::uint64_t t = 0; t < cells.Count() && queue.size() < want; ++t) take(t);
      break;
    case TexelOrder::kRandom: {
      std::vector<std::uint64_t> all(cells.Count());
      std::iota(all.begin(), all.end(), 0);
      std::mt19937_64 random(stage.seed);
      std::shuffle(all.begin(), all.end(), random);
      for (std::uint64_t t : all) take(t);
      break;
    }
    case TexelOrder::kHalton: {
      // Equidistributed, so every cell is hit eventually; after 16 draws per cell without
      // finishing, the few texels left are taken in sequence (bounded time).
      const std::uint64_t limit = haltonIndex_ + 16 * cells.Count();
      while (queue.size() < want && haltonIndex_ < limit) {
        const auto x = static_cast<std::uint64_t>(RadicalInverse(haltonIndex_, 2) * cells.Width());
        const auto y = static_cast<std::uint64_t>(RadicalInverse(haltonIndex_, 3) * cells.Height());
        ++haltonIndex_;
        take(std::min<std::uint64_t>(y, cells.Height() - 1) * cells.Width() +
             std::min<std::uint64_t>(x, cells.Width() - 1));
      }
      for (std::uint64_t t = 0; t < cells.Count() && queue.size() < want; ++t) take(t);
      break;
    }
  }
  return queue;
}

}  // namespace btf::compress
