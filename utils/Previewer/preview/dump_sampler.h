// The Dump sampler (thesis 6.5.2.2): evaluates nothing, stores every pass it is shown as a
// coordinate raster file for the File rasterizer. Its image is black.
#pragma once

#include "preview/raster_file.h"
#include "preview/sampler.h"

#include <memory>
#include <string>
#include <vector>

namespace btf::preview {

struct DumpSamplerOptions {
  std::string file;
  TextureInfo texture;  // the texel grid the rasterizer maps (no data to take it from)
};

class DumpSampler : public Sampler {
 public:
  explicit DumpSampler(DumpSamplerOptions options);
  const SamplerInfo& Info() const override { return info_; }
  void Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const override;
  // Opens the file at the first pass: its header needs the sub-image layout (Prepare()).
  void Prepare(int width, int height, std::vector<std::string> labels, std::vector<int> passCounts);
  void ObservePass(int subImage, int pass, const LightPass& lightPass) override;
  void Finish() override;
  std::string Describe() const override { return "dump to " + options_.file; }

 private:
  DumpSamplerOptions options_;
  SamplerInfo info_;
  std::unique_ptr<RasterFileWriter> writer_;
};

}  // namespace btf::preview
