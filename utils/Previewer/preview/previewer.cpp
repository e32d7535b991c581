// Previewer front end: config -> objects -> render -> images + report. Also the image comparison
// path (<Quality>), so MSSIM/PSNR are one command away for any two images.
#include "preview/previewer.h"

#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"
#include "btfcut/log.h"
#include "btfcut/quality/image_quality.h"
#include "preview/compare.h"
#include "preview/file_rasterizer.h"
#include "preview/opengl_rasterizer.h"
#include "preview/scene_rasterizer.h"

#include <chrono>
#include <cmath>

namespace btf::preview {

std::unique_ptr<Sampler> MakeSampler(const SamplerConfig& config) {
  return std::visit(
      [](const auto& o) -> std::unique_ptr<Sampler> {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, TempBtfSamplerOptions>)
          return std::make_unique<TempBtfSampler>(o);
        else if constexpr (std::is_same_v<T, OnionBtfSamplerOptions>)
          return std::make_unique<OnionBtfSampler>(o);
        else if constexpr (std::is_same_v<T, DebugSamplerOptions>)
          return std::make_unique<DebugSampler>(o);
        else if constexpr (std::is_same_v<T, CodeBtfSamplerOptions>)
          return std::make_unique<CodeBtfSampler>(o);
        else
          return std::make_unique<DumpSampler>(o);
      },
      config);
}

std::unique_ptr<Rasterizer> MakeRasterizer(const RasterizerConfig& config, TextureInfo texture) {
  return std::visit(
      [&](const auto& o) -> std::unique_ptr<Rasterizer> {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, Scene>)
          return std::make_unique<SceneRasterizer>(o, texture);
        else if constexpr (std::is_same_v<T, FileRasterConfig>)
          return std::make_unique<FileRasterizer>(o.file);
        else if constexpr (std::is_same_v<T, OpenGlSceneConfig>)
          return MakeOpenGlRasterizer(o.scene, texture);
        else
          return std::make_unique<PatternRasterizer>(o, texture);
      },
      config);
}

RenderResult RunPreviewer(const PreviewerConfig& config, cli::Report* report) {
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<Sampler> sampler = MakeSampler(config.sampler);
  const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::unique_ptr<Rasterizer> rasterizer = MakeRasterizer(config.rasterizer, sampler->Info().texture);
  RenderResult result = Render(*rasterizer, *sampler, config.render);
  const auto writeStart = std::chrono::steady_clock::now();
  if (!config.output.png.empty() || !config.output.exr.empty()) WriteOutputs(result, config.output);
  const double writeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();
  const RenderStats& s = result.stats;
  const RasterEffects effects = rasterizer->Effects();
  log::Info("{} sub-image(s) of {}x{}: {} passes ({} skipped), {} evaluations in {:.3f} s ({:.3g} evaluations/s), {}",
            result.subImages.size(), result.width, result.height, s.passes, s.passesSkipped, s.evaluations,
            s.sampleSeconds, s.EvaluationsPerSecond(), sampler->Describe());
  if (report) {
    report->Set("sampler.type", sampler->Info().name);
    report->Set("sampler.description", sampler->Describe());
    report->Set("sampler.channels", sampler->Info().channelNames);
    report->Set("sampler.foreshortening",
                sampler->Info().foreshortening == Foreshortening::kIncluded ? "included" : "excluded");
    report->Set("sampler.fadeAboveDeg", sampler->Info().fadeAboveElevation * 180.0 / geometry::kPi);
    report->Set("rasterizer.type", rasterizer->Name());
    report->Set("effects.geometry", effects.geometry);
    report->Set("effects.directionalLights", effects.directionalLights);
    report->Set("effects.environmentMap", effects.environmentMap);
    report->Set("effects.environmentLights", effects.environmentLights);
    report->Set("image.width", result.width);
    report->Set("image.height", result.height);
    report->Set("image.subImages", result.subImages.size());
    report->Set("render.passes", s.passes);
    report->Set("render.passesSkipped", s.passesSkipped);
    report->Set("render.evaluations", s.evaluations);
    report->Set("render.belowHorizon", s.belowHorizon);
    report->Set("render.faded", s.faded);
    report->Set("render.evaluationsPerSecond", s.EvaluationsPerSecond());
    report->AddPhaseSeconds("load", loadSeconds);
    report->AddPhaseSeconds("rasterize", s.rasterSeconds);
    report->AddPhaseSeconds("sample", s.sampleSeconds);
    report->AddPhaseSeconds("write", writeSeconds);
    if (const auto* scene = dynamic_cast<const SceneRasterizer*>(rasterizer.get())) {
      report->Set("render.castSeconds", scene->CastSeconds());
      report->Set("render.environmentSeconds", scene->EnvironmentSeconds());
    }
    if (const auto* opengl = dynamic_cast<const OpenGlRasterizer*>(rasterizer.get())) {
      report->Set("render.castSeconds", opengl->CastSeconds());
      report->Set("render.environmentSeconds", opengl->EnvironmentSeconds());
      report->Set("render.openglDriver", opengl->DriverDescription());
    }
    if (const auto* code = dynamic_cast<const CodeBtfSampler*>(sampler.get())) {
      report->Set("evaluator.queries", code->EvaluatorQueries());
      report->Set("evaluator.seconds", code->EvaluatorSeconds());
      report->Set("evaluator.evaluationsPerSecond", code->EvaluationsPerSecond());  // program builds excluded
      report->Set("evaluator.backend", code->UsesOpenCL() ? "opencl" : "cpu");
      report->Set("evaluator.loadSeconds", code->LoadSeconds());
      report->Set("evaluator.buildSeconds", code->BuildSeconds());
    }
    if (!config.output.png.empty()) report->Set("output.png", config.output.png);
    if (!config.output.exr.empty()) report->Set("output.exr", config.output.exr);
  }
  return result;
}

QualityResult RunQuality(const QualityConfig& config, cli::Report* report) {
  const image::FloatImage a = image::ReadFloat(config.reference);
  const image::FloatImage b = image::ReadFloat(config.test);
  if (a.spec.width != b.spec.width || a.spec.height != b.spec.height || a.spec.channels != b.spec.channels)
    throw Error(fmt::format("{} ({}x{}x{}) and {} ({}x{}x{}) differ in size", config.reference, a.spec.width,
                            a.spec.height, a.spec.channels, config.test, b.spec.width, b.spec.height, b.spec.channels));
  quality::SsimOptions options;
  options.dynamicRange = config.dynamicRange;
  QualityResult r;
  r.mssim = quality::Mssim(quality::Luminance(a.pixels, a.spec.width, a.spec.height, a.spec.channels),
                           quality::Luminance(b.pixels, b.spec.width, b.spec.height, b.spec.channels), options);
  r.psnr = quality::Psnr(a.pixels, b.pixels, config.dynamicRange);
  r.rmse = quality::Rmse(a.pixels, b.pixels);
  if (!config.difference.empty()) {
    const std::vector<float> diff = quality::AbsoluteDifference(a.pixels, b.pixels, config.differenceScale);
    const bool exr = config.difference.ends_with(".exr");
    if (exr) {
      image::Write(config.difference, a.spec.width, a.spec.height, a.spec.channels, image::PixelType::kF32,
                   std::as_bytes(std::span(diff)));
    } else {
      std::vector<std::uint8_t> bytes(diff.size());
      for (std::size_t i = 0; i < diff.size(); ++i)
        bytes[i] = static_cast<std::uint8_t>(
            std::lround(std::clamp(static_cast<double>(diff[i]) / config.dynamicRange, 0.0, 1.0) * 255.0));
      image::Write(config.difference, a.spec.width, a.spec.height, a.spec.channels, image::PixelType::kU8,
                   std::as_bytes(std::span(bytes)));
    }
  }
  log::Info("MSSIM {:.6f} (luminance, L = {}), PSNR {:.3f} dB, RMSE {:.6g}", r.mssim, config.dynamicRange, r.psnr,
            r.rmse);
  if (report) {
    report->Set("quality.mssim", r.mssim);
    report->Set("quality.psnr", std::isfinite(r.psnr) ? nlohmann::json(r.psnr) : nlohmann::json("inf"));
    report->Set("quality.rmse", r.rmse);
    report->Set("quality.dynamicRange", config.dynamicRange);
  }
  std::printf("mssim %.6f\npsnr %.4f\nrmse %.6g\n", r.mssim, r.psnr, r.rmse);
  return r;
}

int Main(int argc, char** argv) {
  cli::Tool tool(cli::ToolSpec{
      .name = "previewer",
      .summary = "Renders preview images of tempBTF / onionBTF / codeBTF data (rasterizer + sampler), compares an "
                 "original with its "
                 "codeBTF (compare.xml), or compares two images (MSSIM, PSNR).",
      .arguments = "[ARGS] (as the config uses them: BTFCUT_ARG1, ...)",
      .configElement = "Previewer",
      .usesOpenCL = true,  // --platform / --device for the codeBTF sampler (the Evaluator)
  });
  return tool.Run(argc, argv, [](cli::RunContext& context) {
    PreviewerConfig config = ParsePreviewerConfig(context.ToolConfig());
    context.FinishConfig();
    const auto& platform = context.Options().platform;
    const auto& device = context.Options().device;
    if (auto* code = std::get_if<CodeBtfSamplerOptions>(&config.sampler)) {
      if (platform) code->platform = *platform;
      if (device) code->device = *device;
    }
    if (config.compare) {
      RunCompare(*config.compare, config.render, platform, device, &context.GetReport());
    } else if (config.quality) {
      RunQuality(*config.quality, &context.GetReport());
    } else {
      RunPreviewer(config, &context.GetReport());
    }
  });
}

}  // namespace btf::preview
