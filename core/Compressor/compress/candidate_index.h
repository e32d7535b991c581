// Sub-linear candidate search for the block SSIM units: each codebook row as a short descriptor
// whose squared distance approximates 1 - SSIM near a match, in a FLANN k-means tree, so that the
// exact SSIM runs on the k nearest rows only instead of every row (docs/compressor.md, "Index").
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace flann {
template <typename T>
struct L2;
template <typename Distance>
class Index;
}  // namespace flann

namespace btf::compress {

struct CandidateIndexConfig {
  bool enabled = false;
  std::uint32_t candidates = 16;  // rows handed to the exact comparison per task
  std::uint32_t dimensions = 32;  // random projection of the structure part
  std::uint32_t checks = 128;     // leaves FLANN visits per query (accuracy vs time)
};

class CandidateIndex {
 public:
  // Blocks of `samples` x `channels` values (channel fastest). `scaling`: blocks are compared up
  // to a scale factor, so descriptors are taken of the block divided by its mean. c1, c2: the
  // SSIM constants of the compare unit. `seed` makes every rebuild reproducible (stateBTF).
  // `squareRoot`: rows and queries are the stored linear values, described by their signed square
  // roots (the compare unit's kSquareRoot domain).
  CandidateIndex(std::uint64_t samples, std::uint32_t channels, bool scaling, double c1, double c2,
                 const CandidateIndexConfig& config, std::uint64_t seed, bool squareRoot = false);
  ~CandidateIndex();
  CandidateIndex(const CandidateIndex&) = delete;
  CandidateIndex& operator=(const CandidateIndex&) = delete;

  std::uint32_t Rows() const { return rows_; }
  const CandidateIndexConfig& Config() const { return config_; }
  // Appends `count` blocks as the next rows. The index after n rows depends only on the rows, not
  // on how they were grouped into calls: a resumed run rebuilds exactly the same index.
  void Add(std::span<const float> blocks, std::uint32_t count);
  // The min(k, Rows()) rows nearest to `block`, nearest first, into `rows` (replaced).
  void Nearest(std::span<const float> block, std::uint32_t k, std::vector<std::uint32_t>& rows);
  // The descriptor (Dimensions() values) of one block; public for the tests.
  void Describe(const float* block, float* descriptor) const;
  std::uint32_t Dimensions() const { return dimensions_; }

 private:
  using FlannIndex = flann::Index<flann::L2<float>>;
  float* NewRow();
  std::uint64_t samples_;
  std::uint32_t channels_;
  bool scaling_;
  double c1_, c2_;
  bool squareRoot_;
  CandidateIndexConfig config_;
  std::uint64_t seed_;
  std::uint32_t dimensions_;
  std::vector<float> projection_;  // (samples x channels) x config_.dimensions, element-major, N(0, 1/D)
  // FLANN keeps pointers to the rows it indexes: descriptors live in chunks that never move.
  std::vector<std::unique_ptr<float[]>> chunks_;
  std::uint32_t rows_ = 0;
  std::unique_ptr<FlannIndex> index_;
  std::vector<float> query_;
  std::vector<std::size_t> found_;
  std::vector<float> distances_;
};

}  // namespace btf::compress
