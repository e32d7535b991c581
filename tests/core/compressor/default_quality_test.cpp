// A regression bound on the quality of the default configuration: a small synthesized woven
// material goes the main job's way (synthesizer, preprocessor, resampler, compressor with the
// bundled compress.xml) and the Compressor's own reconstruction quality must reach a stated bound.
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>

namespace btf {
namespace {

std::string DataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

// Measured with the tuned defaults on this 8 x 8 material: mean SSIM 0.96, relative RMSE 0.17,
// ratio about 1:22-28. The previous window-SSIM defaults gave mean SSIM below 0.9 and a
// relative RMSE above 0.4 on such materials: these bounds catch a return to them.
constexpr double kMinSsim = 0.94;
constexpr double kMaxRelativeRmse = 0.21;
constexpr double kMinRatio = 15;

TEST(DefaultQuality, SmallSynthesizedMaterialReachesTheBound) {
  test::TempDir dir;
  // The bundled default material at 8 x 8 texels (same weave, lobes and 81 x 81 directions):
  // the same kind of data as docs/compressor.md's sweep, small enough for the test suite.
  std::string material = test::Slurp(DataDir() + "/materials/default.xml");
  material = std::regex_replace(material, std::regex("width=\"[0-9]+\" height=\"[0-9]+\""), "width=\"8\" height=\"8\"");
  ASSERT_NE(material.find("width=\"8\""), std::string::npos);
  std::ofstream(dir.File("material.xml")) << material;
  const std::string d = dir.Path().string();
  auto run = [&](const char* tool, const std::string& arguments) {
    const test::ToolResult r = test::RunTool(tool, arguments + " --quiet", d);
    ASSERT_EQ(r.exitCode, 0) << tool << ": " << r.err;
  };
  run("synthesizer", fmt::format("'{}' '{}'", dir.File("material.xml"), dir.File("raw")));
  run("preprocessor", fmt::format("{}/configs/preprocess_ubo2003.xml '{}' '{}'", DataDir(), dir.File("raw"), dir.File("m.tempBTF")));
  run("resampler", fmt::format("{}/configs/resample.xml '{}' '{}'", DataDir(), dir.File("m.tempBTF"), dir.File("m.onionBTF")));
  run("compressor", fmt::format("{}/configs/compress.xml '{}' '{}' --report '{}'", DataDir(), dir.File("m.onionBTF"),
                                dir.File("m.codeBTF"), dir.File("r.json")));
  if (HasFatalFailure()) return;
  const auto report = nlohmann::json::parse(test::Slurp(dir.File("r.json")));
  const double ssim = report["quality"]["mean_ssim"], rel = report["quality"]["relative_rmse"];
  const double ratio = report["compression_ratio"];
  // Bounds of the tuned defaults (docs/compressor.md, "Choosing the compare unit and thresholds").
  EXPECT_GE(ssim, kMinSsim) << "relative RMSE " << rel << ", ratio 1:" << ratio;
  EXPECT_LE(rel, kMaxRelativeRmse) << "mean SSIM " << ssim << ", ratio 1:" << ratio;
  EXPECT_GT(ratio, kMinRatio);
}

}  // namespace
}  // namespace btf
