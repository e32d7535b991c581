// The reconstructed rows of one node (6.3.6.2) in chunks that never move: growing copies nothing
// and allocates only what the rows use. One contiguous vector doubled its capacity as it grew, so
// at 256 x 256 texels of a material that does not repeat the P4 cache (5.3 GiB) was held twice for
// the copy, and the budget counted capacity the rows did not use yet.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace btf::compress {

class RowCache {
 public:
  // Rows of `values` floats; clears the cache.
  void Reset(std::uint64_t values);
  std::uint32_t Rows() const { return rows_; }
  std::uint64_t Values() const { return values_; }
  const float* Row(std::uint32_t row) const {
    return chunks_[row / rowsPerChunk_].get() + (row % rowsPerChunk_) * values_;
  }
  // Room for up to `count` new rows, contiguous (fewer where a chunk ends): how many, and where.
  // Commit(n) then makes the first n of them rows of the cache.
  std::uint32_t Room(std::uint32_t count, float*& at);
  void Commit(std::uint32_t count) { rows_ += count; }
  // The rows' bytes (a chunk's pages past its last row are not touched yet, so not resident).
  std::uint64_t Bytes() const { return std::uint64_t{rows_} * values_ * sizeof(float); }
  void Clear();

 private:
  std::uint64_t values_ = 0;
  std::uint32_t rowsPerChunk_ = 1;
  std::uint32_t rows_ = 0;
  std::vector<std::unique_ptr<float[]>> chunks_;
};

}  // namespace btf::compress
