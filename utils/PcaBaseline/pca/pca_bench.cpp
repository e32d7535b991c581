// The bench loop: one warm-up run per case (program build, caches), then alternating timed runs
// of the paths so that the shared machine's load affects them alike.
#include "pca/pca_bench.h"

#include "pca/pca_opencl.h"

#include "btfcut/log.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <thread>

namespace btf::pca {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double ProcessSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::vector<float> RandomQueries(std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float pi = std::numbers::pi_v<float>;
  std::vector<float> q(count * kQueryFloats);
  for (std::size_t i = 0; i < count; ++i) {
    float* e = q.data() + i * kQueryFloats;
    e[0] = u(rng);
    e[1] = u(rng);
    e[2] = 2 * pi * u(rng);
    e[3] = std::acos(u(rng));  // uniform over the hemisphere
    e[4] = 2 * pi * u(rng);
    e[5] = std::acos(u(rng));
  }
  return q;
}

void RandomLookups(const PcaDecoder& decoder, std::size_t count, std::vector<std::uint32_t>& texels,
                   std::vector<std::uint32_t>& samples, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint64_t> texel(0, decoder.Texels() - 1), sample(0, decoder.Samples() - 1);
  texels.resize(count);
  samples.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    texels[i] = static_cast<std::uint32_t>(texel(rng));
    samples[i] = static_cast<std::uint32_t>(sample(rng));
  }
}

nlohmann::json RunBench(const PcaDecoder& decoder, const opencl::Context* context, const BenchOptions& options) {
  const unsigned threads = options.cpuThreads ? options.cpuThreads : std::max(1u, std::thread::hardware_concurrency());
  std::optional<PcaOpenCL> gpu;
  if (context) gpu.emplace(decoder, *context);
  const std::size_t n = options.queries;
  const std::vector<float> queries = RandomQueries(n);
  std::vector<std::uint32_t> texels, samples;
  RandomLookups(decoder, n, texels, samples);
  std::vector<float> out(n * decoder.Channels());

  // The C++ lookups split over threads like Evaluate does.
  const auto cppLookups = [&] {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) {
      const std::size_t a = n * t / threads, b = n * (t + 1) / threads;
      pool.emplace_back([&, a, b] {
        decoder.DecodeSamples(std::span(texels).subspan(a, b - a), std::span(samples).subspan(a, b - a),
                              std::span(out).subspan(a * decoder.Channels(), (b - a) * decoder.Channels()));
      });
    }
    for (auto& t : pool) t.join();
  };
  struct Case {
    const char* name;
    std::function<void()> cpp, opencl;
  };
  std::vector<Case> cases = {{"samples", cppLookups, [&] { gpu->DecodeSamples(texels, samples, out); }}};
  for (const auto& [name, interpolation] :
       {std::pair{"nearest", Interpolation::kNearest}, std::pair{"4d", Interpolation::kAngular4D},
        std::pair{"6d", Interpolation::kFull6D}}) {
    const Interpolation mode = interpolation;  // a copy: Clang 14 cannot capture a structured binding
    cases.push_back({name, [&, mode] { decoder.Evaluate(queries, mode, Wrap::kTile, out, threads); },
                     [&, mode] { gpu->Evaluate(queries, mode, Wrap::kTile, out); }});
  }
  nlohmann::json result;
  for (const Case& c : cases) {
    std::vector<std::pair<const char*, const std::function<void()>*>> paths;
    if (options.cpp) paths.push_back({"cpp", &c.cpp});
    if (gpu) paths.push_back({"opencl", &c.opencl});
    std::vector<std::vector<double>> walls(paths.size()), cpu(paths.size()), kernel(paths.size());
    for (const auto& p : paths) (*p.second)();  // warm-up
    for (unsigned r = 0; r < options.repeats; ++r) {
      for (std::size_t k = 0; k < paths.size(); ++k) {
        const double c0 = ProcessSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        (*paths[k].second)();
        walls[k].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        cpu[k].push_back(ProcessSeconds() - c0);
        if (std::string(paths[k].first) == "opencl") kernel[k].push_back(gpu->LastKernelSeconds());
      }
    }
    for (std::size_t k = 0; k < paths.size(); ++k) {
      nlohmann::json& e = result[paths[k].first][c.name];
      const double count = static_cast<double>(n);
      e["queries"] = n;
      e["repeats"] = options.repeats;
      e["evaluations_per_second"] = count / Median(walls[k]);
      e["best_evaluations_per_second"] = count / *std::min_element(walls[k].begin(), walls[k].end());
      e["evaluations_per_cpu_second"] = count / Median(cpu[k]);
      if (!kernel[k].empty() && Median(kernel[k]) > 0) e["kernel_evaluations_per_second"] = count / Median(kernel[k]);
      if (std::string(paths[k].first) == "cpp") e["threads"] = threads;
      log::Info("{} {}: {:.3f} M evaluations/s (median of {})", paths[k].first, c.name, count / Median(walls[k]) * 1e-6,
                options.repeats);
    }
  }
  return result;
}

}  // namespace btf::pca
