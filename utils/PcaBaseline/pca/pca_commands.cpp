// Each subcommand's options and its report; the work is in pca_compress/quality/bench.
#include "pca/pca_commands.h"

#include "pca/pca_bench.h"
#include "pca/pca_compress.h"
#include "pca/pca_quality.h"

#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "common/color_transforms.h"

#include <chrono>
#include <filesystem>

namespace btf::pca {
namespace {

const char* TransformReportName(std::uint32_t transform) {
  return transform == BTF_TRANSFORM_YCBCR ? "ycbcr" : transform == BTF_TRANSFORM_LOGLUV ? "logluv" : "none";
}

void ReportQuality(cli::Report& report, const Quality& q) {
  report.Set("quality.rmse", q.rmse);
  report.Set("quality.relative_rmse", q.relativeRmse);
  report.Set("quality.max_abs_error", q.maxAbsError);
  report.Set("quality.psnr_db", q.psnrDb);  // JSON null when the decode is exact (infinite)
  log::Info("quality vs the onionBTF: RMSE {:.6g}, relative RMSE {:.5f}, max |error| {:.4g}, PSNR {:.2f} dB", q.rmse,
            q.relativeRmse, q.maxAbsError, q.psnrDb);
}

opencl::DeviceOptions DeviceFrom(const cli::RunContext& ctx, bool profiling) {
  opencl::DeviceOptions device;
  device.profiling = profiling;
  return opencl::ApplyDeviceOverrides(device, ctx.Options().platform, ctx.Options().device);
}

}  // namespace

int Main(int argc, char** argv) {
  cli::Tool tool({.name = "pca_baseline",
                  .summary = "PCA/SVD baseline: per-channel truncated SVD of an onionBTF into a pcaBTF, decoded by "
                             "random access in C++ and OpenCL (docs/pca-baseline.md)",
                  .arguments = "",
                  .configElement = "",
                  .usesOpenCL = true});
  CLI::App& app = tool.App();
  app.require_subcommand(1);
  app.fallthrough();  // the common options (--report, --log-level, ...) also after the subcommand

  CompressOptions compress;
  std::string match, svd = "auto";
  bool noQuality = false;
  CLI::App* compressCommand = app.add_subcommand("compress", "onionBTF -> pcaBTF (report: sizes, ratio, time, RMSE)");
  compressCommand->add_option("input", compress.input, "IN.onionBTF")->required()->check(CLI::ExistingFile);
  compressCommand->add_option("output", compress.output, "OUT.pcaBTF")->required();
  auto* rank = compressCommand
                   ->add_option("--components", compress.components,
                                "K for every channel, or K1,K2,... one per (transformed) channel")
                   ->delimiter(',');
  auto* bytes = compressCommand->add_option("--bytes", compress.targetBytes,
                                            "choose K per channel for the largest pcaBTF of at most N bytes");
  auto* matchOption =
      compressCommand
          ->add_option("--match", match, "like --bytes with the size of this file (e.g. the codeBTF to compare with)")
          ->check(CLI::ExistingFile);
  rank->excludes(bytes)->excludes(matchOption);
  bytes->excludes(matchOption);
  compressCommand->add_option("--bits", compress.bits, "bits per code: 8 or 16")->capture_default_str();
  compressCommand
      ->add_option("--transform", compress.transform,
                   "colour transform before the SVD: auto (YCbCr for LDR RGB, LogLuv for HDR RGB, "
                   "else none), none, ycbcr, logluv")
      ->capture_default_str();
  compressCommand->add_option("--svd", svd, "SVD method: auto, gram, randomized")->capture_default_str();
  compressCommand->add_option("--seed", compress.seed, "seed of the randomized SVD")->capture_default_str();
  compressCommand->add_flag("--no-quality", noQuality, "skip the RMSE against the input");

  std::string decodeIn, decodeOut;
  CLI::App* decodeCommand =
      app.add_subcommand("decode", "pcaBTF -> onionBTF (f32) for the Previewer and quality tools");
  decodeCommand->add_option("input", decodeIn, "IN.pcaBTF")->required()->check(CLI::ExistingFile);
  decodeCommand->add_option("output", decodeOut, "OUT.onionBTF")->required();

  std::string qualityIn, qualityRef;
  CLI::App* qualityCommand = app.add_subcommand("quality", "RMSE, relative RMSE, PSNR of a pcaBTF against an onionBTF");
  qualityCommand->add_option("input", qualityIn, "IN.pcaBTF")->required()->check(CLI::ExistingFile);
  qualityCommand->add_option("reference", qualityRef, "REF.onionBTF")->required()->check(CLI::ExistingFile);

  std::string benchIn, backend = "both";
  BenchOptions bench;
  CLI::App* benchCommand = app.add_subcommand("bench", "random-access decode rates, C++ and OpenCL (medians)");
  benchCommand->add_option("input", benchIn, "IN.pcaBTF")->required()->check(CLI::ExistingFile);
  benchCommand->add_option("--queries", bench.queries, "queries per timed run")
      ->check(CLI::Range(1, 1 << 26))
      ->capture_default_str();
  benchCommand->add_option("--repeats", bench.repeats, "timed runs per case")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  benchCommand->add_option("--threads", bench.cpuThreads, "C++ path threads (0: hardware concurrency)")
      ->capture_default_str();
  benchCommand->add_option("--backend", backend, "both, cpp or opencl")
      ->check(CLI::IsMember({"both", "cpp", "opencl"}))
      ->capture_default_str();

  return tool.Run(argc, argv, [&](cli::RunContext& ctx) {
    cli::Report& report = ctx.GetReport();
    if (compressCommand->parsed()) {
      if (svd == "auto") {
        compress.svd = factor::SvdMethod::kAuto;
      } else if (svd == "gram") {
        compress.svd = factor::SvdMethod::kGram;
      } else if (svd == "randomized") {
        compress.svd = factor::SvdMethod::kRandomized;
      } else {
        throw UsageError(fmt::format("--svd {}: expected auto, gram or randomized", svd));
      }
      if (!match.empty()) compress.targetBytes = std::filesystem::file_size(match);
      report.Set("command", "compress");
      report.Set("input", compress.input);
      if (compress.targetBytes) report.Set("target_bytes", compress.targetBytes);
      if (!match.empty()) report.Set("matched_file", match);
      const CompressResult r = Compress(compress);
      report.AddPhaseSeconds("svd", r.svdSeconds);
      report.AddPhaseSeconds("quantize and fit", r.fitSeconds);
      report.AddPhaseSeconds("write", r.writeSeconds);
      report.Set("compress_seconds", r.svdSeconds + r.fitSeconds + r.writeSeconds);
      const format::PcaBtf pca = format::ReadPcaBtf(compress.output);
      const RawSize raw = RawBytes(pca);
      const double ratio = static_cast<double>(raw.bytes) / static_cast<double>(r.fileBytes);
      report.Set("output.file", compress.output);
      report.Set("output.bytes", r.fileBytes);
      report.Set("raw.bytes", raw.bytes);
      report.Set("raw.basis", raw.basis);
      report.Set("compression_ratio", ratio);
      report.Set("components", r.components);
      report.Set("transform", TransformReportName(r.transform));
      report.Set("bits", compress.bits);
      report.Set("svd", r.svdMethods);
      report.Set("retained_energy", r.retainedEnergy);
      log::Info("wrote {} ({} bytes, components {}); raw size {} bytes; compression ratio 1:{:.1f}", compress.output,
                r.fileBytes, nlohmann::json(r.components).dump(), raw.bytes, ratio);
      if (!noQuality) {
        const auto start = std::chrono::steady_clock::now();
        const PcaDecoder decoder(pca);
        ReportQuality(report, CompareWithOnion(decoder, pca, compress.input));
        report.AddPhaseSeconds("quality",
                               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    } else if (decodeCommand->parsed()) {
      report.Set("command", "decode");
      const format::PcaBtf pca = format::ReadPcaBtf(decodeIn);
      const auto start = std::chrono::steady_clock::now();
      DecodeToOnion(PcaDecoder(pca), pca, decodeIn, decodeOut);
      report.AddPhaseSeconds("decode", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      report.Set("input", decodeIn);
      report.Set("output.file", decodeOut);
      log::Info("decoded {} into {}", decodeIn, decodeOut);
    } else if (qualityCommand->parsed()) {
      report.Set("command", "quality");
      const format::PcaBtf pca = format::ReadPcaBtf(qualityIn);
      report.Set("input", qualityIn);
      report.Set("reference", qualityRef);
      report.Set("input_bytes", std::filesystem::file_size(qualityIn));
      ReportQuality(report, CompareWithOnion(PcaDecoder(pca), pca, qualityRef));
    } else if (benchCommand->parsed()) {
      report.Set("command", "bench");
      const format::PcaBtf pca = format::ReadPcaBtf(benchIn);
      const PcaDecoder decoder(pca);
      std::unique_ptr<opencl::Context> context;
      if (backend != "cpp") {
        try {
          context = std::make_unique<opencl::Context>(DeviceFrom(ctx, true));
          report.Set("opencl_device", context->Info().deviceName);
        } catch (const Error& e) {
          if (backend == "opencl") throw;
          log::Warn("OpenCL is not available ({}); benchmarking the C++ path only", e.what());
        }
      }
      report.Set("input", benchIn);
      report.Set("factor_bytes", decoder.FactorBytes());
      bench.cpp = backend != "opencl";
      report.Set("bench", RunBench(decoder, context.get(), bench));
    }
  });
}

}  // namespace btf::pca
