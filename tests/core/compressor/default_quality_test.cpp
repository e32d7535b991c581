// A regression bound on the quality of the default configuration: a small synthesized woven
// material goes the main job's way (synthesizer, preprocessor, resampler, compressor with the
// bundled compress.xml) and the Compressor's own reconstruction quality must reach a stated bound.
#include "bundled_chain.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>

namespace btf {
namespace {

std::string DataDir() { return test::BundledDataDir(); }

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
  test::BundledMaterialToOnion(dir, "default.xml", 8);
  if (HasFatalFailure()) return;
  test::CompressOnion(dir, DataDir() + "/configs/compress.xml", "m.codeBTF", "r.json");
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
