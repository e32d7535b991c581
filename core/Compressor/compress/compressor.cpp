// The Compressor run: configuration checks first, then stage by stage over the cell queue, then
// postprocessing, the codeBTF and the report (ratio convention of the thesis' tables).
#include "compress/compressor.h"

#include "compress/cells.h"
#include "compress/pipeline.h"
#include "compress/window.h"
#include "btfcut/cli/progress.h"
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/log.h"
#include "btfcut/opencl/context.h"

#include <chrono>

namespace btf::compress {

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
  for (const StageConfig& stage : config.stages) {
    pipeline.ApplyStage(stage);
    const std::vector<std::uint64_t> texels = queue.Fill(cells, stage);
    const auto start = std::chrono::steady_clock::now();
    {
      cli::Progress progress("stage " + stage.name, texels.size(), "texels");
      for (std::uint64_t texel : texels) {
        windows.Load(texel, pipeline.GetWindow());
        pipeline.CompressTexel(texel);
        cells.MarkProcessed(texel);
        if (afterTexel) afterTexel(pipeline, texel);
        progress.Advance();
      }
    }
    StageResult s;
    s.name = stage.name;
    s.texels = texels.size();
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
      if (const auto* book = pipeline.GetNode(i).GetCodebook()) s.entries.emplace_back(pipeline.Layout().nodes[i].id, book->Rows());
    }
    std::string entries;
    for (const auto& [id, rows] : s.entries) entries += fmt::format(" {}={}", id, rows);
    log::Info("stage '{}': {} texels ({} order) in {:.2f} s ({:.4f} s per texel); entries:{}", s.name, s.texels,
              ToString(stage.order), s.seconds, s.texels ? s.seconds / static_cast<double>(s.texels) : 0.0, entries);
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

  if (report) {
    report->AddPhaseSeconds("postprocess and write", postSeconds);
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& s : result.stages) {
      nlohmann::json entries = nlohmann::json::object();
      for (const auto& [id, rows] : s.entries) entries[id] = rows;
      stages.push_back({{"name", s.name}, {"texels", s.texels}, {"seconds", s.seconds},
                        {"seconds_per_texel", s.texels ? s.seconds / static_cast<double>(s.texels) : 0.0},
                        {"entries", entries}});
    }
    report->Set("stages", stages);
    report->Set("codebooks", SizesJson(result.codebooks));
    report->Set("output.file", config.output);
    report->Set("output.bytes", result.codeBtfBytes);
    report->Set("raw.bytes", result.rawBytes);
    report->Set("raw.basis", result.rawBasis);
    report->Set("compression_ratio", result.ratio);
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
  return tool.Run(argc, argv, [&](cli::RunContext& ctx) {
    CompressorConfig config = ReadCompressorConfig(ctx.ToolConfig(), ctx.Args());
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
