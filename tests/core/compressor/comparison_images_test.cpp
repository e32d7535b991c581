// Comparison images per texel (thesis 6.3.9.2): written only for the selected texels, views x
// lights in size, the original and the compressed texel as stored (8-bit PNG or float EXR), the
// difference |original - compressed| x scale; nothing at all when the element is absent.
#include "compress/compressor.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/image/image_file.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};  // 12 views x 25 lights
const std::string kBody = test::Hfm10Pipeline(0.95) +
                          "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>"
                          "<CodeBTF><Options optimizeCodebooks=\"false\"/></CodeBTF>";

std::size_t FilesIn(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()));
}

void Compress(const std::string& body, const std::vector<std::string>& args) {
  const auto doc = test::CompressorDocument(body, args);
  compress::CpuBackend cpu;
  compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
}

TEST(ComparisonImages, SelectedTexelsGetOriginalCompressedAndScaledDifference) {
  test::TempDir dir;
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  const test::SyntheticOnion onion = test::WriteSyntheticOnion(args[0], 4, 4, kCounts);
  const std::string images = dir.File("images");
  Compress(kBody + fmt::format("<ComparisonImages directory=\"{}\" texels=\"0,5,13\" scale=\"8\"/>", images), args);
  // Three texels, three RGB images each.
  EXPECT_EQ(FilesIn(images), 9u);
  // Unquantized codebooks: the decoded codeBTF is exactly the reconstruction the images show.
  const format::CodeBtf code = format::ReadCodeBtf(args[1]);
  mlvq::TexelDecoder decoder(code, args[1]);
  const std::uint64_t perTexel = onion.header.ValuesPerTexel();
  std::vector<float> decoded(perTexel);
  double largestDifference = 0;
  for (std::uint64_t texel : {0, 5, 13}) {
    const std::string stem = fmt::format("{}/synthetic_texel{}_", images, texel);
    decoder.DecodeTexel(static_cast<std::uint32_t>(texel % 4), static_cast<std::uint32_t>(texel / 4), decoded);
    const float* original = &onion.values[texel * perTexel];
    const image::FloatImage o = image::ReadFloat(stem + "original.png");
    const image::FloatImage c = image::ReadFloat(stem + "compressed.png");
    const image::FloatImage d = image::ReadFloat(stem + "difference.png");
    for (const image::FloatImage* im : {&o, &c, &d}) {
      ASSERT_EQ(im->spec.width, 25);   // lights: alpha x beta
      ASSERT_EQ(im->spec.height, 12);  // views: thetaV x phiV
      ASSERT_EQ(im->spec.channels, 3);
    }
    // 8-bit PNG: each stored value within half a step (0.5 / 255) of what it shows, plus float
    // rounding; pixel (row, column) is sample row x 25 + column, the onionBTF's own order.
    const double tolerance = 0.5 / 255.0 + 1e-6;
    for (std::uint64_t i = 0; i < perTexel; ++i) {
      const double expected = std::min(1.0, std::abs(double(original[i]) - double(decoded[i])) * 8.0);
      ASSERT_NEAR(o.pixels[i], std::clamp(original[i], 0.0f, 1.0f), tolerance) << texel << " " << i;
      ASSERT_NEAR(c.pixels[i], std::clamp(decoded[i], 0.0f, 1.0f), tolerance) << texel << " " << i;
      ASSERT_NEAR(d.pixels[i], expected, tolerance) << texel << " " << i;
      largestDifference = std::max(largestDifference, expected);
    }
  }
  EXPECT_GT(largestDifference, 2.0 / 255.0) << "the difference images should show something at threshold 0.95";
}

TEST(ComparisonImages, EveryNthTexelAndMultispectralAndHdrLayouts) {
  test::TempDir dir;
  {
    // Four bands: one grey image per band; every 3rd of 16 texels: 0, 3, ..., 15 (6 texels).
    const std::vector<std::string> args = {dir.File("ms.onionBTF"), dir.File("ms.codeBTF")};
    test::WriteSyntheticOnion(args[0], 4, 4, kCounts, 4);
    const std::string images = dir.File("ms");
    // hfm10's YCbCr needs three channels: one FindOrSave over all four bands instead.
    const std::string bands = R"(<Pipeline root="S"><CompareUnit id="ssim" type="SSIM"/>
      <Node id="S" type="FindOrSave" compare="ssim" threshold="0.95"/></Pipeline>
      <Stages><Stage texels="rest"/></Stages><WindowManager><Window size="3"/></WindowManager>)";
    Compress(bands + fmt::format("<ComparisonImages directory=\"{}\" texels=\"every 3\"/>", images), args);
    EXPECT_EQ(FilesIn(images), 6u * 3u * 4u);
    const image::ImageSpec spec = image::ReadSpec(images + "/synthetic_texel15_difference_c3.png");
    EXPECT_EQ(spec.channels, 1);
    EXPECT_EQ(spec.width, 25);
    EXPECT_FALSE(std::filesystem::exists(images + "/synthetic_texel1_original_c0.png"));
  }
  {
    // HDR (1e-4..1e4): float EXR, values as they are (no clamping), the difference x 2.
    const std::vector<std::string> args = {dir.File("hdr.onionBTF"), dir.File("hdr.codeBTF")};
    const test::SyntheticOnion onion = test::WriteSyntheticOnion(args[0], 2, 2, kCounts, 3, true);
    const std::string images = dir.File("hdr");
    Compress(kBody + fmt::format("<ComparisonImages directory=\"{}\" texels=\"all\" scale=\"2\"/>", images), args);
    EXPECT_EQ(FilesIn(images), 4u * 3u);
    const image::FloatImage o = image::ReadFloat(images + "/synthetic_texel3_original.exr");
    const image::FloatImage d = image::ReadFloat(images + "/synthetic_texel3_difference.exr");
    ASSERT_EQ(o.pixels.size(), onion.header.ValuesPerTexel());
    const std::uint64_t perTexel = onion.header.ValuesPerTexel();
    // Float images: the original exactly; the difference finite and non-negative.
    for (std::uint64_t i = 0; i < perTexel; ++i) {
      ASSERT_EQ(o.pixels[i], onion.values[3 * perTexel + i]) << i;
      ASSERT_TRUE(std::isfinite(d.pixels[i]) && d.pixels[i] >= 0.0f) << i;
    }
  }
}

TEST(ComparisonImages, NothingIsWrittenWhenOffAndBadSelectionsFailAtTheirLine) {
  test::TempDir dir;
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  test::WriteSyntheticOnion(args[0], 2, 2, kCounts);
  Compress(kBody, args);
  EXPECT_EQ(FilesIn(dir.Path()), 2u);  // the input and the codeBTF, nothing else
  for (const char* texels : {"every 0", "1,,2", "-1", "some", "every", "3,x"}) {
    try {
      const auto doc = test::CompressorDocument(
          fmt::format("<ComparisonImages directory=\"d\" texels=\"{}\"/>", texels) + kBody, args);
      test::ParseCompressorConfig(doc, args);
      ADD_FAILURE() << "accepted texels=\"" << texels << "\"";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("test.xml:2"), std::string::npos) << e.what();
    }
  }
  // A texel the material does not have (2 x 2 texels: 0..3) fails before any work.
  const auto doc = test::CompressorDocument("<ComparisonImages directory=\"d\" texels=\"1,4\"/>" + kBody, args);
  const compress::CompressorConfig config = test::ParseCompressorConfig(doc, args);
  try {
    compress::CheckConfig(config);
    ADD_FAILURE() << "accepted texel 4 of 4";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test.xml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("texel 4"), std::string::npos) << e.what();
  }
  compress::CpuBackend cpu;
  EXPECT_THROW(compress::Compress(config, cpu), ConfigError);
}

}  // namespace
}  // namespace btf
