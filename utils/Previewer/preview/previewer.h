// The `previewer` tool (thesis 6.5.2): builds the configured rasterizer and sampler, renders,
// writes the images and reports what it evaluated and how long it took; or compares two images.
#pragma once

#include "btfcut/cli/report.h"
#include "preview/previewer_config.h"

#include <memory>

namespace btf::preview {

std::unique_ptr<Sampler> MakeSampler(const SamplerConfig& config);
std::unique_ptr<Rasterizer> MakeRasterizer(const RasterizerConfig& config, TextureInfo texture);

// Renders and writes the outputs; fills `report` (may be null) with effects, counts and times.
RenderResult RunPreviewer(const PreviewerConfig& config, cli::Report* report);

struct QualityResult {
  double mssim = 0.0;  // on luminance
  double psnr = 0.0;   // dB over all channels
  double rmse = 0.0;
};
QualityResult RunQuality(const QualityConfig& config, cli::Report* report);

int Main(int argc, char** argv);

}  // namespace btf::preview
