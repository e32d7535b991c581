// What this machine's memory allows an evaluation (issue 16.3, "first write down the limit"):
// dependent-load latency by working-set size (a random cycle of cache lines, as the codebook rows
// of random queries are), the same with several independent chains interleaved (the memory-level
// parallelism a batched evaluator can use), and streaming read bandwidth per thread count.
// docs/evaluator.md, "The limit", turns these into evaluations per second.
//   bench_memory_limits [--benchmark_filter=...] [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <numeric>
#include <random>
#include <vector>

namespace {

constexpr std::size_t kLineBytes = 64;

// One 64-byte line per node; next[] makes a single random cycle through all of them, so every
// step is a load whose address depends on the previous one (no prefetcher can follow).
struct alignas(kLineBytes) Line {
  std::uint32_t next;
  std::uint32_t pad[kLineBytes / sizeof(std::uint32_t) - 1];
};

constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// The lines in 2 MiB-aligned memory; with `hugePages`, madvise(MADV_HUGEPAGE) asks for transparent
// huge pages (Debian's default mode is "madvise"), so a random walk misses the TLB far less.
struct Lines {
  Line* lines = nullptr;
  std::size_t count = 0;
  Lines(std::size_t n, bool hugePages) : count(n) {
    const std::size_t bytes = (n * sizeof(Line) + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    lines = static_cast<Line*>(std::aligned_alloc(kHugePageBytes, bytes));
    if (lines == nullptr) throw std::bad_alloc();
    if (hugePages) madvise(lines, bytes, MADV_HUGEPAGE);
  }
  ~Lines() { std::free(lines); }
  Lines(const Lines&) = delete;
  Lines& operator=(const Lines&) = delete;
};

void MakeRandomCycle(Lines& l) {
  std::vector<std::uint32_t> order(l.count);
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937_64 rng(12345);
  std::shuffle(order.begin() + 1, order.end(), rng);
  for (std::size_t i = 0; i < l.count; ++i) l.lines[order[i]].next = order[(i + 1) % l.count];
}

// Args: working set in KiB, interleaved chains, huge pages (0/1). Counter s_per_step: wall time of
// one step of all chains together (one dependent level); lines_per_second: loads completed.
void DependentLoads(benchmark::State& state) {
  const std::size_t bytes = static_cast<std::size_t>(state.range(0)) * 1024;
  const int chains = static_cast<int>(state.range(1));
  Lines storage(std::max<std::size_t>(bytes / kLineBytes, 2), state.range(2) != 0);
  MakeRandomCycle(storage);
  const Line* lines = storage.lines;
  std::vector<std::uint32_t> at(static_cast<std::size_t>(chains));
  for (int c = 0; c < chains; ++c)
    at[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(c * 7919 % storage.count);
  constexpr int kSteps = 4096;
  for (auto _ : state) {
    for (int s = 0; s < kSteps; ++s) {
      for (int c = 0; c < chains; ++c) at[static_cast<std::size_t>(c)] = lines[at[static_cast<std::size_t>(c)]].next;
    }
    benchmark::DoNotOptimize(at.data());
  }
  const auto steps = static_cast<double>(state.iterations()) * kSteps;
  // Seconds per step (the console prints e.g. 95.2n for 95.2 ns).
  state.counters["s_per_step"] = benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["lines_per_second"] = benchmark::Counter(steps * chains, benchmark::Counter::kIsRate);
}
BENCHMARK(DependentLoads)
    ->ArgsProduct({{32, 512, 4096, 16384, 65536, 262144}, {1}, {0, 1}})
    ->ArgsProduct({{16384, 262144}, {4, 8, 16, 32}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// Streaming reads of a buffer far larger than the caches, per thread.
void StreamRead(benchmark::State& state) {
  static const std::vector<std::uint64_t> data(std::size_t{256} << 17, 1);  // 256 MiB shared by the threads
  const std::size_t share = data.size() / static_cast<std::size_t>(state.threads());
  const std::uint64_t* begin = data.data() + share * static_cast<std::size_t>(state.thread_index());
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < share; ++i) sum += begin[i];
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(share * sizeof(std::uint64_t)));
}
BENCHMARK(StreamRead)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
