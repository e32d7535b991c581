// Random-access decode rates of a pcaBTF: (texel, sample) lookups and continuous queries (nearest,
// 4D, 6D) on the C++ path and on OpenCL, medians of repetitions, the Evaluator bench's conventions.
#pragma once

#include "pca/pca_decoder.h"

#include "btfcut/opencl/context.h"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace btf::pca {

struct BenchOptions {
  std::uint64_t queries = 1u << 18;  // per timed run
  unsigned repeats = 5;              // timed runs per case; the median counts
  unsigned cpuThreads = 0;           // C++ path threads; 0: hardware concurrency (as the Evaluator)
  bool cpp = true;                   // time the C++ path (the OpenCL one runs when a context is given)
};

// `context` null: no OpenCL figures. Returns {"cpp"|"opencl": {"samples"|"nearest"|"4d"|"6d":
// {evaluations_per_second (median wall, transfers included), best_..., evaluations_per_cpu_second,
// kernel_evaluations_per_second (OpenCL), queries, repeats}}}.
nlohmann::json RunBench(const PcaDecoder& decoder, const opencl::Context* context, const BenchOptions& options);

// The bench's fixed-seed query sets (also the tests'): queries uniform over texture space and the
// hemisphere of view and light directions; lookups uniform over texels and samples.
std::vector<float> RandomQueries(std::size_t count, std::uint32_t seed = 12345);
void RandomLookups(const PcaDecoder& decoder, std::size_t count, std::vector<std::uint32_t>& texels,
                   std::vector<std::uint32_t>& samples, std::uint32_t seed = 12345);

}  // namespace btf::pca
