// Decode rate of the factor stage (issue 11) against the Evaluator's MLVQ path on the same
// material, side by side: the onionBTF is factor-coded at one step (factor/material_coding.h, the
// prototype's settings), and the Evaluator's C++ path on that factor codeBTF and on an MLVQ
// codeBTF of the same material answer the same random queries in alternating timed runs; medians
// of wall and CPU time. Prints JSON (and a summary on stderr).
//
//   bench_factor_decode IN.onionBTF CODE.codeBTF [--out FACTOR.codeBTF] [--step 0.1] [--max-components 64]
//                       [--domain auto|identity|ycbcr|sqrt-ycbcr] [--queries N] [--repeats R] [--threads T]
//
// The factor code is written as a codeBTF (version 4, codec 1) and both sides are decoded by the
// Evaluator's public API (Material::EvaluateCpu, or Material::Evaluate on OpenCL with --opencl):
// the rate a renderer linking it would see.
#include "btfcut/evaluator.h"
#include "btfcut/formats/factor_section.h"

#include "btfcut/factor/factor_decoder.h"
#include "btfcut/factor/material_coding.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/formats/onion_btf.h"
#include "evaluator/evaluator_common.h"

#include <fmt/format.h>
#include <sys/resource.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>

namespace {

using namespace btf;

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Coded {
  format::CodeBtf file;
  std::vector<float> original;  // texels x samples x channels (the onionBTF's linear values)
  double encodeWallSeconds = 0, encodeCpuSeconds = 0;
};

Coded Encode(const std::string& path, const std::string& domainName, double step, std::uint32_t cap) {
  format::OnionBtfReader reader(path);
  const format::OnionBtfHeader& h = reader.Header();
  const std::uint64_t texels = h.material.TexelCount(), samples = h.discretization.ValuesPerChannel();
  Coded c;
  c.original.resize(texels * h.ValuesPerTexel());
  reader.ReadLinear(0, texels, c.original);
  const auto wall = std::chrono::steady_clock::now();
  const double cpu = CpuSeconds();
  factor::TransformCodingOptions o;
  o.step = step;
  o.maxComponents = cap;
  c.file.material = h.material;
  c.file.discretization = h.discretization;
  c.file.compressor = fmt::format("bench_factor_decode step {} cap {}", step, cap);
  c.file.sourceSamplesPerTexel = std::uint64_t{h.sourceViews} * h.sourceLights;
  c.file.factor =
      factor::EncodeMaterial(c.original, static_cast<std::uint32_t>(texels), static_cast<std::uint32_t>(samples),
                             h.material.Channels(), factor::ParseColourDomain(domainName, h.material), o);
  c.encodeWallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  c.encodeCpuSeconds = CpuSeconds() - cpu;
  return c;
}

std::vector<float> RandomQueries(std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float pi = std::numbers::pi_v<float>;
  std::vector<float> q(count * 6);
  for (std::size_t i = 0; i < count; ++i) {
    float* e = q.data() + i * 6;
    e[0] = u(rng), e[1] = u(rng), e[2] = 2 * pi * u(rng), e[3] = std::acos(u(rng));
    e[4] = 2 * pi * u(rng), e[5] = std::acos(u(rng));
  }
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decode rate of the factor stage against the Evaluator's MLVQ path, side by side (JSON)"};
  std::string onion, code, domainName = "auto", factorPath = "factor.codeBTF";
  double step = 0.1;
  std::uint32_t cap = 64, repeats = 5;
  std::size_t queries = 1u << 18;
  unsigned threads = 2;
  app.add_option("onion", onion, "IN.onionBTF (factor-coded here)")->required()->check(CLI::ExistingFile);
  app.add_option("code", code, "CODE.codeBTF of the same material (the Evaluator's side)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", factorPath, "where the factor codeBTF goes (default factor.codeBTF)");
  app.add_option("--step", step, "quantization step of both factors (Y's; Cb and Cr scaled)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-components", cap, "components per channel at most (0: no cap)");
  app.add_option("--domain", domainName,
                 "auto (YCbCr for LDR RGB, YCbCr of square roots for HDR RGB), identity, ycbcr, sqrt-ycbcr")
      ->check(CLI::IsMember({"auto", "identity", "ycbcr", "sqrt-ycbcr"}));
  app.add_option("--queries", queries, "queries per timed run")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 26));
  app.add_option("--repeats", repeats, "timed runs per case and path (alternating)")->check(CLI::Range(1u, 1000u));
  app.add_option("--threads", threads, "threads of both paths")->check(CLI::Range(1u, 256u));
  bool reuse = false, opencl = false;
  app.add_flag("--opencl", opencl, "time both on the OpenCL backend (Material::Evaluate) instead of the C++ path");
  app.add_flag("--reuse", reuse, "time the factor codeBTF --out names as it is (no coding, no error figure)");
  CLI11_PARSE(app, argc, argv);
  try {
    Coded coded;
    if (reuse) {
      coded.file = format::ReadCodeBtf(factorPath);
      if (!coded.file.factor) throw std::runtime_error(factorPath + " is not factor-coded");
    } else {
      std::cerr << fmt::format("factor-coding {} at step {} ...\n", onion, step);
      coded = Encode(onion, domainName, step, cap);
      format::WriteCodeBtf(factorPath, coded.file);
    }
    eval::Options options;
    options.backend = opencl ? eval::Backend::kOpenCL : eval::Backend::kCpu;
    options.cpuThreads = threads;
    eval::Material factorMaterial = eval::Material::Load(factorPath, options);

    // Error of what is decoded at every stored sample, by the decoder the Evaluator holds.
    const std::uint32_t channels = factorMaterial.Channels();
    const std::uint64_t samples = coded.file.discretization.ValuesPerChannel();
    double error = 0, energy = 0;
    if (!reuse) {
      factor::FactorAxes axes = format::FactorAxesOf(coded.file.material, coded.file.discretization);
      const factor::FactorDecoder decoder(coded.file.factor->channels, coded.file.factor->domain, axes);
      std::vector<float> value(samples * channels);
      for (std::uint32_t t = 0; t < coded.file.material.TexelCount(); ++t) {
        decoder.DecodeTexelSamples(t, value);
        const float* original = coded.original.data() + std::uint64_t{t} * samples * channels;
        for (std::size_t i = 0; i < value.size(); ++i) {
          const double d = double{value[i]} - double{original[i]};
          error += d * d;
          energy += double{original[i]} * double{original[i]};
        }
      }
    }
    nlohmann::json report;
    std::vector<std::uint32_t> components;
    for (const auto& c : coded.file.factor->channels) components.push_back(c.Components());
    report["factor"] = {{"step", step},
                        {"components", components},
                        {"file_bytes", std::filesystem::file_size(factorPath)},
                        {"relative_rmse", reuse ? -1.0 : std::sqrt(error / std::max(energy, 1e-300))},
                        {"encode_wall_seconds", coded.encodeWallSeconds},
                        {"encode_cpu_seconds", coded.encodeCpuSeconds},
                        {"decoder_bytes", factorMaterial.Info().codebookBytes}};
    report["mlvq"] = {{"file_bytes", std::filesystem::file_size(code)}};

    eval::Material mlvq = eval::Material::Load(code, options);
    if (mlvq.Channels() != channels) throw std::runtime_error("the codeBTF has other channels than the onionBTF");
    const std::vector<float> q = RandomQueries(queries, 12345);
    std::vector<eval::Query> mq(queries);
    for (std::size_t i = 0; i < queries; ++i) {
      const float* e = q.data() + i * 6;
      mq[i] = eval::Query{e[0], e[1], e[2], e[3], e[4], e[5]};
    }
    std::vector<float> out(queries * channels), outMlvq(queries * channels);
    const struct {
      const char* name;
      int mode;
    } modes[] = {{"nearest", BTF_INTERP_NEAREST}, {"4d", BTF_INTERP_ANGULAR}, {"6d", BTF_INTERP_FULL}};
    for (const auto& m : modes) {
      std::vector<double> fw, fc, mw, mc;
      const auto time = [](auto&& run, std::vector<double>& wall, std::vector<double>& cpu) {
        const auto w0 = std::chrono::steady_clock::now();
        const double c0 = CpuSeconds();
        run();
        wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
        cpu.push_back(CpuSeconds() - c0);
      };
      eval::EvalSettings settings;
      settings.interpolation = static_cast<eval::Interpolation>(m.mode);
      for (std::uint32_t r = 0; r < repeats + 1; ++r) {  // the first round warms caches and pages, untimed
        std::vector<double> dw, dc;
        auto& fwall = r ? fw : dw;
        auto& fcpu = r ? fc : dc;
        auto& mwall = r ? mw : dw;
        auto& mcpu = r ? mc : dc;
        if (opencl) {
          time([&] { factorMaterial.Evaluate(mq, out, settings); }, fwall, fcpu);
          time([&] { mlvq.Evaluate(mq, outMlvq, settings); }, mwall, mcpu);
        } else {
          time([&] { factorMaterial.EvaluateCpu(mq, out, settings); }, fwall, fcpu);
          time([&] { mlvq.EvaluateCpu(mq, outMlvq, settings); }, mwall, mcpu);
        }
      }
      double diff = 0, ref = 0;
      for (std::size_t i = 0; i < out.size(); ++i) {
        if (!std::isfinite(out[i])) throw std::runtime_error("the factor decoder gave a value that is not finite");
        diff += (double{out[i]} - double{outMlvq[i]}) * (double{out[i]} - double{outMlvq[i]});
        ref += double{outMlvq[i]} * double{outMlvq[i]};
      }
      const double n = double(queries);
      report[m.name] = {{"factor_evaluations_per_second", n / Median(fw)},
                        {"factor_evaluations_per_cpu_second", n / Median(fc)},
                        {"mlvq_evaluations_per_second", n / Median(mw)},
                        {"mlvq_evaluations_per_cpu_second", n / Median(mc)},
                        {"factor_over_mlvq", Median(mw) / Median(fw)},
                        {"relative_rms_difference", std::sqrt(diff / std::max(ref, 1e-300))}};
      std::cerr << fmt::format(
          "{:8}: factor {:.2f} M/s ({:.2f} per CPU-s), MLVQ {:.2f} M/s ({:.2f} per CPU-s): {:.2f}x\n", m.name,
          n / Median(fw) / 1e6, n / Median(fc) / 1e6, n / Median(mw) / 1e6, n / Median(mc) / 1e6,
          Median(mw) / Median(fw));
    }
    report["queries"] = queries;
    report["repeats"] = repeats;
    report["threads"] = threads;
    report["backend"] = opencl ? "opencl" : "cpp";
    std::cout << report.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
