// A regression bound on material that does not repeat: the bundled stone_rough material (noise
// albedo and relief with no period, drifting brightness and per-texel roughness) at 8 x 8 texels
// goes the main job's way, and the Compressor's reconstruction error with the bundled compress.xml
// must stay below a stated bound, and below the same run without the least-squares refinement; at
// 16 x 16 the factor codec (compress_factor.xml) must beat it at fewer bytes.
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

// Measured on this 8 x 8 material with the bundled compress.xml (refine="all"): relative RMSE
// kMeasuredRelativeRmse; without the refinement kMeasuredUnrefined. The bound allows 10 % for
// other platforms' float rounding in the resampler and the index (the candidate index's FLANN
// tree is deterministic here, but libm and PoCL differ between machines); a return to the
// unrefined codebooks (or anything as bad) fails it.
// (Leaves at 0.99 since the strict-leaves default; with every node at 0.97 it was 0.1199 at 1:15.4.)
constexpr double kMeasuredRelativeRmse = 0.1017;  // ratio 1:11.6, mean SSIM 0.989
constexpr double kMeasuredUnrefined = 0.1279;
constexpr double kMaxRelativeRmse = 1.10 * kMeasuredRelativeRmse;

TEST(NonPeriodicQuality, SmallStoneReachesTheBoundAndTheRefinementPays) {
  test::TempDir dir;
  // The bundled config with the refinement off, its pipeline and stages found where they are.
  std::string unrefined = test::Slurp(DataDir() + "/configs/compress.xml");
  ASSERT_NE(unrefined.find("refine=\"all\""), std::string::npos) << "compress.xml should refine";
  unrefined = std::regex_replace(unrefined, std::regex("refine=\"all\""), "refine=\"off\"");
  unrefined =
      std::regex_replace(unrefined, std::regex("src=\"(pipelines|stages)/"), "src=\"" + DataDir() + "/configs/$1/");
  std::ofstream(dir.File("unrefined.xml")) << unrefined;
  test::BundledMaterialToOnion(dir, "stone_rough.xml", 8);
  if (HasFatalFailure()) return;
  test::CompressOnion(dir, DataDir() + "/configs/compress.xml", "m.codeBTF", "r.json");
  test::CompressOnion(dir, dir.File("unrefined.xml"), "u.codeBTF", "u.json");
  if (HasFatalFailure()) return;
  const auto refined = nlohmann::json::parse(test::Slurp(dir.File("r.json")));
  const auto plain = nlohmann::json::parse(test::Slurp(dir.File("u.json")));
  const double rel = refined["quality"]["relative_rmse"], relPlain = plain["quality"]["relative_rmse"];
  std::printf("[ figures ] stone_rough 8x8: relative RMSE %.4f (unrefined %.4f), ratio 1:%.1f, mean SSIM %.4f\n", rel,
              relPlain, refined["compression_ratio"].get<double>(), refined["quality"]["mean_ssim"].get<double>());
  EXPECT_LE(rel, kMaxRelativeRmse) << "unrefined " << relPlain << ", measured " << kMeasuredRelativeRmse;
  // The refinement must lower the error clearly (measured kMeasuredUnrefined -> kMeasuredRelativeRmse,
  // -20 %; the bound asks for 5 %). It keeps every index, so the files differ in size only where a
  // column group's Huffman code changes (+2.3 % measured with uniform thresholds: refined scales
  // spread wider); 4 %.
  EXPECT_LT(rel, 0.95 * relPlain) << "measured " << kMeasuredUnrefined << " -> " << kMeasuredRelativeRmse;
  const double bytes = refined["output"]["bytes"], bytesPlain = plain["output"]["bytes"];
  EXPECT_NEAR(bytes, bytesPlain, 0.04 * bytesPlain);
}

// The factor codec (compress_factor.xml, issue 11) on the stone at 16 x 16 texels: its error must
// stay below a stated bound, and below the bundled MLVQ default's at fewer bytes. Measured here
// (25 December 2026): relative RMSE 0.0928 at 75,165 bytes (mean SSIM 0.989) against MLVQ's 0.1130
// at 99,953. At 8 x 8 the factor code loses (0.1630 at 55,357 B against 0.1017 at 108,992: the
// 8-bit mean over 13,552 samples is 40 KB of it), at 32 x 32 it wins by more (0.0623 at 112,116 B
// against 0.1150 at 158,602); 16 x 16 is the smallest side that shows the codec's claim, in 5 s. The
// bound allows 10 %, as above (the same chain's float rounding); the ordering against MLVQ is asserted
// with the same 10 % margin on the error, and on the bytes as measured (the deflated streams and
// MLVQ's Huffman tables move by a few percent, not by 25 %).
constexpr double kMeasuredFactorRelativeRmse = 0.0928;

TEST(NonPeriodicQuality, StoneFactorCodedBeatsTheMlvqDefaultAtFewerBytes) {
  test::TempDir dir;
  test::BundledMaterialToOnion(dir, "stone_rough.xml", 16);
  if (HasFatalFailure()) return;
  test::CompressOnion(dir, DataDir() + "/configs/compress_factor.xml", "f.codeBTF", "f.json");
  test::CompressOnion(dir, DataDir() + "/configs/compress.xml", "m.codeBTF", "m.json");
  if (HasFatalFailure()) return;
  const auto factor = nlohmann::json::parse(test::Slurp(dir.File("f.json")));
  const auto mlvq = nlohmann::json::parse(test::Slurp(dir.File("m.json")));
  const double rel = factor["quality"]["relative_rmse"], relMlvq = mlvq["quality"]["relative_rmse"];
  const double bytes = factor["output"]["bytes"], bytesMlvq = mlvq["output"]["bytes"];
  std::printf("[ figures ] stone_rough 16x16 factor: relative RMSE %.4f at %.0f bytes (MLVQ %.4f at %.0f), SSIM %.4f\n",
              rel, bytes, relMlvq, bytesMlvq, factor["quality"]["mean_ssim"].get<double>());
  EXPECT_EQ(factor["codec"], "factor");
  EXPECT_LE(rel, 1.10 * kMeasuredFactorRelativeRmse);
  EXPECT_LT(1.10 * rel, relMlvq);
  EXPECT_LT(bytes, bytesMlvq);
}

}  // namespace
}  // namespace btf
