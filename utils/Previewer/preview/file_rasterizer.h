// The File rasterizer (thesis 6.5.2.1): replays a coordinate raster file written by the Dump
// sampler, pass by pass, so a scene set up once can be rendered with any sampler later.
#pragma once

#include "preview/raster_file.h"
#include "preview/rasterizer.h"

namespace btf::preview {

class FileRasterizer : public Rasterizer {
 public:
  explicit FileRasterizer(const std::string& path) : reader_(path) {}
  std::string Name() const override { return "file"; }
  int Width() const override { return reader_.Width(); }
  int Height() const override { return reader_.Height(); }
  int SubImageCount() const override { return static_cast<int>(reader_.SubImageLabels().size()); }
  std::vector<std::string> SubImageLabels() const override { return reader_.SubImageLabels(); }
  int PassCount(int subImage) const override { return reader_.PassCount(subImage); }
  LightPass Pass(int subImage, int pass) override { return reader_.ReadPass(subImage, pass); }
  RasterEffects Effects() const override { return {.geometry = "file"}; }

 private:
  RasterFileReader reader_;
};

}  // namespace btf::preview
