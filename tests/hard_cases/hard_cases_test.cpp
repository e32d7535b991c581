// The hard-case suite (docs/hard-cases.md): synthesized materials that stress the numerics go
// through the whole chain at 4 x 4 texels (2 x 2, 1 x 1) and 11 x 11 directions; every stage must
// finish with finite outputs and a reported quality, or stop with a clear error where the input is
// invalid. Quality bounds are asserted where the chain is known to be right, the float (LogLuv)
// cases included since compare units take their range from the transform (docs/hard-cases.md).
#include "chain.h"

#include "btfcut/formats/temp_btf.h"
#include "btfcut/image/image_file.h"
#include "support/run_tool.h"
#include "synth/directions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <span>

namespace btf::test::hard {
namespace {

class HardCases : public ::testing::Test {
 protected:
  // Runs the chain on data/materials/hard/<material>.xml and prints its figures.
  const ChainResult& Run(const std::string& material, const std::string& preprocessConfig) {
    r_ = RunChain(material, preprocessConfig, dir_);
    PrintFigures(material, r_);
    return r_;
  }
  // Run, then the checks every completing case must pass; false if they failed fatally.
  bool Completes(const std::string& material, const std::string& preprocessConfig) {
    ExpectFiniteEverywhere(Run(material, preprocessConfig));
    return !HasFatalFailure();
  }
  TempDir dir_;
  ChainResult r_;
};

// The bundled compare.xml with another exposure (scenes by absolute path), run on the chain's files.
nlohmann::json CompareAtExposure(const TempDir& dir, int stops) {
  std::string xml = Slurp(DataDir() + "/configs/compare.xml");
  xml = std::regex_replace(xml, std::regex("exposure=\"0\""), "exposure=\"" + std::to_string(stops) + "\"");
  xml = std::regex_replace(xml, std::regex("src=\"\\.\\./scenes/"), "src=\"" + DataDir() + "/scenes/");
  std::ofstream(dir.File("compare_exposed.xml")) << xml;
  const ToolResult r =
      RunTool("previewer",
              "'" + dir.File("compare_exposed.xml") + "' '" + dir.File("m.tempBTF") + "' '" + dir.File("m.codeBTF") +
                  "' '" + dir.File("exposed") + "' --quiet --report '" + dir.File("exposed.json") + "'",
              dir.Path().string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return r.exitCode == 0 ? nlohmann::json::parse(Slurp(dir.File("exposed.json"))) : nlohmann::json();
}

// The bundled UTIA preprocessor config keeping float samples as f32: <dir>/preprocess_f32.xml.
void WriteF32Config(const TempDir& dir) {
  std::string xml = Slurp(DataDir() + "/configs/preprocess_utia.xml");
  xml = std::regex_replace(xml, std::regex("sampleType=\"auto\""), "sampleType=\"f32\"");
  ASSERT_NE(xml.find("sampleType=\"f32\""), std::string::npos);
  std::ofstream(dir.File("preprocess_f32.xml")) << xml;
}

double Elevation(const SphericalDirection& d) { return synth::Degrees(d.elevation); }

// The float cases go through LogLuv (transform="auto"). Their codeBTF's relative RMSE, measured
// with range="auto" on OpenCL/PoCL, is bounded at 1.5 times that (other backends' float rounding
// and first-match order; measured with range="1" before, each bound is far exceeded):
//   grazing 0.127 (was 1.11), hdr_range 0.043 (0.99), one_texel 0.062 (0.21),
//   dropped_direction 0.099 (0.27), beyond_half as f32 0.042 (1.00).
void ExpectLogLuvQuality(const ChainResult& r, double measuredRelativeRmse) {
  EXPECT_LT(r.decodedRelativeRmse, 1.5 * measuredRelativeRmse);
  EXPECT_LT(r.compress["quality"]["relative_rmse"].get<double>(), 1.5 * measuredRelativeRmse);
}

TEST_F(HardCases, GrazingLightsOnly) {
  if (!Completes("grazing", "preprocess_utia.xml")) return;
  const ChainResult& r = r_;
  ASSERT_EQ(r.tempHeader.lights.size(), 18u);
  for (const auto& l : r.tempHeader.lights) EXPECT_GE(Elevation(l), 80 - 1e-9);
  // Shadows of the height field: under grazing light some samples are exactly 0.
  EXPECT_EQ(r.tempBtf.min, 0.0);
  ExpectLogLuvQuality(r, 0.127);
  // Measured 0.991 (0.48 before): black (L = 0) no longer swamps the luminance branch.
  EXPECT_GT(r.compress["quality"]["mean_ssim"].get<double>(), 0.97);
}

TEST_F(HardCases, NearBlack) {
  if (!Completes("near_black", "preprocess_utia.xml")) return;
  const ChainResult& r = r_;
  // Radiance 1e-7 .. 3e-6 lies below the smallest normal half float (6.1e-5): the f16 tempBTF keeps
  // it as subnormals, steps of 2^-24 = 6e-8. Within half a step (+ the f16 relative 2^-11 above
  // it), nothing is flushed to zero.
  EXPECT_GT(r.tempBtf.min, 0.0);
  EXPECT_LT(r.tempBtf.max, 6.1e-5);
  EXPECT_LE(WorstExcessOverTruth("near_black", dir_.File("m.tempBTF"), 0x1p-25, 0x1p-11), 0.0);
  // At exposure 0 the tone-mapped compare images are black on both sides (MSSIM 1, PSNR inf, which
  // says nothing); 18 stops up they are ordinary images and the comparison means something again.
  const nlohmann::json exposed = CompareAtExposure(dir_, 18);
  ASSERT_FALSE(exposed.is_null());
  const double mssim = exposed["compare"]["mssim"], psnr = exposed["compare"]["psnr"];
  std::printf("[ figures ] near_black at exposure +18: MSSIM %.4f, PSNR %.2f dB\n", mssim, psnr);
  EXPECT_LT(mssim, 1.0);
  EXPECT_TRUE(std::isfinite(psnr));
}

TEST_F(HardCases, BlackIn8Bits) {
  if (!Completes("black", "preprocess_ubo2003.xml")) return;
  const ChainResult& r = r_;
  // Exactly zero everywhere, and a perfect reconstruction is reported as such (it was NaN).
  EXPECT_EQ(r.tempBtf.max, 0.0);
  EXPECT_EQ(r.onionBtf.max, 0.0);
  EXPECT_EQ(r.decoded.min, 0.0);
  EXPECT_EQ(r.decoded.max, 0.0);
  EXPECT_EQ(r.compress["quality"]["mean_ssim"].get<double>(), 1.0);
  EXPECT_EQ(r.compress["quality"]["relative_rmse"].get<double>(), 0.0);
  EXPECT_EQ(r.compare["compare"]["mssim"].get<double>(), 1.0);
}

TEST_F(HardCases, HdrOverEightDecades) {
  if (!Completes("hdr_range", "preprocess_atrium_hdr.xml")) return;
  const ChainResult& r = r_;
  // Both ends survive Radiance RGBE (an 8-bit mantissa with its top bit set: one step is 2^-7
  // relative, the encoder truncates) and the f16 tempBTF (2^-11, subnormal steps of 6e-8 below 6.1e-5).
  EXPECT_LT(r.tempBtf.min, 1e-4);
  EXPECT_GT(r.tempBtf.max, 5e3);
  EXPECT_LE(WorstExcessOverTruth("hdr_range", dir_.File("m.tempBTF"), 0x1p-24, 0x1p-7 + 0x1p-11), 0.0);
  ExpectLogLuvQuality(r, 0.043);
  // The codeBTF keeps the range: decoded up to 9330 of 9980 (63 before).
  EXPECT_GT(r.decoded.max, 0.5 * r.onionBtf.max);
  EXPECT_GT(r.compress["quality"]["mean_ssim"].get<double>(), 0.99);  // measured 0.998 (0.857 before)
}

TEST_F(HardCases, OneConstantColour) {
  if (!Completes("constant", "preprocess_utia.xml")) return;
  const ChainResult& r = r_;
  // Zero variance everywhere. f16 rounds by up to 2^-11 relative (0.2 -> 0.199951); the RBF's
  // normalized weights reproduce a constant up to their float sum (1e-6); the codeBTF's 8-bit
  // float codebooks add about 1e-4 (measured 1.1e-4).
  EXPECT_LE(WorstExcessOverTruth("constant", dir_.File("m.tempBTF"), 0.0, 0x1p-11), 0.0);
  EXPECT_NEAR(r.onionBtf.min, r.tempBtf.min, 1e-6);
  EXPECT_NEAR(r.onionBtf.max, r.tempBtf.max, 1e-6);
  EXPECT_LT(r.decodedRelativeRmse, 1e-3);
  EXPECT_GT(r.compress["quality"]["mean_ssim"].get<double>(), 0.999);
  EXPECT_GT(r.compare["compare"]["mssim"].get<double>(), 0.999);
}

TEST_F(HardCases, OneTexel) {
  if (!Completes("one_texel", "preprocess_utia.xml")) return;
  const ChainResult& r = r_;
  EXPECT_EQ(r.tempHeader.material.TexelCount(), 1u);
  EXPECT_LE(WorstExcessOverTruth("one_texel", dir_.File("m.tempBTF"), 0x1p-25, 0x1p-11), 0.0);
  ExpectLogLuvQuality(r, 0.062);
}

TEST_F(HardCases, PureNoise) {
  if (!Completes("noise", "preprocess_utia.xml")) return;
  const ChainResult& r = r_;
  // The tempBTF holds the synthesized noise: mean 0.5, sigma 0.1 (1452 samples: the standard errors
  // are 0.003 and 0.002, the bounds are 3 and 5 times that; f16 rounding is 1e-4).
  EXPECT_NEAR(r.tempBtf.Mean(), 0.5, 0.01);
  EXPECT_NEAR(r.tempBtf.StdDev(), 0.1, 0.01);
}

TEST_F(HardCases, DroppedDirection) {
  if (!Completes("dropped_direction", "preprocess_utia.xml")) return;
  const ChainResult& r = r_;
  // 10 views x 10 lights, no light at the normal: the Resampler filled the hole from the 30-degree ring.
  EXPECT_EQ(r.tempHeader.views.size(), 10u);
  ASSERT_EQ(r.tempHeader.lights.size(), 10u);
  for (const auto& l : r.tempHeader.lights) EXPECT_GE(Elevation(l), 30 - 1e-9);
  EXPECT_GT(r.onionBtf.min, 0.0);
  ExpectLogLuvQuality(r, 0.099);
}

TEST_F(HardCases, MissingImageStopsThePreprocessor) {
  const ChainResult& r = Run("missing_image", "preprocess_utia.xml");
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[0].exitCode, 0) << r.stages[0].err;
  EXPECT_EQ(r.stages[1].exitCode, 1);
  // Names the view folder and the light that is missing there; writes nothing.
  EXPECT_NE(r.stages[1].err.find("raw/tv030_pv180: missing image: no file for light tl060 pl030"), std::string::npos)
      << r.stages[1].err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("m.tempBTF")));
}

// Radiance up to 1e6 overflows the default f16 tempBTF (largest half float 65504): the
// Preprocessor refuses the set, naming the file, the sample and the way out.
TEST_F(HardCases, BeyondHalfFloatStopsThePreprocessor) {
  const ChainResult& r = Run("beyond_half", "preprocess_utia.xml");
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[1].exitCode, 1);
  EXPECT_NE(r.stages[1].err.find(".exr: field 'pixels': sample at x "), std::string::npos) << r.stages[1].err;
  EXPECT_NE(r.stages[1].err.find("above the largest half float (65504)"), std::string::npos) << r.stages[1].err;
  EXPECT_NE(r.stages[1].err.find("sampleType=\"f32\""), std::string::npos) << r.stages[1].err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("m.tempBTF")));
}

// ... and kept as f32, the same set goes through the whole chain.
TEST_F(HardCases, BeyondHalfFloatAsF32Completes) {
  WriteF32Config(dir_);
  if (!Completes("beyond_half", dir_.File("preprocess_f32.xml"))) return;
  EXPECT_GT(r_.tempBtf.max, 1e5);
  EXPECT_LE(WorstExcessOverTruth("beyond_half", dir_.File("m.tempBTF"), 0.0, 0.0), 0.0)
      << "f32 stores the EXR's floats";
  ExpectLogLuvQuality(r_, 0.042);
}

// A NaN in one float image (a broken sensor pixel) stops the Preprocessor at that file.
TEST_F(HardCases, NonFiniteSampleStopsThePreprocessor) {
  const ChainResult& r = RunChain("one_texel", "preprocess_utia.xml", dir_, /*stopAfterSynthesis=*/true);
  ASSERT_EQ(r.stages.size(), 1u);
  ASSERT_EQ(r.stages[0].exitCode, 0) << r.stages[0].err;
  const std::string damaged = dir_.File("raw/tv030_pv090/tl030_pl045_tv030_pv090.exr");
  ASSERT_TRUE(std::filesystem::exists(damaged));
  const float pixel[3] = {0.1f, std::numeric_limits<float>::quiet_NaN(), 0.1f};
  image::Write(damaged, 1, 1, 3, image::PixelType::kF32, std::as_bytes(std::span(pixel)),
               {.jpegQuality = 95, .channelNames = {"R", "G", "B"}});
  const Stage s = Preprocess("preprocess_utia.xml", dir_);
  std::printf("[ figures ] non-finite sample: preprocessor exit %d: %s", s.exitCode, s.err.c_str());
  EXPECT_EQ(s.exitCode, 1);
  EXPECT_NE(s.err.find(damaged + ": field 'pixels': sample at x 0, y 0, channel 1 is nan"), std::string::npos) << s.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("m.tempBTF")));
}

// A tempBTF that holds an infinity (written by a tool that let it through) stops the Resampler,
// which names the file and the sample instead of failing later on an onionBTF value, and the Previewer.
TEST_F(HardCases, NonFiniteTempBtfStopsTheResamplerAndPreviewer) {
  ASSERT_EQ(RunChain("one_texel", "preprocess_utia.xml", dir_, /*stopAfterSynthesis=*/true).stages[0].exitCode, 0);
  WriteF32Config(dir_);
  ASSERT_EQ(Preprocess(dir_.File("preprocess_f32.xml"), dir_).exitCode, 0);
  format::TempBtfReader reader(dir_.File("m.tempBTF"));
  format::TempBtfHeader header = reader.Header();
  std::vector<float> records(header.SamplesPerTexel());
  reader.ReadLinear(0, 1, records);
  records[header.SampleIndex(4, 7, 2)] = std::numeric_limits<float>::infinity();
  format::TempBtfWriter writer(dir_.File("damaged.tempBTF"), header);
  writer.AppendRaw(std::as_bytes(std::span(records)));
  writer.Commit();
  const ToolResult r = RunTool("resampler",
                               DataDir() + "/configs/resample.xml '" + dir_.File("damaged.tempBTF") + "' '" +
                                   dir_.File("m.onionBTF") + "' --quiet",
                               dir_.Path().string());
  std::printf("[ figures ] non-finite tempBTF: resampler exit %d: %s", r.exitCode, r.err.c_str());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(dir_.File("damaged.tempBTF") +
                       ": field 'samples': texel 0 (x 0, y 0), view 4, light 7, channel 2 is inf"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("m.onionBTF")));
  // The Previewer reads the same file: it too refuses it instead of rendering the infinity.
  const ToolResult p = RunTool("previewer",
                               DataDir() + "/configs/previewer_plane.xml '" + dir_.File("damaged.tempBTF") + "' '" +
                                   dir_.File("preview") + "' --quiet",
                               dir_.Path().string());
  EXPECT_EQ(p.exitCode, 1);
  // The tempBTF reader itself refuses the sample now (it did not before issue 15's fuzzing), so
  // both tools name it alike.
  EXPECT_NE(p.err.find(dir_.File("damaged.tempBTF") +
                       ": field 'samples': texel 0 (x 0, y 0), view 4, light 7, channel 2 is inf"),
            std::string::npos)
      << p.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("preview.png")));
}

}  // namespace
}  // namespace btf::test::hard
