// `previewer compare.xml ORIGINAL COMPRESSED OUT_DIR` end to end: a small synthesized material
// through the real chain (synthesizer, preprocessor, resampler, compressor), compared from its
// tempBTF and from its onionBTF; a codeBTF without matching must compare as (nearly) identical.
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include "btfcut/image/image_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

namespace btf::preview {
namespace {

std::string DataDir() {
  const char* d = std::getenv("BTFCUT_DATA_DIR");
  return d ? d : "data";
}

class CompareTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new btf::test::TempDir();
    // The bundled default material at 8 x 8 texels (same weave, lobes and 81 x 81 directions).
    std::string material = btf::test::Slurp(DataDir() + "/materials/default.xml");
    material =
        std::regex_replace(material, std::regex("width=\"[0-9]+\" height=\"[0-9]+\""), "width=\"8\" height=\"8\"");
    std::ofstream(File("material.xml")) << material;
    Run("synthesizer", "'" + File("material.xml") + "' '" + File("raw") + "'");
    Run("preprocessor",
        DataDir() + "/configs/preprocess_ubo2003.xml '" + File("raw") + "' '" + File("m.tempBTF") + "'");
    Run("resampler", DataDir() + "/configs/resample.xml '" + File("m.tempBTF") + "' '" + File("m.onionBTF") + "'");
    Run("compressor", DataDir() + "/configs/compress.xml '" + File("m.onionBTF") + "' '" + File("m.codeBTF") + "'");
    btf::preview::test::WriteLosslessConfig(File("lossless.xml"));
    Run("compressor", "'" + File("lossless.xml") + "' '" + File("m.onionBTF") + "' '" + File("lossless.codeBTF") + "'");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string File(const std::string& name) { return dir_->File(name); }
  static void Run(const std::string& tool, const std::string& arguments) {
    const auto r = btf::test::RunTool(tool, arguments + " --quiet", dir_->Path().string());
    ASSERT_EQ(r.exitCode, 0) << tool << ": " << r.err;
  }
  static nlohmann::json Compare(const std::string& original, const std::string& code, const std::string& out) {
    const auto r = btf::test::RunTool("previewer",
                                      DataDir() + "/configs/compare.xml '" + original + "' '" + code + "' '" +
                                          File(out) + "' --report '" + File(out + ".json") + "'",
                                      dir_->Path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    if (r.exitCode != 0) return {};
    EXPECT_NE(r.err.find("MSSIM"), std::string::npos) << r.err;  // in the log, not only the report
    return nlohmann::json::parse(btf::test::Slurp(File(out + ".json")));
  }
  static inline btf::test::TempDir* dir_ = nullptr;
};

TEST_F(CompareTool, TempBtfAgainstCodeBtfWritesImagesAndAReport) {
  if (HasFatalFailure()) return;
  const nlohmann::json j = Compare(File("m.tempBTF"), File("m.codeBTF"), "cmp");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["compare"]["originalKind"], "tempBTF");
  const double mssim = j["compare"]["mssim"], psnr = j["compare"]["psnr"];
  EXPECT_GT(mssim, 0.0);
  EXPECT_LE(mssim, 1.0);
  EXPECT_TRUE(std::isfinite(psnr));
  EXPECT_GT(psnr, 10.0);
  // Every image exists and decodes: three 160 x 160 sub-images (plane; sphere directional, sky).
  for (const char* name : {"original", "compressed", "difference"}) {
    const image::FloatImage png = image::ReadFloat(File(std::string("cmp/") + name + ".png"));
    EXPECT_EQ(png.spec.width, 480) << name;
    EXPECT_EQ(png.spec.height, 160) << name;
    EXPECT_EQ(png.spec.channels, 3) << name;
    const image::FloatImage exr = image::ReadFloat(File(std::string("cmp/") + name + ".exr"));
    EXPECT_EQ(exr.spec.width, 480) << name;
    double sum = 0;
    for (float v : png.pixels) sum += v;
    if (std::string(name) != "difference")
      EXPECT_GT(sum / static_cast<double>(png.pixels.size()), 0.02) << name << " is black";
  }
  EXPECT_EQ(j["render"]["original"]["evaluations"], j["render"]["compressed"]["evaluations"]);
  EXPECT_GT(j["evaluator"]["evaluationsPerSecond"].get<double>(), 0);
  std::printf(
      "[ figures ] 8x8 default material, tempBTF vs default codeBTF: MSSIM %.4f, PSNR %.2f dB; original %.2f s, "
      "compressed %.2f s, Evaluator %.3g evaluations/s (%s)\n",
      mssim, psnr, j["render"]["original"]["seconds"].get<double>(), j["render"]["compressed"]["seconds"].get<double>(),
      j["evaluator"]["evaluationsPerSecond"].get<double>(), j["compare"]["backend"].get<std::string>().c_str());
}

TEST_F(CompareTool, OnionBtfAgainstALosslessCodeBtfIsNearlyIdentical) {
  if (HasFatalFailure()) return;
  const nlohmann::json j = Compare(File("m.onionBTF"), File("lossless.codeBTF"), "lossless");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["compare"]["originalKind"], "onionBTF");
  // The same values up to float rounding: 8-bit PNGs differ in a handful of pixels by one step.
  EXPECT_GT(j["compare"]["mssim"].get<double>(), 0.999);
  EXPECT_LT(j["compare"]["linearRmse"].get<double>(), 1e-4);
  // Identical images give exactly MSSIM 1 and an infinite PSNR (the <Quality> path compare uses).
  const auto r = btf::test::RunTool("previewer",
                                    DataDir() + "/configs/previewer_quality.xml '" + File("lossless/original.png") +
                                        "' '" + File("lossless/original.png") + "' '" + File("same.png") +
                                        "' --report '" + File("same.json") + "'",
                                    dir_->Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto q = nlohmann::json::parse(btf::test::Slurp(File("same.json")));
  EXPECT_EQ(q["quality"]["mssim"], 1.0);
  EXPECT_EQ(q["quality"]["psnr"], "inf");
}

TEST_F(CompareTool, RejectsWhatIsNotAnOriginalOrACodeBtf) {
  if (HasFatalFailure()) return;
  auto r = btf::test::RunTool(
      "previewer",
      DataDir() + "/configs/compare.xml '" + File("m.codeBTF") + "' '" + File("m.codeBTF") + "' '" + File("bad") + "'",
      dir_->Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("tempBTF or an onionBTF"), std::string::npos) << r.err;
  r = btf::test::RunTool(
      "previewer",
      DataDir() + "/configs/compare.xml '" + File("m.tempBTF") + "' '" + File("m.onionBTF") + "' '" + File("bad") + "'",
      dir_->Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not a codeBTF"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace btf::preview
