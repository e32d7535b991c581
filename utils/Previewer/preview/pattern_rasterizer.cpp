// Pattern rasterizer: coordinates that reproduce the data's own layout, so an image of a sampler
// over them can be compared value for value with the stored samples.
#include "preview/pattern_rasterizer.h"

#include "btfcut/errors.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/geometry/onion_slices.h"

#include <filesystem>

namespace btf::preview {
namespace {

glm::vec3 Vec(const geometry::Spherical& s) { return glm::vec3(geometry::SphericalToCartesian(s)); }

double Deg(double radians) { return radians * 180.0 / geometry::kPi; }

}  // namespace

PatternRasterizer::PatternRasterizer(const TexelsPattern& pattern, TextureInfo texture)
    : width_(texture.width), height_(texture.height), geometry_("texels"), texture_(texture) {
  if (pattern.pairs.empty()) throw Error("the texels pattern needs at least one <Directions> pair");
  for (const auto& p : pattern.pairs) {
    pairs_.push_back({Vec(p.view), Vec(p.light)});
    labels_.push_back(fmt::format("view {:.0f}/{:.0f} light {:.0f}/{:.0f}", Deg(p.view.elevation), Deg(p.view.azimuth),
                                  Deg(p.light.elevation), Deg(p.light.azimuth)));
  }
}

PatternRasterizer::PatternRasterizer(const AngularPattern& pattern, TextureInfo texture)
    : geometry_("angular"), texture_(texture), texels_(pattern.texels), cellSize_(pattern.cellSize) {
  if (pattern.texels.empty()) throw Error("the angular pattern needs at least one <Texel>");
  const std::string ext = std::filesystem::path(pattern.file).extension().string();
  if (ext == ".tempBTF") {
    const format::TempBtfHeader header = format::TempBtfReader(pattern.file).Header();
    rows_ = static_cast<int>(header.views.size());
    columns_ = static_cast<int>(header.lights.size());
    for (const auto& v : header.views)
      for (const auto& l : header.lights) cells_.push_back({Vec(v), Vec(l)});
  } else if (ext == ".onionBTF") {
    const format::OnionBtfHeader header = format::OnionBtfReader(pattern.file).Header();
    const auto& d = header.discretization;
    rows_ = static_cast<int>(d.viewAzimuths.size() * d.viewElevations.size());
    columns_ = static_cast<int>(d.alphas.size() * d.betas.size());
    for (double az : d.viewAzimuths)
      for (double el : d.viewElevations)
        for (double a : d.alphas)
          for (double b : d.betas)
            cells_.push_back({Vec({el, az}), glm::vec3(geometry::OnionSlicesToLight(az, {a, b}))});
  } else {
    throw Error(fmt::format("{}: the angular pattern lays out a .tempBTF or .onionBTF file", pattern.file));
  }
  if (static_cast<long>(columns_) * cellSize_ > 16384 || static_cast<long>(rows_) * cellSize_ > 16384)
    throw Error(fmt::format("{}: a {}x{} angular layout with cells of {} pixels is too large", pattern.file, columns_,
                            rows_, cellSize_));
  width_ = columns_ * cellSize_;
  height_ = rows_ * cellSize_;
  for (const auto& t : texels_) {
    if (t.x < 0 || t.y < 0 || t.x >= texture.width || t.y >= texture.height)
      throw Error(fmt::format("texel ({}, {}) is outside the {}x{} texture", t.x, t.y, texture.width, texture.height));
    labels_.push_back(fmt::format("texel {} {}", t.x, t.y));
  }
}

LightPass PatternRasterizer::Pass(int subImage, int /*pass*/) {
  LightPass out;
  out.label = "pattern";
  out.raster.Resize(width_, height_);
  for (int j = 0; j < height_; ++j) {
    for (int i = 0; i < width_; ++i) {
      const std::size_t p = static_cast<std::size_t>(j) * width_ + i;
      BtfCoordinate& c = out.raster.coords[p];
      if (geometry_ == "texels") {
        c.x = static_cast<float>(i) + 0.5f;
        c.y = static_cast<float>(j) + 0.5f;
        c.view = pairs_[subImage].view;
        c.light = pairs_[subImage].light;
      } else {
        const auto& t = texels_[subImage];
        c.x = static_cast<float>(t.x) + 0.5f;
        c.y = static_cast<float>(t.y) + 0.5f;
        const Cell& cell = cells_[static_cast<std::size_t>(j / cellSize_) * columns_ + i / cellSize_];
        c.view = cell.view;
        c.light = cell.light;
      }
      out.raster.valid[p] = 1;
    }
  }
  return out;
}

}  // namespace btf::preview
