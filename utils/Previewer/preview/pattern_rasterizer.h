// The Pattern rasterizer (thesis 6.5.2.1) in its data-layout forms: the whole texel grid at given
// (view, light) pairs, and one texel's full angular data laid out as an image.
#pragma once

#include "btfcut/geometry/coordinates.h"
#include "preview/rasterizer.h"

#include <string>
#include <vector>

namespace btf::preview {

// kTexels: one sub-image per (view, light) pair, width x height of the texture, pixel (i, j) =
// texel centre (i + 0.5, j + 0.5): what a measured image of the BTF at those directions shows.
struct TexelsPattern {
  struct Pair {
    geometry::Spherical view;
    geometry::Spherical light;
  };
  std::vector<Pair> pairs;
};

// kAngular: one sub-image per texel; each cell (cellSize^2 pixels) is one stored direction pair,
// so an image is the texel's record as the file holds it.
//   from a tempBTF: rows = measured views, columns = measured lights;
//   from an onionBTF: rows = (view azimuth, view elevation), columns = (alpha, beta), both in file
//   order, each cell exactly on a grid node.
struct AngularPattern {
  std::string file;  // .tempBTF or .onionBTF (by extension) whose directions to lay out
  struct Texel {
    int x = 0;
    int y = 0;
  };
  std::vector<Texel> texels;
  int cellSize = 4;
};

class PatternRasterizer : public Rasterizer {
 public:
  PatternRasterizer(const TexelsPattern& pattern, TextureInfo texture);
  PatternRasterizer(const AngularPattern& pattern, TextureInfo texture);
  std::string Name() const override { return "pattern"; }
  int Width() const override { return width_; }
  int Height() const override { return height_; }
  int SubImageCount() const override { return static_cast<int>(labels_.size()); }
  std::vector<std::string> SubImageLabels() const override { return labels_; }
  int PassCount(int /*subImage*/) const override { return 1; }
  LightPass Pass(int subImage, int pass) override;
  RasterEffects Effects() const override { return {.geometry = geometry_}; }

 private:
  struct Cell {
    glm::vec3 view;
    glm::vec3 light;
  };
  int width_ = 0, height_ = 0;
  std::string geometry_;
  std::vector<std::string> labels_;
  TextureInfo texture_;
  // texels: one direction pair per sub-image; angular: rows x columns cells, one texel per sub-image
  std::vector<Cell> pairs_;
  std::vector<AngularPattern::Texel> texels_;
  int rows_ = 0, columns_ = 0, cellSize_ = 1;
  std::vector<Cell> cells_;
};

}  // namespace btf::preview
