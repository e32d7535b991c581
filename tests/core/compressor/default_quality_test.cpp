// A regression bound on the quality of the default configuration: a small synthesized woven
// material goes the main job's way (synthesizer, preprocessor, resampler, compressor with the
// bundled compress.xml) and the Compressor's own reconstruction quality must reach a stated bound.
#include "bundled_chain.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>

namespace btf {
namespace {

std::string DataDir() { return test::BundledDataDir(); }

// Measured with the bundled defaults on this 8 x 8 material: mean SSIM 0.9875, relative RMSE
// 0.108, ratio 1:15.5 (leaves at 0.99; with every node at 0.97: SSIM 0.96, RMSE 0.17, 1:22-28:
// eight texels hold half a period of the weave, so the strict leaves cost bytes here and save
// them from 64 x 64 on). The previous window-SSIM defaults gave mean SSIM below 0.9 and a relative
// RMSE above 0.4 on such materials: these bounds catch a return to them, with room (ratio: 23 %)
// for other platforms' rounding in the resampler and the index.
constexpr double kMinSsim = 0.94;
constexpr double kMaxRelativeRmse = 0.21;
constexpr double kMinRatio = 12;

TEST(DefaultQuality, SmallSynthesizedMaterialReachesTheBound) {
  test::TempDir dir;
  // The bundled default material at 8 x 8 texels (same weave, lobes and 81 x 81 directions):
  // the same kind of data as docs/compressor.md's sweep, small enough for the test suite.
  test::BundledMaterialToOnion(dir, "default.xml", 8);
  if (HasFatalFailure()) return;
  test::CompressOnion(dir, DataDir() + "/configs/compress.xml", "m.codeBTF", "r.json");
  if (HasFatalFailure()) return;
  const auto report = nlohmann::json::parse(test::Slurp(dir.File("r.json")));
  const double ssim = report["quality"]["mean_ssim"], rel = report["quality"]["relative_rmse"];
  const double ratio = report["compression_ratio"];
  std::printf("[ figures ] default weave 8x8: mean SSIM %.4f, relative RMSE %.4f, ratio 1:%.1f\n", ssim, rel, ratio);
  // Bounds of the tuned defaults (docs/compressor.md, "Choosing the compare unit and thresholds").
  EXPECT_GE(ssim, kMinSsim) << "relative RMSE " << rel << ", ratio 1:" << ratio;
  EXPECT_LE(rel, kMaxRelativeRmse) << "mean SSIM " << ssim << ", ratio 1:" << ratio;
  EXPECT_GT(ratio, kMinRatio);
}

}  // namespace
}  // namespace btf
