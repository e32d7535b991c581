#include "compress/memory_budget.h"

#include "compress/pipeline.h"
#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/util/memory.h"

#include <fmt/format.h>

#include <malloc.h>

#include <cstdio>

namespace btf::compress {
namespace {

// Caches stop growing here: what else still grows (codebooks, the candidate index, later the
// refinement's sums) needs the rest.
constexpr double kFreezeFraction = 0.85;

std::string GiB(std::uint64_t bytes) { return fmt::format("{:.2f} GiB", static_cast<double>(bytes) / (1ull << 30)); }

}  // namespace

std::uint64_t DefaultMemoryBudget() {
  std::FILE* file = std::fopen("/proc/meminfo", "r");
  if (!file) return 0;
  unsigned long long kb = 0;
  char line[256];
  while (std::fgets(line, sizeof line, file)) {
    if (std::sscanf(line, "MemTotal: %llu kB", &kb) == 1) break;
  }
  std::fclose(file);
  return kb * 1024 / 4 * 3;
}

void MemoryBudget::Check(Pipeline& pipeline) {
  if (bytes_ == 0) return;
  const std::uint64_t resident = util::CurrentRssBytes();
  if (!frozen_ && static_cast<double>(resident) >= kFreezeFraction * static_cast<double>(bytes_)) {
    frozen_ = true;
    pipeline.FreezeCaches();
    log::Info("memory: {} resident of the {} budget: the row caches ({}) stop growing; rows past them are "
              "reconstructed when compared",
              GiB(resident), GiB(bytes_), GiB(pipeline.CacheBytes()));
  }
  if (resident <= bytes_) return;
  // One cache a texel: freeing takes a moment to show in the resident set.
  const std::uint64_t before = pipeline.CacheBytes();
  const std::string node = pipeline.DropLargestCache();
  if (node.empty()) {
    throw Error(fmt::format("memory budget exceeded: {} resident, budget {} (<Memory budget> or --memory-budget), "
                            "with every row cache freed already; besides the codebooks the run holds the input "
                            "texels' cache of up to {} (<WindowManager><Cache size>). Give a larger budget, or fewer "
                            "texels per run (compressor --shard i/N, docs/scale-out.md)",
                            GiB(resident), GiB(bytes_), GiB(windowCacheBytes_)));
  }
  ++dropped_;
  malloc_trim(0);  // large freed blocks may stay with the allocator otherwise
  log::Info("memory: over the {} budget: freed the row cache of {} ({}); {} resident now", GiB(bytes_), node,
            GiB(before - pipeline.CacheBytes()), GiB(util::CurrentRssBytes()));
}

}  // namespace btf::compress
