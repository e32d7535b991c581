// The Compressor's memory budget (<Memory budget="..."/>, --memory-budget): what grows with the
// material is the cache of reconstructed rows (6.3.6.2; P4 rows alone are 160 KB each on the
// 81 x 81 grid, 9 GB at 256 x 256 texels of a material that does not repeat). Near the budget the
// caches stop growing, at it they are freed largest first (their rows are then reconstructed from
// the children when compared: slower, the same bytes); when nothing is left to free the run stops
// with an error naming the budget instead of being killed by the kernel.
#pragma once

#include <cstdint>

namespace btf::cli {
class Report;
}

namespace btf::compress {

class Pipeline;

// The default budget: three quarters of the machine's memory (MemTotal), 0 when unknown.
std::uint64_t DefaultMemoryBudget();

class MemoryBudget {
 public:
  // bytes: the budget, 0 = none; windowCacheBytes: the input texels' cache (named in the error).
  MemoryBudget(std::uint64_t bytes, std::uint64_t windowCacheBytes)
      : bytes_(bytes), windowCacheBytes_(windowCacheBytes) {}
  std::uint64_t Bytes() const { return bytes_; }
  // After each texel: compares the resident set with the budget and acts as above. Throws Error
  // when the budget is exceeded and no cache is left.
  void Check(Pipeline& pipeline);
  // The budget and where it came from (`configured`: the config or the option), in the log.
  void LogStart(bool configured) const;
  // After the search: frees every row cache (nothing later reads them, so the refinement and the
  // quality pass get their memory), logs the search's peak and what the budget did, and reports it.
  void SearchDone(Pipeline& pipeline, cli::Report* report) const;

 private:
  std::uint64_t bytes_, windowCacheBytes_;
  bool frozen_ = false;
  unsigned dropped_ = 0;
};

}  // namespace btf::compress
