// The three data-parallel primitives of the Compressor (thesis 4.1): the N x M similar-entry
// search, reconstruction gathers and colour transforms. CpuBackend is the C++ reference of the
// OpenCL kernels in data/OpenCL/compressor/ and the fallback when OpenCL is unavailable.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace btf::opencl {
class Context;
}

namespace btf::compress {

// The two readings of "SSIM of a block" (docs/compressor.md): per angular sample over the
// spatial window (the thesis' window manager, 6.3.4.2), or over the block's own samples.
enum class CompareMode : std::uint32_t { kWindow = 0, kBlock = 1 };

// N input blocks against M candidates, E = samples x channels values each (channel fastest).
struct CompareInput {
  std::span<const float> stats;       // N x E x 4: mu_x, sigma_x^2, a, b (common/mlvq_ssim.h)
  std::span<const float> centre;      // N x E: X_c - mu_x
  std::span<const float> inputMean;   // N: block mean of the centre texel (scaling)
  std::span<const float> cutoff;      // N: early termination bound (-2: never)
  std::span<const float> candidates;  // M x E
  std::uint32_t tasks = 0, candidateCount = 0, elements = 0;
  float centreWeight = 1, c1 = 0, c2 = 0;
  bool scaling = false;
  // Last, so that aggregate initialisations of the window mode keep compiling.
  CompareMode mode = CompareMode::kWindow;
  // kBlock only: N x channels x 2 (mu_x, sigma_x^2 over the block's samples); `centre` then holds
  // x - mu_x of the block itself and `stats` is unused.
  std::span<const float> blockStats;
  std::uint32_t channels = 1;
  // Optional N x M: pairs with a non-zero entry are not compared (candidate pruning); their
  // similarity is written as -2 and the compare unit puts its bound there.
  std::span<const std::uint8_t> skip;
  // Optional, instead of `candidates`: candidate m's E values start at candidateRows[m] (rows of
  // the Compressor's cache, compared where they are instead of copied together first).
  std::span<const float* const> candidateRows;
  const float* Candidate(std::uint32_t m) const {
    return candidateRows.empty() ? candidates.data() + std::uint64_t{m} * elements : candidateRows[m];
  }
};

// Job j: target[targetOffset[j] + s * targetStride + c] = factor[j] * source[sourceOffset[j] + t * channels + c]
// with t = s, or t = sampleMap[variant[j] * samples + s] when `variant` is given (the rotating
// and mirroring modifiers, compress/modifiers.h).
struct GatherInput {
  std::span<const float> source;
  std::span<const std::uint32_t> sourceOffset;
  std::span<const float> factor;
  std::span<const std::uint32_t> targetOffset;
  std::uint32_t samples = 0, channels = 0, targetStride = 0;
  std::span<const std::uint32_t> sampleMap;  // variants x samples
  std::span<const std::uint32_t> variant;    // per job; empty: no map
};

// Pixel p: target[p * targetStride + targetFirst + 0..2] = T(source[p * sourceStride + sourceFirst + 0..2]).
struct TransformInput {
  std::span<const float> source;
  std::uint64_t count = 0;
  std::uint32_t sourceStride = 0, sourceFirst = 0, targetStride = 0, targetFirst = 0;
  std::uint32_t kind = 0;  // BTF_TRANSFORM_*
  bool inverse = false;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string Name() const = 0;
  // similarity, scale: N x M.
  virtual void Compare(const CompareInput& in, std::span<float> similarity, std::span<float> scale) = 0;
  virtual void Gather(const GatherInput& in, std::span<float> target) = 0;
  virtual void Transform(const TransformInput& in, std::span<float> target) = 0;
};

class CpuBackend final : public Backend {
 public:
  std::string Name() const override { return "cpu"; }
  void Compare(const CompareInput& in, std::span<float> similarity, std::span<float> scale) override;
  void Gather(const GatherInput& in, std::span<float> target) override;
  void Transform(const TransformInput& in, std::span<float> target) override;
};

// Runs calls of at least `minWork` work units (N x M x E for Compare, values otherwise) as
// OpenCL kernels on `context`, smaller ones on the CPU reference (launches cost more than they
// save). The program is built once (data/OpenCL/compressor/compressor.cl).
std::unique_ptr<Backend> MakeOpenCLBackend(const opencl::Context& context, std::uint64_t minWork);

}  // namespace btf::compress
