// bench_evaluator FILE.codeBTF: evaluations per second (random and coherent coordinates, nearest /
// 4D / 6D, OpenCL and C++ paths; medians of alternating repetitions), load time and memory, as JSON.
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/evaluator.h"
#include "btfcut/log.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace {

using btf::eval::Interpolation;
using btf::eval::Query;

double ResidentMiB() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096.0 / (1024.0 * 1024.0);
}

// The spec's worst case (8.6): every query independent.
std::vector<Query> RandomQueries(std::size_t n) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float pi = std::numbers::pi_v<float>;
  std::vector<Query> q(n);
  for (auto& e : q) {
    e = {u(rng),          u(rng),           2 * pi * u(rng), std::acos(u(rng)),
         2 * pi * u(rng), std::acos(u(rng))};  // uniform over the hemisphere
  }
  return q;
}

// A rendered raster: a plane tiled 4 x 4 times seen by a pinhole camera, lit by a point light,
// in scanline order, so neighbouring queries share texels and directions.
std::vector<Query> CoherentQueries(std::size_t n) {
  const std::size_t side = static_cast<std::size_t>(std::sqrt(double(n)));
  std::vector<Query> q;
  q.reserve(side * side);
  const float camera[3] = {0.5f, -0.3f, 1.2f}, lamp[3] = {1.5f, 1.2f, 0.8f};
  const auto spherical = [](const float* from, float px, float py, float& azimuth, float& elevation) {
    const float x = from[0] - px, y = from[1] - py, z = from[2];
    azimuth = std::atan2(y, x);
    if (azimuth < 0) azimuth += 2 * std::numbers::pi_v<float>;
    elevation = std::atan2(std::hypot(x, y), z);
  };
  for (std::size_t r = 0; r < side; ++r) {
    for (std::size_t c = 0; c < side; ++c) {
      const float px = (static_cast<float>(c) + 0.5f) / static_cast<float>(side);
      const float py = (static_cast<float>(r) + 0.5f) / static_cast<float>(side);
      Query e;
      e.x = 4 * px;
      e.y = 4 * py;
      spherical(camera, px, py, e.viewAzimuth, e.viewElevation);
      spherical(lamp, px, py, e.lightAzimuth, e.lightElevation);
      q.push_back(e);
    }
  }
  return q;
}

// The contenders beside the main material: OpenCL or an error, and extra build options appended.
btf::eval::Options OpenClOnly(btf::eval::Options o) {
  o.backend = btf::eval::Backend::kOpenCL;
  return o;
}

btf::eval::Options WithBuildOption(btf::eval::Options o, const std::string& option) {
  o.extraBuildOptions = (o.extraBuildOptions.empty() ? "" : o.extraBuildOptions + " ") + option;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  btf::cli::Tool tool({.name = "bench_evaluator",
                       .summary = "Benchmarks the Evaluator on a codeBTF and prints JSON.",
                       .arguments = "",
                       .configElement = "",
                       .usesOpenCL = true});
  std::string path;
  std::size_t clQueries = 1 << 21, cpuQueries = 1 << 18;
  int repeats = 7;
  bool sideBySide = true;
  CLI::App& app = tool.App();
  app.add_option("file", path, "the codeBTF to evaluate")->required();
  app.add_option("--queries", clQueries, "queries per OpenCL run")->capture_default_str();
  app.add_option("--cpu-queries", cpuQueries, "queries per C++ run")->capture_default_str();
  app.add_option("--repeats", repeats, "timed runs per case (the median counts)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("!--no-side-by-side", sideBySide,
               "skip the precise-math OpenCL build that otherwise runs alternately with the default");
  // Filters: a figure of interest without paying for the others (the JSON keys stay the same).
  std::vector<std::string> modeFilter = {"nearest", "4d", "6d"}, backendFilter = {"opencl", "cpu"},
                           setFilter = {"random", "coherent"};
  app.add_option("--mode", modeFilter, "interpolation modes to run (repeatable)")
      ->check(CLI::IsMember({"nearest", "4d", "6d"}))
      ->capture_default_str();
  app.add_option("--backend", backendFilter,
                 "backends to run (repeatable; opencl includes the precise-math build; cpu_reference: the C++ path "
                 "one query at a time, as before the batched path, run alternately with cpu)")
      ->check(CLI::IsMember({"opencl", "cpu", "cpu_reference"}))
      ->capture_default_str();
  app.add_option("--set", setFilter, "query sets to run (repeatable; e.g. one set alone under a profiler)")
      ->check(CLI::IsMember({"random", "coherent"}))
      ->capture_default_str();
  unsigned queriesPerItem = 0;
  std::vector<unsigned> compareQueriesPerItem;
  app.add_option("--opencl-queries-per-item", queriesPerItem,
                 "queries each OpenCL work-item evaluates side by side (0: by device type)")
      ->check(CLI::Range(0u, 64u))
      ->capture_default_str();
  app.add_option("--compare-queries-per-item", compareQueriesPerItem,
                 "also run the OpenCL kernels built for this many queries per work-item, alternately with the others "
                 "(repeatable; JSON key opencl_qN)")
      ->check(CLI::Range(1u, 64u));
  std::vector<std::string> compareBuildOptions;
  app.add_option("--compare-build-options", compareBuildOptions,
                 "also run the OpenCL kernels built with these extra options (e.g. -DNAME), alternately with the "
                 "others (repeatable; JSON key opencl_optionsN, N from 1 in the order given)");
  return tool.Run(argc, argv, [&](btf::cli::RunContext& run) {
    nlohmann::json out;
    out["file"] = path;
    const double before = ResidentMiB();
    btf::eval::Options options;
    const auto wanted = [](const std::vector<std::string>& filter, std::string_view name) {
      return std::find(filter.begin(), filter.end(), name) != filter.end();
    };
    const bool wantOpencl = wanted(backendFilter, "opencl"), wantCpu = wanted(backendFilter, "cpu");
    const bool wantReference = wanted(backendFilter, "cpu_reference");
    // C++ only: no OpenCL device is touched (nor its build time paid).
    options.backend = wantOpencl ? btf::eval::Backend::kAuto : btf::eval::Backend::kCpu;
    if (run.Options().platform) options.platform = *run.Options().platform;
    if (run.Options().device) options.device = *run.Options().device;
    options.openclQueriesPerWorkItem = queriesPerItem;
    auto start = std::chrono::steady_clock::now();
    btf::eval::Material material = [&] {
      try {
        return btf::eval::Material::Load(path, options);
      } catch (const btf::eval::Error& e) {
        throw btf::DataError(path, "", e.what());
      }
    }();
    const double loadWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& info = material.Info();
    out["material"] = {
        {"name", info.name},     {"width", info.width},
        {"height", info.height}, {"channels", material.Channels()},
        {"nodes", info.nodes},   {"counts", {info.counts[0], info.counts[1], info.counts[2], info.counts[3]}}};
    out["load"] = {{"seconds", loadWall},
                   {"read_and_unpack_seconds", material.LoadSeconds()},
                   {"codebook_bytes", info.codebookBytes},
                   {"resident_mib_added", ResidentMiB() - before}};
    out["opencl_device"] = material.DeviceName();
    out["opencl_queries_per_item"] = material.OpenClQueriesPerWorkItem();
    // The precise-math build of the same kernels (built-in trigonometry), run side by side with
    // the default one: the machine is shared and noisy, so the two alternate repetition by
    // repetition and the ratio of their medians is what to quote.
    std::optional<btf::eval::Material> precise;
    if (wantOpencl && sideBySide && material.UsesOpenCL()) {
      precise = btf::eval::Material::Load(path, WithBuildOption(OpenClOnly(options), "-DBTF_EVAL_PRECISE_MATH"));
    }
    std::vector<std::pair<std::string, btf::eval::Material>> compared;
    if (wantOpencl && material.UsesOpenCL()) {
      for (unsigned q : compareQueriesPerItem) {
        btf::eval::Options c = OpenClOnly(options);
        c.openclQueriesPerWorkItem = q;
        compared.emplace_back("opencl_q" + std::to_string(q), btf::eval::Material::Load(path, c));
      }
      for (std::size_t i = 0; i < compareBuildOptions.size(); ++i) {
        compared.emplace_back(
            "opencl_options" + std::to_string(i + 1),
            btf::eval::Material::Load(path, WithBuildOption(OpenClOnly(options), compareBuildOptions[i])));
      }
    }
    std::optional<btf::eval::Material> reference;
    if (wantReference) {
      btf::eval::Options r = options;
      r.backend = btf::eval::Backend::kCpu;
      r.cpuReferencePath = true;
      reference = btf::eval::Material::Load(path, r);
    }
    const std::pair<const char*, Interpolation> modes[] = {
        {"nearest", Interpolation::kNearest}, {"4d", Interpolation::kAngular4D}, {"6d", Interpolation::kFull6D}};
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
    };
    struct Contender {
      std::string name;
      btf::eval::Material* m;
      bool opencl;
      std::size_t n;
    };
    std::vector<Contender> contenders;
    if (wantOpencl && material.UsesOpenCL()) contenders.push_back({"opencl", &material, true, clQueries});
    if (precise) contenders.push_back({"opencl_precise_math", &*precise, true, clQueries});
    for (auto& [name, m] : compared) contenders.push_back({name, &m, true, clQueries});
    if (wantCpu) contenders.push_back({"cpu", &material, false, cpuQueries});
    if (reference) contenders.push_back({"cpu_reference", &*reference, false, cpuQueries});
    std::map<std::size_t, std::pair<std::vector<Query>, std::vector<Query>>> sets;
    for (const auto& c : contenders) {
      if (!sets.count(c.n)) sets[c.n] = {RandomQueries(c.n), CoherentQueries(c.n)};
    }
    for (const auto& [modeName, mode] : modes) {
      if (!wanted(modeFilter, modeName)) continue;
      for (const char* setName : {"random", "coherent"}) {
        if (!wanted(setFilter, setName)) continue;
        const bool random = std::string(setName) == "random";
        std::vector<std::vector<double>> walls(contenders.size()), kernels(contenders.size());
        std::vector<std::vector<float>> values(contenders.size());
        const btf::eval::EvalSettings s{mode, btf::eval::Wrap::kTile};
        std::vector<std::vector<double>> cpuTimes(contenders.size());
        const auto processSeconds = [] {
          timespec t{};
          clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
          return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
        };
        const auto once = [&](std::size_t k) {
          const Contender& c = contenders[k];
          const auto& queries = random ? sets[c.n].first : sets[c.n].second;
          values[k].resize(queries.size() * material.Channels());
          const auto t0 = std::chrono::steady_clock::now();
          if (c.opencl) {
            c.m->Evaluate(queries, values[k], s);
          } else {
            c.m->EvaluateCpu(queries, values[k], s);
          }
          return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        };
        for (std::size_t k = 0; k < contenders.size(); ++k) {
          const Contender& c = contenders[k];
          const double b0 = c.m->BuildSeconds();
          once(k);  // builds the program on first use (and warms caches)
          nlohmann::json& m = out[c.name][modeName];
          if (c.opencl && !m.contains("build_seconds")) m["build_seconds"] = c.m->BuildSeconds() - b0;
        }
        for (int r = 0; r < repeats; ++r) {
          for (std::size_t k = 0; k < contenders.size(); ++k) {
            const double c0 = processSeconds();
            walls[k].push_back(once(k));
            cpuTimes[k].push_back(processSeconds() - c0);
            if (contenders[k].opencl) kernels[k].push_back(contenders[k].m->LastKernelSeconds());
          }
        }
        for (std::size_t k = 0; k < contenders.size(); ++k) {
          const Contender& c = contenders[k];
          const double n = static_cast<double>(c.n == 0 ? 0 : (random ? sets[c.n].first : sets[c.n].second).size());
          nlohmann::json& e = out[c.name][modeName][setName];
          e["queries"] = n;
          e["repeats"] = repeats;
          // Medians (the machine is shared); the best run too, for comparison with older figures.
          e["evaluations_per_second"] = n / median(walls[k]);  // including transfers
          e["best_evaluations_per_second"] = n / *std::min_element(walls[k].begin(), walls[k].end());
          if (c.opencl) e["kernel_evaluations_per_second"] = n / median(kernels[k]);
          // Per second of CPU time of all this process's threads (PoCL's included): what the
          // code costs, nearly independent of how many cores the other users of the machine hold.
          // Times hardware_concurrency() it estimates the rate of an otherwise idle machine.
          e["evaluations_per_cpu_second"] = n / median(cpuTimes[k]);
          btf::log::Info("{} {} {}: {:.2f} M/s (median of {})", c.name, modeName, setName, n / median(walls[k]) * 1e-6,
                         repeats);
        }
        if (precise) {
          out["opencl"][modeName][setName]["speedup_over_precise_math"] = median(walls[1]) / median(walls[0]);
        }
        if (wantCpu && reference) {
          const std::size_t cpu = contenders.size() - 2, ref = contenders.size() - 1;
          out["cpu"][modeName][setName]["speedup_over_reference"] = median(walls[ref]) / median(walls[cpu]);
        }
      }
    }
    if (wantCpu) out["cpu"]["threads"] = std::thread::hardware_concurrency();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    out["peak_resident_mib"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
    std::fputs((out.dump(2) + "\n").c_str(), stdout);
  });
}
