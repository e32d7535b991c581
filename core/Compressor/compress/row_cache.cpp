#include "compress/row_cache.h"

#include <algorithm>

namespace btf::compress {
namespace {

constexpr std::uint64_t kChunkBytes = 4u << 20;  // P4 rows on the 81 x 81 grid: 25 a chunk

}  // namespace

void RowCache::Reset(std::uint64_t values) {
  Clear();
  values_ = std::max<std::uint64_t>(1, values);
  rowsPerChunk_ =
      static_cast<std::uint32_t>(std::clamp<std::uint64_t>(kChunkBytes / (values_ * sizeof(float)), 1, 1u << 20));
}

std::uint32_t RowCache::Room(std::uint32_t count, float*& at) {
  if (rows_ / rowsPerChunk_ >= chunks_.size()) {
    chunks_.push_back(std::make_unique_for_overwrite<float[]>(std::uint64_t{rowsPerChunk_} * values_));
  }
  at = chunks_[rows_ / rowsPerChunk_].get() + (rows_ % rowsPerChunk_) * values_;
  return std::min(count, rowsPerChunk_ - rows_ % rowsPerChunk_);
}

void RowCache::Clear() {
  chunks_.clear();
  chunks_.shrink_to_fit();
  rows_ = 0;
}

}  // namespace btf::compress
