// Each reader on synthesized sets of its layout: directions parsed and ordered right, header
// filled in, and the values reproduced within what the stored format allows (stated per test).
#include "test_sets.h"

#include "btfcut/errors.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/image/image_file.h"
#include "synth/color.h"
#include "synth/dataset_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace btf::preprocess::test {
namespace {

struct Output {
  PreprocessResult result;
  fs::path file;
};

Output Preprocess(const synth::Material& material, const PreprocessorConfig& base, const fs::path& dir) {
  WriteSet(material, dir / "in");
  Output output;
  output.file = dir / "out" / "set.tempBTF";
  PreprocessorConfig config = base;
  config.input.directory = (dir / "in").string();
  config.outputPath = output.file.string();
  output.result = RunPreprocessor(config, nullptr);
  return output;
}

// Header directions are the material's (already in elevation-then-azimuth order), in radians.
void ExpectDirections(const synth::Material& material, const format::TempBtfHeader& header) {
  ASSERT_EQ(header.views.size(), material.views.size());
  ASSERT_EQ(header.lights.size(), material.lights.size());
  for (std::size_t v = 0; v < material.views.size(); ++v) {
    EXPECT_NEAR(header.views[v].elevation, material.views[v].elevation, 1e-12) << "view " << v;
    EXPECT_NEAR(header.views[v].azimuth, material.views[v].azimuth, 1e-12) << "view " << v;
  }
  for (std::size_t l = 0; l < material.lights.size(); ++l) {
    EXPECT_NEAR(header.lights[l].elevation, material.lights[l].elevation, 1e-12) << "light " << l;
    EXPECT_NEAR(header.lights[l].azimuth, material.lights[l].azimuth, 1e-12) << "light " << l;
  }
}

// Compares every sample of the tempBTF, read back as linear floats, to the ground truth mapped
// through `encode` (the stored domain), within `tolerance(truth, largest channel of its pixel)`.
// Returns the largest and the mean error.
struct Errors {
  double worst = 0.0;
  double mean = 0.0;
};
template <typename Encode, typename Tolerance>
Errors CompareToTruth(const synth::Material& material, const fs::path& file, bool clampToOne, Encode encode,
                      Tolerance tolerance) {
  format::TempBtfReader reader(file.string());
  const format::TempBtfHeader& header = reader.Header();
  const std::uint64_t texels = header.material.TexelCount();
  std::vector<float> linear(texels * header.SamplesPerTexel());
  reader.ReadLinear(0, texels, linear);
  Errors errors;
  double sum = 0.0;
  std::uint64_t samples = 0;
  int failures = 0;
  for (int v = 0; v < static_cast<int>(material.views.size()); ++v) {
    for (int l = 0; l < static_cast<int>(material.lights.size()); ++l) {
      const std::vector<float> truth = Truth(material, v, l, clampToOne);
      const std::uint32_t channels = header.material.Channels();
      for (std::uint64_t t = 0; t < texels; ++t) {
        const double pixelMax = *std::max_element(truth.begin() + static_cast<std::ptrdiff_t>(t * channels),
                                                  truth.begin() + static_cast<std::ptrdiff_t>((t + 1) * channels));
        for (std::uint32_t c = 0; c < channels; ++c) {
          const double expected = truth[t * channels + c];
          const double got = linear[t * header.SamplesPerTexel() + header.SampleIndex(v, l, c)];
          const double error = std::abs(encode(got) - encode(expected));
          errors.worst = std::max(errors.worst, error);
          sum += error;
          ++samples;
          if (error > tolerance(expected, pixelMax) && ++failures <= 5) {
            ADD_FAILURE() << "view " << v << " light " << l << " texel " << t << " channel " << c << ": " << got
                          << " vs truth " << expected;
          }
        }
      }
    }
  }
  errors.mean = sum / static_cast<double>(std::max<std::uint64_t>(samples, 1));
  return errors;
}

TEST(PreprocessorReaders, Ubo2003JpegKeepsTheBytesAndReproducesTheTruth) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg);
  const Output out = Preprocess(material, MakeConfig(Layout::kUbo2003, {}, {}), dir);
  const format::TempBtfHeader& header = out.result.header;
  ExpectDirections(material, header);
  EXPECT_EQ(header.material.width, 8u);
  EXPECT_EQ(header.material.height, 8u);
  EXPECT_EQ(header.material.Channels(), 3u);
  EXPECT_EQ(header.material.name, "in");
  EXPECT_EQ(header.material.dynamicRange, DynamicRange::kLdr);
  EXPECT_EQ(header.encoding.type, SampleType::kU8);
  EXPECT_EQ(header.encoding.transfer, Transfer::kGamma);
  EXPECT_FLOAT_EQ(header.encoding.gamma, 2.2f);

  // Stored bytes: exactly the JPEG codes, as decoding each source image directly gives them.
  format::TempBtfReader reader(out.file.string());
  EXPECT_EQ(reader.Header(), header);
  std::vector<std::byte> raw(64 * header.TexelBytes());
  reader.ReadRaw(0, 64, raw);
  const auto files = synth::DatasetFiles(material);
  for (int v = 0; v < 4; ++v) {
    for (int l = 0; l < 5; ++l) {
      const std::string file = (dir / "in" / files[static_cast<std::size_t>(v * 5 + l)]).string();
      const image::ImageSpec spec = image::ReadSpec(file);
      std::vector<std::byte> pixels(8 * 8 * 3);
      image::ReadPixels(file, spec, image::PixelType::kU8, pixels);
      for (int t = 0; t < 64; ++t) {
        for (std::uint32_t c = 0; c < 3; ++c) {
          ASSERT_EQ(raw[t * header.TexelBytes() + header.SampleIndex(v, l, c)], pixels[t * 3 + c])
              << file << " texel " << t << " channel " << c;
        }
      }
    }
  }
  // Linear values against the ground truth, in the gamma-encoded domain. JPEG q95 keeps luma
  // within a few codes, but subsamples chroma 2x2: on 8x8 texels with noise features 6 texels
  // wide a single channel is off by up to 15 codes (20 allowed), the mean by under 4 (5 allowed).
  const Errors errors = CompareToTruth(
      material, out.file, true, [](double x) { return synth::GammaEncode(x, 2.2); },
      [](double, double) { return 20.0 / 255.0; });
  EXPECT_LT(errors.mean, 5.0 / 255.0);
  std::printf("JPEG vs truth: worst %.1f codes, mean %.2f codes\n", errors.worst * 255, errors.mean * 255);
}

TEST(PreprocessorReaders, UtiaPngIsSrgbWithinHalfACode) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kPng);
  const Output out = Preprocess(material, MakeConfig(Layout::kUtia, {}, {}), dir);
  ExpectDirections(material, out.result.header);
  EXPECT_EQ(out.result.header.encoding.type, SampleType::kU8);
  EXPECT_EQ(out.result.header.encoding.transfer, Transfer::kSrgb);
  // PNG is lossless: the only error is the 8-bit quantization, half a code in the sRGB domain.
  CompareToTruth(
      material, out.file, true, [](double x) { return synth::SrgbEncode(x); },
      [](double, double) { return 0.5 / 255.0 + 1e-5; });
}

TEST(PreprocessorReaders, UtiaPngAsFloatsIsLinearized) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kPng);
  PreprocessorConfig config = MakeConfig(Layout::kUtia, {}, {});
  config.input.outputType = OutputType::kF32;
  const Output out = Preprocess(material, config, dir);
  EXPECT_EQ(out.result.header.encoding.type, SampleType::kF32);
  EXPECT_EQ(out.result.header.encoding.transfer, Transfer::kLinear);
  CompareToTruth(
      material, out.file, true, [](double x) { return synth::SrgbEncode(x); },
      [](double, double) { return 0.5 / 255.0 + 1e-5; });
}

TEST(PreprocessorReaders, UtiaExrFloatIsExact) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kExr);
  PreprocessorConfig config = MakeConfig(Layout::kUtia, {}, {});
  config.input.outputType = OutputType::kF32;
  const Output out = Preprocess(material, config, dir);
  ExpectDirections(material, out.result.header);
  EXPECT_EQ(out.result.header.material.dynamicRange, DynamicRange::kHdr);
  // Float in, float out: nothing but the EXR's own float storage.
  CompareToTruth(
      material, out.file, false, [](double x) { return x; },
      [](double truth, double) { return 1e-6 * std::abs(truth) + 1e-9; });
}

TEST(PreprocessorReaders, UtiaExrMultispectralKeepsEveryBandAndItsName) {
  const fs::path dir = FreshDir();
  synth::Material material = TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kExr);
  material.channels = 5;
  material.albedo.colorA = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
  material.albedo.colorB = {0.6f, 0.5f, 0.4f, 0.3f, 0.2f};
  material.specular[0].color = {0.04f, 0.04f, 0.04f, 0.04f, 0.04f};
  material.output.channelNames = {"450nm", "500nm", "550nm", "600nm", "650nm"};
  PreprocessorConfig config = MakeConfig(Layout::kUtia, {}, {});
  config.input.outputType = OutputType::kF32;
  const Output out = Preprocess(material, config, dir);
  const MaterialInfo& info = out.result.header.material;
  EXPECT_EQ(info.channelNames, material.output.channelNames);
  EXPECT_EQ(info.colorSpace, "spectral");
  // Float bands pass through exactly as in the RGB case.
  CompareToTruth(
      material, out.file, false, [](double x) { return x; },
      [](double truth, double) { return 1e-6 * std::abs(truth) + 1e-9; });
}

TEST(PreprocessorReaders, UtiaExrDefaultsToHalfFloats) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kExr);
  const Output out = Preprocess(material, MakeConfig(Layout::kUtia, {}, {}), dir);
  EXPECT_EQ(out.result.header.encoding.type, SampleType::kF16);
  // Half floats round to 11 significant bits: relative 2^-11, plus the subnormal spacing.
  CompareToTruth(
      material, out.file, false, [](double x) { return x; },
      [](double truth, double) { return std::ldexp(std::abs(truth), -11) + 6e-8; });
}

TEST(PreprocessorReaders, UtiaExrInXyzIsConvertedToLinearRec709) {
  const fs::path dir = FreshDir();
  synth::Material material = TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kExr);
  material.output.colorSpace = synth::ColorSpace::kXyz;
  PreprocessorConfig config = MakeConfig(Layout::kUtia, {}, {});
  config.input.colorSpace = SourceColorSpace::kXyz;
  config.input.outputType = OutputType::kF32;
  const Output out = Preprocess(material, config, dir);
  EXPECT_EQ(out.result.header.material.colorSpace, "linear-rec709");
  // The D65 matrices are inverse to 7 digits; float arithmetic adds a few ulps.
  CompareToTruth(
      material, out.file, false, [](double x) { return x; },
      [](double truth, double) { return 2e-6 * std::abs(truth) + 2e-6; });
}

TEST(PreprocessorReaders, AtriumHdrIsLinearHalfFloat) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kAtrium, synth::ImageFormat::kHdr);
  PreprocessorConfig config = MakeConfig(Layout::kAtriumHdr, {}, {});
  config.input.outputType = OutputType::kF16;
  const Output out = Preprocess(material, config, dir);
  const format::TempBtfHeader& header = out.result.header;
  ExpectDirections(material, header);
  EXPECT_EQ(header.encoding.type, SampleType::kF16);
  EXPECT_EQ(header.material.dynamicRange, DynamicRange::kHdr);
  // RGBE shares one exponent per pixel with 8-bit mantissas: the error of a channel is bounded by
  // one mantissa step of the pixel's largest channel (max / 128 covers truncation as well as
  // rounding), plus half-float rounding of the value itself.
  CompareToTruth(
      material, out.file, false, [](double x) { return x; },
      [](double truth, double pixelMax) { return pixelMax / 128.0 + std::ldexp(std::abs(truth), -10); });
}

TEST(PreprocessorReaders, FolderNameIsTheDefaultMaterialNameAndConfigOverrides) {
  const fs::path dir = FreshDir();
  const synth::Material material = TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg);
  PreprocessorConfig config = MakeConfig(Layout::kUbo2003, {}, {});
  config.input.materialName = "pulli";
  const Output out = Preprocess(material, config, dir);
  EXPECT_EQ(out.result.header.material.name, "pulli");
}

}  // namespace
}  // namespace btf::preprocess::test
