// Compare: two renders of the same scene list, tiled alike, written as PNG (tone-mapped) and EXR
// (linear), then compared on the PNG values the way RunQuality compares any two images.
#include "preview/compare.h"

#include "btfcut/errors.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/image/image_file.h"
#include "btfcut/log.h"
#include "btfcut/quality/image_quality.h"
#include "preview/output.h"
#include "preview/previewer.h"
#include "preview/scene_rasterizer.h"

#include <chrono>
#include <cmath>
#include <filesystem>

namespace btf::preview {
namespace {

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SamplerConfig OriginalSampler(const CompareConfig& config, std::string& kind) {
  const format::Kind k = format::DetectKind(config.original);
  const bool bilinear = config.interpolation == eval::Interpolation::kFull6D;
  const bool nearest = config.interpolation == eval::Interpolation::kNearest;
  if (k == format::Kind::kTempBtf) {
    kind = "tempBTF";
    TempBtfSamplerOptions o;
    o.file = config.original;
    o.spatial = bilinear ? SpatialFilter::kBilinear : SpatialFilter::kNearest;
    o.directions = nearest ? DirectionFilter::kNearest : DirectionFilter::kShepard;
    // The same fade as the codeBTF sampler's, so both images attenuate grazing light alike.
    o.fadeAboveElevation = OnionBtfSamplerOptions::kDefaultFadeDeg * geometry::kPi / 180.0;
    return o;
  }
  if (k == format::Kind::kOnionBtf) {
    kind = "onionBTF";
    OnionBtfSamplerOptions o;
    o.file = config.original;
    o.spatial = bilinear ? SpatialFilter::kBilinear : SpatialFilter::kNearest;
    o.angular = nearest ? OnionFilter::kNearest : OnionFilter::kMultilinear;
    return o;
  }
  throw Error(
      fmt::format("{} is a {}; the original must be a tempBTF or an onionBTF", config.original, format::KindName(k)));
}

// Every scene through the sampler; sub-images of all scenes in one result, in order.
RenderResult RenderScenes(const CompareConfig& config, Sampler& sampler, const RenderOptions& options) {
  RenderResult all;
  for (const Scene& scene : config.scenes) {
    SceneRasterizer rasterizer(scene, sampler.Info().texture);
    RenderResult r = Render(rasterizer, sampler, options);
    all.width = r.width;
    all.height = r.height;
    all.channelNames = r.channelNames;
    for (auto& s : r.subImages) all.subImages.push_back(std::move(s));
    all.stats.passes += r.stats.passes;
    all.stats.passesSkipped += r.stats.passesSkipped;
    all.stats.evaluations += r.stats.evaluations;
    all.stats.belowHorizon += r.stats.belowHorizon;
    all.stats.faded += r.stats.faded;
    all.stats.rasterSeconds += r.stats.rasterSeconds;
    all.stats.sampleSeconds += r.stats.sampleSeconds;
  }
  return all;
}

void WriteLinearDifference(const std::string& path, const image::FloatImage& a, const image::FloatImage& b,
                           float scale) {
  const std::vector<float> diff = quality::AbsoluteDifference(a.pixels, b.pixels, scale);
  image::Write(path, a.spec.width, a.spec.height, a.spec.channels, image::PixelType::kF32,
               std::as_bytes(std::span(diff)));
}

void ReportStats(cli::Report& report, const std::string& prefix, const RenderStats& s, double seconds) {
  report.Set(prefix + ".evaluations", s.evaluations);
  report.Set(prefix + ".passes", s.passes);
  report.Set(prefix + ".sampleSeconds", s.sampleSeconds);
  report.Set(prefix + ".seconds", seconds);
  report.Set(prefix + ".evaluationsPerSecond", s.EvaluationsPerSecond());
}

}  // namespace

CompareResult RunCompare(const CompareConfig& config, const RenderOptions& render,
                         const std::optional<std::string>& platform, const std::optional<std::string>& device,
                         cli::Report* report) {
  if (format::DetectKind(config.compressed) != format::Kind::kCodeBtf)
    throw Error(fmt::format("{} is not a codeBTF", config.compressed));
  std::filesystem::create_directories(config.outDir);
  const std::filesystem::path dir(config.outDir);
  const auto file = [&](const char* name) { return (dir / name).string(); };
  CompareResult result;

  auto start = std::chrono::steady_clock::now();
  RenderResult original;
  std::string originalDescription;
  TextureInfo originalTexture;
  {
    const std::unique_ptr<Sampler> sampler = MakeSampler(OriginalSampler(config, result.originalKind));
    original = RenderScenes(config, *sampler, render);
    originalDescription = sampler->Describe();
    originalTexture = sampler->Info().texture;
  }
  result.originalSeconds = Since(start);
  result.original = original.stats;

  start = std::chrono::steady_clock::now();
  CodeBtfSamplerOptions codeOptions;
  codeOptions.file = config.compressed;
  codeOptions.interpolation = config.interpolation;
  codeOptions.backend = config.backend;
  codeOptions.platform = platform.value_or("");
  codeOptions.device = device.value_or("");
  CodeBtfSampler code(codeOptions);
  // The mapping is in texels of each sampler's material: different sizes would tile differently.
  if (code.Info().texture.width != originalTexture.width || code.Info().texture.height != originalTexture.height)
    throw Error(fmt::format("{} has {}x{} texels, {} has {}x{}", config.original, originalTexture.width,
                            originalTexture.height, config.compressed, code.Info().texture.width,
                            code.Info().texture.height));
  const RenderResult compressed = RenderScenes(config, code, render);
  result.compressedSeconds = Since(start);
  result.compressed = compressed.stats;
  result.evaluatorQueries = code.EvaluatorQueries();
  result.evaluatorSeconds = code.EvaluatorSecondsWithoutBuild();
  result.usedOpenCL = code.UsesOpenCL();
  if (original.channelNames.size() != compressed.channelNames.size())
    throw Error(fmt::format("{} has {} channels, {} has {}", config.original, original.channelNames.size(),
                            config.compressed, compressed.channelNames.size()));

  OutputOptions out;
  out.exposure = config.exposure;
  out.columns = config.columns;
  out.png = file("original.png");
  out.exr = file("original.exr");
  WriteOutputs(original, out);
  out.png = file("compressed.png");
  out.exr = file("compressed.exr");
  WriteOutputs(compressed, out);

  // MSSIM / PSNR on the displayed images (what a viewer sees and what Table 8.3 compares), with
  // difference.png = |a - b| x 4 of those values (Appendix B).
  QualityConfig q;
  q.reference = file("original.png");
  q.test = file("compressed.png");
  q.dynamicRange = 1.0;
  q.difference = file("difference.png");
  q.differenceScale = config.differenceScale;
  const QualityResult display = RunQuality(q, report);
  result.mssim = display.mssim;
  result.psnr = display.psnr;
  result.rmse = display.rmse;
  const image::FloatImage a = image::ReadFloat(file("original.exr"));
  const image::FloatImage b = image::ReadFloat(file("compressed.exr"));
  WriteLinearDifference(file("difference.exr"), a, b, config.differenceScale);
  result.linearRmse = quality::Rmse(a.pixels, b.pixels);

  const double evaluatorRate = code.EvaluationsPerSecond();  // without the one-time program builds
  log::Info(
      "original ({}): {} evaluations, {:.2f} s; compressed (codeBTF, {}, {}): {} evaluations, {:.2f} s, Evaluator "
      "{:.3g} evaluations/s",
      result.originalKind, result.original.evaluations, result.originalSeconds, InterpolationName(config.interpolation),
      result.usedOpenCL ? "OpenCL" : "C++", result.compressed.evaluations, result.compressedSeconds, evaluatorRate);
  log::Info("compare: MSSIM {:.6f}, PSNR {:.3f} dB (tone-mapped images), linear RMSE {:.6g}; images in {}",
            result.mssim, result.psnr, result.linearRmse, config.outDir);
  if (report) {
    report->Set("compare.original", config.original);
    report->Set("compare.originalKind", result.originalKind);
    report->Set("compare.originalSampler", originalDescription);
    report->Set("compare.compressed", config.compressed);
    report->Set("compare.compressedSampler", code.Describe());
    report->Set("compare.interpolation", InterpolationName(config.interpolation));
    report->Set("compare.backend", result.usedOpenCL ? "opencl" : "cpu");
    report->Set("compare.mssim", result.mssim);
    report->Set("compare.psnr", std::isfinite(result.psnr) ? nlohmann::json(result.psnr) : nlohmann::json("inf"));
    report->Set("compare.rmse", result.rmse);
    report->Set("compare.linearRmse", result.linearRmse);
    report->Set("compare.differenceScale", config.differenceScale);
    report->Set("image.width", original.width);
    report->Set("image.height", original.height);
    report->Set("image.subImages", original.subImages.size());
    ReportStats(*report, "render.original", result.original, result.originalSeconds);
    ReportStats(*report, "render.compressed", result.compressed, result.compressedSeconds);
    report->Set("evaluator.queries", result.evaluatorQueries);
    report->Set("evaluator.seconds", result.evaluatorSeconds);
    report->Set("evaluator.evaluationsPerSecond", evaluatorRate);
    report->Set("evaluator.loadSeconds", code.LoadSeconds());
    report->Set("evaluator.buildSeconds", code.BuildSeconds());
    for (const char* name :
         {"original.png", "compressed.png", "difference.png", "original.exr", "compressed.exr", "difference.exr"})
      report->Set(fmt::format("output.{}", std::string(name).replace(std::string(name).find('.'), 1, "_")), file(name));
    report->AddPhaseSeconds("original", result.originalSeconds);
    report->AddPhaseSeconds("compressed", result.compressedSeconds);
  }
  return result;
}

}  // namespace btf::preview
