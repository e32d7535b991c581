// The coordinate raster file: Dump -> File round trip renders the same image, and every
// truncated, padded or corrupted file fails cleanly with a btf::Error.
#include "btfcut/errors.h"
#include "preview/debug_sampler.h"
#include "preview/dump_sampler.h"
#include "preview/file_rasterizer.h"
#include "preview/renderer.h"
#include "preview/scene_rasterizer.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace btf::preview {
namespace {

Scene TwoLightScene() {
  Scene s;
  s.width = 12;
  s.height = 10;
  s.cameras = {Camera{}};
  s.object.type = ObjectType::kSphere;
  s.lightings = {{"a", {{{0.3, 1.0}, 1.0, {1, 0.5, 0.25}}, {{1.2, 4.0}, 0.5, {1, 1, 1}}}, std::nullopt},
                 {"b", {{{0.7, 2.0}, 2.0, {1, 1, 1}}}, std::nullopt}};
  return s;
}

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(RasterFile, DumpThenFileRendersTheSameImage) {
  btf::test::TempDir dir;
  const std::string path = dir.File("scene.btfraster");
  DebugSampler checker({.mode = DebugMode::kChecker, .texture = {16, 16}, .checkerSize = 4});
  SceneRasterizer scene(TwoLightScene(), {16, 16});
  const RenderResult direct = Render(scene, checker, {});
  {
    DumpSampler dump({.file = path, .texture = {16, 16}});
    SceneRasterizer again(TwoLightScene(), {16, 16});
    Render(again, dump, {});
  }
  FileRasterizer file(path);
  EXPECT_EQ(file.SubImageLabels(), scene.SubImageLabels());
  EXPECT_EQ(file.PassCount(0), 2);
  const RenderResult replay = Render(file, checker, {});
  ASSERT_EQ(replay.subImages.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(replay.subImages[s].pixels, direct.subImages[s].pixels);
    EXPECT_EQ(replay.subImages[s].mask, direct.subImages[s].mask);
  }
}

TEST(RasterFile, EveryDamagedFileFailsCleanly) {
  btf::test::TempDir dir;
  const std::string path = dir.File("good.btfraster");
  {
    DumpSampler dump({.file = path, .texture = {16, 16}});
    SceneRasterizer scene(TwoLightScene(), {16, 16});
    Render(scene, dump, {});
  }
  const std::string good = btf::test::Slurp(path);
  const std::string bad = dir.File("bad.btfraster");
  const auto readAll = [&] {
    FileRasterizer f(bad);
    for (int s = 0; s < f.SubImageCount(); ++s)
      for (int p = 0; p < f.PassCount(s); ++p) f.Pass(s, p);
  };
  Write(bad, good);
  EXPECT_NO_THROW(readAll());
  // Every truncation (a stride through the pixel data, every byte of the header).
  for (std::size_t n = 0; n < good.size(); n += (n < 200 ? 1 : 97)) {
    Write(bad, good.substr(0, n));
    EXPECT_THROW(readAll(), Error) << "prefix " << n;
  }
  Write(bad, good + "x");
  EXPECT_THROW(readAll(), Error);
  // A flipped bit anywhere: header CRC, block CRC, or a bad field.
  for (std::size_t at = 0; at < good.size(); at += 131) {
    std::string corrupt = good;
    corrupt[at] = static_cast<char>(corrupt[at] ^ 0x10);
    Write(bad, corrupt);
    EXPECT_THROW(readAll(), Error) << "byte " << at;
  }
}

}  // namespace
}  // namespace btf::preview
