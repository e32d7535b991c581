#include "compress/memory_budget.h"

#include "btfcut/cli/report.h"
#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/util/memory.h"
#include "compress/pipeline.h"

#include <fmt/format.h>

#include <malloc.h>

namespace btf::compress {
namespace {

// Caches stop growing here: what else still grows (codebooks, the candidate index, later the
// refinement's sums) needs the rest.
constexpr double kFreezeFraction = 0.85;

std::string GiB(std::uint64_t bytes) { return fmt::format("{:.2f} GiB", static_cast<double>(bytes) / (1ull << 30)); }

}  // namespace

std::uint64_t DefaultMemoryBudget() { return util::PhysicalMemoryBytes() / 4 * 3; }

void MemoryBudget::LogStart(bool configured) const {
  log::Info("memory budget {} ({}); peak so far {}", bytes_ ? GiB(bytes_) : "none",
            configured ? "<Memory budget> / --memory-budget" : "three quarters of the machine's memory",
            GiB(util::PeakRssBytes()));
}

void MemoryBudget::SearchDone(Pipeline& pipeline, cli::Report* report) const {
  const std::uint64_t cacheBytes = pipeline.CacheBytes();
  pipeline.DropCaches();
  log::Info("memory: search done at {} peak; {} of row caches freed{}", GiB(util::PeakRssBytes()), GiB(cacheBytes),
            frozen_ ? fmt::format(" (the budget froze them, and freed {} during the search)", dropped_) : "");
  if (!report) return;
  report->Set("memory.budget_bytes", bytes_);
  report->Set("memory.search_peak_rss_bytes", util::PeakRssBytes());
  report->Set("memory.caches_frozen", frozen_);
  report->Set("memory.caches_freed_during_search", dropped_);
}

void MemoryBudget::Check(Pipeline& pipeline) {
  if (bytes_ == 0) return;
  const std::uint64_t resident = util::CurrentRssBytes();
  if (!frozen_ && static_cast<double>(resident) >= kFreezeFraction * static_cast<double>(bytes_)) {
    frozen_ = true;
    pipeline.FreezeCaches();
    log::Info(
        "memory: {} resident of the {} budget: the row caches ({}) stop growing; rows past them are "
        "reconstructed when compared",
        GiB(resident), GiB(bytes_), GiB(pipeline.CacheBytes()));
  }
  if (resident <= bytes_) return;
  // One cache a texel: freeing takes a moment to show in the resident set.
  const std::uint64_t before = pipeline.CacheBytes();
  const std::string node = pipeline.DropLargestCache();
  if (node.empty()) {
    throw Error(
        fmt::format("memory budget exceeded: {} resident, budget {} (<Memory budget> or --memory-budget), "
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
