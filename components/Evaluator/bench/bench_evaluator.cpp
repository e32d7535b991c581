// bench_evaluator FILE.codeBTF: evaluations per second (random and coherent coordinates, nearest /
// 4D / 6D, OpenCL and C++ paths), load time and memory, printed as JSON. Not a test.
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/evaluator.h"
#include "btfcut/log.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <thread>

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
    e = {u(rng), u(rng), 2 * pi * u(rng), std::acos(u(rng)), 2 * pi * u(rng), std::acos(u(rng))};  // uniform over the hemisphere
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

}  // namespace

int main(int argc, char** argv) {
  btf::cli::Tool tool({.name = "bench_evaluator",
                       .summary = "Benchmarks the Evaluator on a codeBTF and prints JSON.",
                       .arguments = "",
                       .configElement = "",
                       .usesOpenCL = true});
  std::string path;
  std::size_t clQueries = 1 << 21, cpuQueries = 1 << 18;
  int repeats = 3;
  CLI::App& app = tool.App();
  app.add_option("file", path, "the codeBTF to evaluate")->required();
  app.add_option("--queries", clQueries, "queries per OpenCL run")->capture_default_str();
  app.add_option("--cpu-queries", cpuQueries, "queries per C++ run")->capture_default_str();
  app.add_option("--repeats", repeats, "timed runs per case (the best counts)")->capture_default_str();
  return tool.Run(argc, argv, [&](btf::cli::RunContext& run) {
    nlohmann::json out;
    out["file"] = path;
    const double before = ResidentMiB();
    btf::eval::Options options;
    options.backend = btf::eval::Backend::kAuto;
    if (run.Options().platform) options.platform = *run.Options().platform;
    if (run.Options().device) options.device = *run.Options().device;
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
    out["material"] = {{"name", info.name}, {"width", info.width}, {"height", info.height},
                       {"channels", material.Channels()}, {"nodes", info.nodes},
                       {"counts", {info.counts[0], info.counts[1], info.counts[2], info.counts[3]}}};
    out["load"] = {{"seconds", loadWall}, {"read_and_unpack_seconds", material.LoadSeconds()},
                   {"codebook_bytes", info.codebookBytes},
                   {"resident_mib_added", ResidentMiB() - before}};
    out["opencl_device"] = material.DeviceName();
    const std::pair<const char*, Interpolation> modes[] = {
        {"nearest", Interpolation::kNearest}, {"4d", Interpolation::kAngular4D}, {"6d", Interpolation::kFull6D}};
    const auto measure = [&](bool opencl, std::size_t n) {
      nlohmann::json result;
      const std::pair<const char*, std::vector<Query>> sets[] = {{"random", RandomQueries(n)},
                                                                 {"coherent", CoherentQueries(n)}};
      for (const auto& [modeName, mode] : modes) {
        for (const auto& [setName, queries] : sets) {
          std::vector<float> values(queries.size() * material.Channels());
          btf::eval::EvalSettings s{mode, btf::eval::Wrap::kTile};
          const auto once = [&] {
            const auto t0 = std::chrono::steady_clock::now();
            if (opencl) {
              material.Evaluate(queries, values, s);
            } else {
              material.EvaluateCpu(queries, values, s);
            }
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          };
          if (opencl) {
            const double b0 = material.BuildSeconds();
            once();  // builds the program on first use (and warms caches)
            if (!result[modeName].contains("build_seconds")) {
              result[modeName]["build_seconds"] = material.BuildSeconds() - b0;
            }
          } else {
            once();
          }
          double bestWall = 1e300, bestKernel = 1e300;
          for (int r = 0; r < repeats; ++r) {
            bestWall = std::min(bestWall, once());
            if (opencl) bestKernel = std::min(bestKernel, material.LastKernelSeconds());
          }
          nlohmann::json& e = result[modeName][setName];
          e["queries"] = queries.size();
          e["evaluations_per_second"] = static_cast<double>(queries.size()) / bestWall;  // including transfers
          if (opencl) e["kernel_evaluations_per_second"] = static_cast<double>(queries.size()) / bestKernel;
          btf::log::Info("{} {} {}: {:.2f} M/s", opencl ? "opencl" : "cpu", modeName, setName,
                         static_cast<double>(queries.size()) / bestWall * 1e-6);
        }
      }
      return result;
    };
    if (material.UsesOpenCL()) out["opencl"] = measure(true, clQueries);
    out["cpu"] = measure(false, cpuQueries);
    out["cpu"]["threads"] = std::thread::hardware_concurrency();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    out["peak_resident_mib"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
    std::fputs((out.dump(2) + "\n").c_str(), stdout);
  });
}
