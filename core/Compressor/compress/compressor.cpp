// The Compressor run: configuration checks first, then stage by stage over the cell queue, then
// postprocessing, the codeBTF and the report (ratio convention of the thesis' tables).
#include "compress/compressor.h"

#include "compress/cells.h"
#include "compress/modifier_use.h"
#include "compress/pipeline.h"
#include "compress/window.h"
#include "btfcut/cli/progress.h"
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/log.h"
#include "btfcut/mlvq/texel_decoder.h"
#include "btfcut/opencl/context.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/ranges.h>

namespace btf::compress {

namespace {

// Decodes the written file texel by texel and compares it with the input (CompressionResult).
void MeasureQuality(const std::string& codePath, format::OnionBtfReader& reader, CompressionResult& result) {
  const format::CodeBtf code = format::ReadCodeBtf(codePath);
  mlvq::TexelDecoder decoder(code, codePath);
  const auto& header = reader.Header();
  const std::uint64_t perTexel = header.ValuesPerTexel();
  const std::uint32_t channels = header.material.Channels();
  const std::uint64_t samples = perTexel / channels;
  std::vector<float> input(perTexel), decoded(perTexel);
  // L of the SSIM constants: the input's largest value (1 for LDR data in 0..1).
  double peak = 0;
  for (std::uint64_t t = 0; t < header.material.TexelCount(); ++t) {
    reader.ReadLinear(t, 1, input);
    for (float v : input) peak = std::max(peak, static_cast<double>(v));
  }
  // An all-black input has no scale of its own; constants of 0 would make every SSIM 0 / 0 (NaN in
  // the report). The nominal LDR range keeps a black reconstruction at SSIM 1.
  if (!(peak > 0)) peak = 1;
  const double c1 = (0.01 * peak) * (0.01 * peak), c2 = (0.03 * peak) * (0.03 * peak);
  double error = 0, energy = 0, ssim = 0;
  for (std::uint64_t t = 0; t < header.material.TexelCount(); ++t) {
    reader.ReadLinear(t, 1, input);
    decoder.DecodeTexel(static_cast<std::uint32_t>(t % header.material.width), static_cast<std::uint32_t>(t / header.material.width), decoded);
    for (std::uint32_t c = 0; c < channels; ++c) {
      double mx = 0, my = 0;
      for (std::uint64_t s = 0; s < samples; ++s) {
        mx += input[s * channels + c];
        my += decoded[s * channels + c];
      }
      mx /= static_cast<double>(samples);
      my /= static_cast<double>(samples);
      double vx = 0, vy = 0, cxy = 0;
      for (std::uint64_t s = 0; s < samples; ++s) {
        const double x = input[s * channels + c], y = decoded[s * channels + c];
        vx += (x - mx) * (x - mx);
        vy += (y - my) * (y - my);
        cxy += (x - mx) * (y - my);
        error += (x - y) * (x - y);
        energy += x * x;
      }
      vx /= static_cast<double>(samples);
      vy /= static_cast<double>(samples);
      cxy /= static_cast<double>(samples);
      ssim += ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
    }
  }
  const double values = static_cast<double>(perTexel) * static_cast<double>(header.material.TexelCount());
  result.rmse = std::sqrt(error / values);
  result.relativeRmse = energy > 0 ? std::sqrt(error / energy) : 0.0;
  result.meanSsim = ssim / (static_cast<double>(channels) * static_cast<double>(header.material.TexelCount()));
}

}  // namespace

std::string RunFingerprint(const CompressorConfig& config, const format::OnionBtfHeader& header,
                           const std::string& backend) {
  // One line per thing that decides the codeBTF, so that a refused resume can name it.
  std::string f;
  const auto& m = header.material;
  const auto& d = header.discretization;
  f += fmt::format("input {} {}x{} channels {} {} counts {}x{}x{}x{} bytes {}\n", m.name, m.width, m.height,
                   m.Channels(), m.dynamicRange == DynamicRange::kHdr ? "hdr" : "ldr", d.viewAzimuths.size(),
                   d.viewElevations.size(), d.alphas.size(), d.betas.size(),
                   std::filesystem::file_size(config.input));
  f += fmt::format("backend {} minWork {}\n", backend, config.compute.minWork);
  for (const auto& u : config.pipeline.compareUnits) {
    f += fmt::format("unit {} {} {:.17g} {:.17g} {:.17g}\n", u.id, u.type, u.k1, u.k2, u.range);
  }
  const auto settings = [](const NodeSettings& s) {
    return fmt::format("{:.17g} {} {} {} {}", s.threshold, ToString(s.search), s.lock, s.cache, s.orderCache);
  };
  f += fmt::format("root {}\n", config.pipeline.root);
  for (const auto& n : config.pipeline.nodes) {
    f += fmt::format("node {} {} {} [{}] [{}] {} {} {}\n", n.id, mlvq::ToString(n.type), n.compare, fmt::join(n.children, ","),
                     fmt::join(n.outputs, ","), n.transform, n.valueBits ? int(*n.valueBits) : -1, settings(n.settings));
    if (n.rotate || n.mirror) f += fmt::format("modifiers {}{}{}\n", n.id, n.rotate ? " rotate" : "", n.mirror ? " mirror" : "");
  }
  for (const auto& st : config.stages) {
    f += fmt::format("stage {} {} {} {:.17g} {} {} {} {:.17g}\n", st.name, int(st.amount), st.count, st.fraction,
                     ToString(st.order), st.seed, st.lock ? int(*st.lock) : -1, st.threshold.value_or(-9));
    for (const auto& o : st.nodes) {
      f += fmt::format("  {} {:.17g} {} {} {} {}\n", o.id, o.threshold.value_or(-9), o.search ? ToString(*o.search) : "-",
                       o.lock ? int(*o.lock) : -1, o.cache ? int(*o.cache) : -1, o.orderCache ? int(*o.orderCache) : -1);
    }
  }
  f += fmt::format("window {} {:.17g}\n", config.window.size, config.window.sigma);
  return f;
}

namespace {

// The first line in which two fingerprints differ (for the refusal message).
std::string FirstDifference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  for (;;) {
    const std::size_t ea = a.find('\n', i), eb = b.find('\n', i);
    const std::string la = a.substr(i, ea - i), lb = b.substr(i, eb - i);
    if (la != lb || ea == std::string::npos || eb == std::string::npos) return fmt::format("'{}' (state) vs '{}' (now)", la, lb);
    i = ea + 1;
  }
}

}  // namespace

void CheckConfig(const CompressorConfig& config) {
  format::OnionBtfReader reader(config.input);
  CpuBackend cpu;
  Pipeline pipeline(config.pipeline, reader.Header(), cpu);
  for (const StageConfig& stage : config.stages) pipeline.ApplyStage(stage);
}

CompressionResult Compress(const CompressorConfig& config, Backend& backend, cli::Report* report,
                           const std::function<void(Pipeline&, std::uint64_t)>& afterTexel) {
  format::OnionBtfReader reader(config.input);
  const format::OnionBtfHeader& header = reader.Header();
  Pipeline pipeline(config.pipeline, header, backend);
  for (const StageConfig& stage : config.stages) pipeline.ApplyStage(stage);  // config errors first

  CompressionResult result;
  CellManager cells(header.material.width, header.material.height);
  CellQueue queue;
  WindowManager windows(reader, config.window.size, config.window.sigma, config.window.cacheBytes);
  log::Info("compressing {} ({} x {} texels, {} channels, discretization {} x {} x {} x {}) on the {} backend",
            header.material.name, header.material.width, header.material.height, header.material.Channels(),
            header.discretization.viewAzimuths.size(), header.discretization.viewElevations.size(),
            header.discretization.alphas.size(), header.discretization.betas.size(), backend.Name());
  // stateBTF: what a resume continues from, and when the next snapshot is due.
  const std::string fingerprint = RunFingerprint(config, header, backend.Name());
  format::StateBtf resume;
  const bool resuming = !config.state.resume.empty();
  if (resuming) {
    resume = format::ReadStateBtf(config.state.resume);
    if (resume.fingerprint != fingerprint) {
      throw DataError(config.state.resume, "fingerprint",
                      "the snapshot belongs to another run (input, pipeline, stages or backend differ): " +
                          FirstDifference(resume.fingerprint, fingerprint));
    }
    if (resume.stage >= config.stages.size()) throw DataError(config.state.resume, "stage", "past the last stage");
    pipeline.LoadState(config.state.resume, resume);
    log::Info("resuming from {}: stage '{}', {} texels done", config.state.resume, config.stages[resume.stage].name,
              resume.texelsDone);
  }
  std::uint64_t texelsDone = 0, sinceSnapshot = 0;
  auto lastSnapshot = std::chrono::steady_clock::now();
  const auto snapshot = [&](std::uint32_t stageIndex, std::uint64_t stageTexels) {
    format::StateBtf state;
    state.fingerprint = fingerprint;
    state.stage = stageIndex;
    state.stageTexels = stageTexels;
    state.texelsDone = texelsDone;
    pipeline.SaveState(state);
    format::WriteStateBtf(config.state.target, state);
    sinceSnapshot = 0;
    lastSnapshot = std::chrono::steady_clock::now();
    log::Debug("snapshot {}: stage {}, {} texels done", config.state.target, stageIndex, texelsDone);
  };
  const auto snapshotDue = [&] {
    if (config.state.target.empty()) return false;
    if (config.state.texels > 0 && sinceSnapshot >= config.state.texels) return true;
    return config.state.seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - lastSnapshot).count() >= config.state.seconds;
  };
  for (std::uint32_t stageIndex = 0; stageIndex < config.stages.size(); ++stageIndex) {
    const StageConfig& stage = config.stages[stageIndex];
    pipeline.ApplyStage(stage);
    // The queue is a pure function of the stages, so a resume rebuilds it and skips what the
    // snapshot already holds.
    const std::vector<std::uint64_t> texels = queue.Fill(cells, stage);
    std::uint64_t skip = 0;
    if (resuming) skip = stageIndex < resume.stage ? texels.size() : stageIndex == resume.stage ? resume.stageTexels : 0;
    if (skip > texels.size()) throw DataError(config.state.resume, "stage texels", "more than the stage has");
    for (std::uint64_t i = 0; i < skip; ++i) {
      if (!pipeline.Materials().Written(texels[i])) throw DataError(config.state.resume, "Materials", "a texel the state counts as done was not written");
      cells.MarkProcessed(texels[i]);
    }
    texelsDone += skip;
    const auto comparisons = [&] {
      std::uint64_t total = 0;
      for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) total += pipeline.GetNode(i).Stats().comparisons;
      return total;
    };
    const std::uint64_t comparisonsBefore = comparisons();
    const std::uint64_t prunedBefore = pipeline.PrunedPairs();
    const auto start = std::chrono::steady_clock::now();
    {
      cli::Progress progress("stage " + stage.name, texels.size() - skip, "texels");
      for (std::uint64_t i = skip; i < texels.size(); ++i) {
        const std::uint64_t texel = texels[i];
        windows.Load(texel, pipeline.GetWindow());
        pipeline.CompressTexel(texel);
        cells.MarkProcessed(texel);
        ++texelsDone;
        ++sinceSnapshot;
        if (snapshotDue()) snapshot(stageIndex, i + 1);
        if (afterTexel) afterTexel(pipeline, texel);
        progress.Advance();
      }
    }
    StageResult s;
    s.name = stage.name;
    s.texels = texels.size() - skip;
    s.comparisons = comparisons() - comparisonsBefore;
    s.pruned = pipeline.PrunedPairs() - prunedBefore;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
      if (const auto* book = pipeline.GetNode(i).GetCodebook()) s.entries.emplace_back(pipeline.Layout().nodes[i].id, book->Rows());
    }
    std::string entries;
    for (const auto& [id, rows] : s.entries) entries += fmt::format(" {}={}", id, rows);
    log::Info("stage '{}': {} texels ({} order) in {:.2f} s ({:.4f} s per texel), {} comparisons ({} pruned); entries:{}",
              s.name, s.texels, ToString(stage.order), s.seconds, s.texels ? s.seconds / static_cast<double>(s.texels) : 0.0,
              s.comparisons, s.pruned, entries);
    if (report) report->AddPhaseSeconds("stage " + s.name, s.seconds);
    result.stages.push_back(s);
  }
  if (cells.Processed() != cells.Count()) {
    throw Error(fmt::format("{} of {} texels were not compressed by any stage: end the stages with texels=\"rest\"",
                            cells.Count() - cells.Processed(), cells.Count()));
  }
  for (std::uint64_t t = 0; t < cells.Count(); ++t) {
    if (pipeline.Materials().WriteCount(t) != 1) throw InternalError(fmt::format("texel {} was compressed {} times", t, pipeline.Materials().WriteCount(t)));
  }

  // Raw size convention: views x lights x width x height x channels x (1 byte LDR, 2 bytes HDR).
  const bool hdr = header.material.dynamicRange == DynamicRange::kHdr;
  std::uint64_t samplesPerTexel = 0;
  std::uint64_t sourceViews = config.sourceViews, sourceLights = config.sourceLights;
  if (config.sourceViews && config.sourceLights) {
    samplesPerTexel = config.sourceViews * config.sourceLights;
    result.rawBasis = fmt::format("views x lights = {} x {} from <RawSize>", config.sourceViews, config.sourceLights);
  } else if (header.sourceViews && header.sourceLights) {
    sourceViews = header.sourceViews;
    sourceLights = header.sourceLights;
    samplesPerTexel = std::uint64_t{header.sourceViews} * header.sourceLights;
    result.rawBasis = fmt::format("views x lights = {} x {} measured (from the onionBTF header)", header.sourceViews,
                                  header.sourceLights);
  } else {
    samplesPerTexel = header.discretization.ValuesPerChannel();
    result.rawBasis = fmt::format(
        "the onionBTF does not record its source's views x lights: the onion discretization's {} samples per texel "
        "stand in for them (set <RawSize views=\"..\" lights=\"..\"/> for the thesis' convention)",
        samplesPerTexel);
  }
  const auto postStart = std::chrono::steady_clock::now();
  format::CodeBtf code = BuildCodeBtf(pipeline, config.pipeline, header, config.codeBtf,
                                      sourceViews * sourceLights, result.codebooks);
  format::WriteCodeBtf(config.output, code);
  const double postSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - postStart).count();
  result.codeBtfBytes = format::CodeBtfFileBytes(code);
  result.rawBytes = samplesPerTexel * header.material.TexelCount() * header.material.Channels() * (hdr ? 2 : 1);
  result.ratio = static_cast<double>(result.rawBytes) / static_cast<double>(result.codeBtfBytes);
  log::Info("codebooks (postprocessing {}):\n{}", config.codeBtf.optimize ? "on" : "off", SizesTable(result.codebooks));
  log::Info("wrote {} ({} bytes); raw size {} bytes; compression ratio 1:{:.1f}", config.output, result.codeBtfBytes,
            result.rawBytes, result.ratio);
  log::Info("raw size basis: {}", result.rawBasis);
  LogModifierUse(pipeline);
  if (config.measureQuality) {
    const auto qualityStart = std::chrono::steady_clock::now();
    MeasureQuality(config.output, reader, result);
    log::Info("reconstruction quality (decoded codeBTF vs input, {:.2f} s): mean SSIM {:.5f}, RMSE {:.6g}, relative RMSE {:.5f}",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - qualityStart).count(), result.meanSsim,
              result.rmse, result.relativeRmse);
  }

  if (report) {
    report->AddPhaseSeconds("postprocess and write", postSeconds);
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& s : result.stages) {
      nlohmann::json entries = nlohmann::json::object();
      for (const auto& [id, rows] : s.entries) entries[id] = rows;
      stages.push_back({{"name", s.name}, {"texels", s.texels}, {"seconds", s.seconds},
                        {"seconds_per_texel", s.texels ? s.seconds / static_cast<double>(s.texels) : 0.0},
                        {"comparisons", s.comparisons},
                        {"pruned", s.pruned},
                        {"entries", entries}});
    }
    report->Set("stages", stages);
    report->Set("modifiers", ModifierUseJson(pipeline));
    report->Set("codebooks", SizesJson(result.codebooks));
    report->Set("output.file", config.output);
    report->Set("output.bytes", result.codeBtfBytes);
    report->Set("raw.bytes", result.rawBytes);
    report->Set("raw.basis", result.rawBasis);
    report->Set("compression_ratio", result.ratio);
    if (config.measureQuality) {
      report->Set("quality.mean_ssim", result.meanSsim);
      report->Set("quality.rmse", result.rmse);
      report->Set("quality.relative_rmse", result.relativeRmse);
    }
    report->Set("backend", backend.Name());
  }
  return result;
}

int Main(int argc, char** argv) {
  cli::Tool tool({.name = "compressor",
                  .summary = "MLVQ compression of an onionBTF into a codeBTF (thesis 6.3)",
                  .arguments = "IN.onionBTF OUT.codeBTF",
                  .configElement = "Compressor",
                  .usesOpenCL = true});
  std::string statePath, resumePath;
  tool.App().add_option("--state", statePath, "write stateBTF snapshots here (overrides <StateBTF target>)")->group("State");
  tool.App().add_option("--resume", resumePath, "continue the run this stateBTF snapshot belongs to (snapshots go on "
                        "into the same file unless --state names another)")->group("State");
  return tool.Run(argc, argv, [&](cli::RunContext& ctx) {
    CompressorConfig config = ReadCompressorConfig(ctx.ToolConfig(), ctx.Args());
    if (!statePath.empty()) config.state.target = statePath;
    if (!resumePath.empty()) {
      config.state.resume = resumePath;
      if (config.state.target.empty()) config.state.target = resumePath;
    }
    config.device = opencl::ApplyDeviceOverrides(config.device, ctx.Options().platform, ctx.Options().device);
    CheckConfig(config);
    ctx.FinishConfig();
    std::unique_ptr<opencl::Context> context;
    std::unique_ptr<Backend> backend;
    if (config.compute.useOpenCL) {
      try {
        context = std::make_unique<opencl::Context>(config.device);
        backend = MakeOpenCLBackend(*context, config.compute.minWork);
      } catch (const Error& e) {
        // OpenCL failure is not fatal: the C++ references do the same work.
        log::Warn("OpenCL is not available ({}); running the C++ reference backend", e.what());
        backend.reset();
      }
    }
    if (!backend) backend = std::make_unique<CpuBackend>();
    Compress(config, *backend, &ctx.GetReport());
  });
}

}  // namespace btf::compress
