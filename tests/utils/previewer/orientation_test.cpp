// On-screen orientation of the texture: with the default mapping (TextureOrientation::kImage) a
// plane seen from above shows texel row 0 at the top and column 0 at the left, as the data sets'
// images show the material, and the lighting the sampler sees agrees with that picture.
#include "preview/data_samplers.h"
#include "preview/renderer.h"
#include "preview/scene_rasterizer.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf::preview {
namespace {

// Straight above the plane, screen up = world +y, so screen right = world +x.
Scene TopView(TextureOrientation orientation, geometry::Spherical light) {
  Scene s;
  s.width = s.height = 64;
  s.cameras.push_back({"top", {0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 40.0});
  s.object.type = ObjectType::kPlane;
  s.object.size = 2;
  s.mapping.tiling = Tiling::kOnce;
  s.mapping.orientation = orientation;
  s.lightings.push_back({"light", {{light, 1.0, {1, 1, 1}}}, std::nullopt});
  return s;
}

// 4 x 4 texels, value 0.1 + 0.01 * (4 * row + column): no symmetry maps the pattern onto itself.
std::string AsymmetricOnion(const btf::test::TempDir& dir) {
  const std::string path = dir.File("pattern.onionBTF");
  const format::OnionDiscretization grid{{0.0, 3.0}, {0.0, 1.2}, {-1.5, 0.0, 1.5}, {-1.5, 0.0, 1.5}};
  test::WriteOnionBtf(path, 4, 4, 1, grid,
                      [](std::size_t t, std::size_t, std::size_t, std::size_t, std::size_t, std::uint32_t) {
                        return 0.1f + 0.01f * static_cast<float>(t);
                      });
  return path;
}

// The texel a rendered pixel shows, from its value.
int TexelOf(float value) { return static_cast<int>(std::lround((value - 0.1f) / 0.01f)); }

TEST(TextureOrientation, RowZeroIsAtTheTopAndColumnZeroAtTheLeft) {
  btf::test::TempDir dir;
  OnionBtfSamplerOptions o;
  o.file = AsymmetricOnion(dir);
  OnionBtfSampler sampler(o);
  SceneRasterizer rasterizer(TopView(TextureOrientation::kImage, {0, 0}), sampler.Info().texture);
  const RenderResult r = Render(rasterizer, sampler, RenderOptions{});
  const std::vector<float>& px = r.subImages[0].pixels;
  // Pixel (row, column) at the centre of texel (ty, tx): the plane spans rows and columns
  // 32 +- 32 / tan(20 deg) / 3 * 1 = 32 +- 29.3 pixels.
  const auto pixelOf = [](int t) {
    return static_cast<int>(32.0 + (-1.0 + (t + 0.5) / 2.0) * 32.0 / (3.0 * std::tan(20.0 * geometry::kPi / 180.0)));
  };
  for (int ty = 0; ty < 4; ++ty) {
    for (int tx = 0; tx < 4; ++tx) {
      const std::size_t p = static_cast<std::size_t>(pixelOf(ty)) * 64 + static_cast<std::size_t>(pixelOf(tx));
      ASSERT_TRUE(r.subImages[0].mask[p]);
      EXPECT_EQ(TexelOf(px[p]), 4 * ty + tx) << "texel row " << ty << " column " << tx;
    }
  }
}

TEST(TextureOrientation, FrameOrientationKeepsTheLibraryFrameOnScreen) {
  btf::test::TempDir dir;
  OnionBtfSamplerOptions o;
  o.file = AsymmetricOnion(dir);
  OnionBtfSampler sampler(o);
  SceneRasterizer rasterizer(TopView(TextureOrientation::kFrame, {0, 0}), sampler.Info().texture);
  const LightPass pass = rasterizer.Pass(0, 0);
  // Row 0 at the bottom of the screen: the earlier behaviour, still available as orientation="frame".
  const BtfCoordinate& top = pass.raster.coords[8 * 64 + 8];
  const BtfCoordinate& bottom = pass.raster.coords[56 * 64 + 8];
  EXPECT_GT(top.y, 3.0f);
  EXPECT_LT(bottom.y, 1.0f);
  EXPECT_LT(top.x, 1.0f);
}

// The local frame follows the texture: y along increasing rows, which now run down the screen, so
// a light from the top of the screen (world +y) lies towards row 0 (local y < 0), one from the
// right towards the last column (local x > 0); the view from straight above is the normal.
TEST(TextureOrientation, LightDirectionsFollowTheTextureOnScreen) {
  const double elevation = 60.0 * geometry::kPi / 180.0;
  for (const auto& [azimuthDeg, wantX, wantY] :
       {std::tuple{90.0, 0.0, -1.0}, std::tuple{0.0, 1.0, 0.0}, std::tuple{270.0, 0.0, 1.0}}) {
    SceneRasterizer rasterizer(TopView(TextureOrientation::kImage, {elevation, azimuthDeg * geometry::kPi / 180.0}),
                               {4, 4});
    const LightPass pass = rasterizer.Pass(0, 0);
    const BtfCoordinate& c = pass.raster.coords[32 * 64 + 32];
    ASSERT_TRUE(pass.raster.valid[32 * 64 + 32]);
    EXPECT_NEAR(c.light.x, wantX * std::sin(elevation), 1e-5) << azimuthDeg;
    EXPECT_NEAR(c.light.y, wantY * std::sin(elevation), 1e-5) << azimuthDeg;
    EXPECT_NEAR(c.light.z, std::cos(elevation), 1e-5);
    EXPECT_GT(c.view.z, 0.999f);
  }
}

}  // namespace
}  // namespace btf::preview
