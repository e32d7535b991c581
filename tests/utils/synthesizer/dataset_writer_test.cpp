// The three layouts on disk: folder and file names, stored encodings against the ground truth,
// defects (missing, duplicate, noise, JPEG quality) and byte-identical determinism.
#include "synth/dataset_writer.h"
#include "synth/color.h"
#include "synth/renderer.h"
#include "test_helpers.h"

#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

namespace btf::synth {
namespace {

namespace fs = std::filesystem;
using test::Deg;
using test::FreshDir;
using test::Tiny;

std::set<std::string> FilesOnDisk(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).generic_string());
  return files;
}

std::string Bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> ExrChannelNames(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  EXPECT_TRUE(in);
  return in ? in->spec().channelnames : std::vector<std::string>{};
}

TEST(DatasetWriter, Ubo2003NamesFoldersAndGammaJpeg) {
  Material m = Tiny();
  const fs::path dir = FreshDir("ubo2003");
  const DatasetSummary summary = WriteDataset(m, dir);
  EXPECT_EQ(summary.images, 12);
  const std::set<std::string> files = FilesOnDisk(dir);
  EXPECT_EQ(files.size(), 12u);
  EXPECT_TRUE(files.count("tv000_pv000/00000 tl000 pl000 tv000 pv000.jpg"));
  EXPECT_TRUE(files.count("tv030_pv000/00005 tl045 pl000 tv030 pv000.jpg"));  // view 1, light 1
  EXPECT_TRUE(files.count("tv030_pv180/00011 tl045 pl240 tv030 pv180.jpg"));
  const std::vector<std::string> listed = DatasetFiles(m);
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), files);  // no temporaries left over
  const fs::path one = dir / "tv030_pv000/00005 tl045 pl000 tv030 pv000.jpg";
  const image::ImageSpec spec = image::ReadSpec(one.string());
  EXPECT_EQ(spec.format, "jpeg");
  EXPECT_EQ(spec.channels, 3);
  EXPECT_EQ(spec.storedType, image::PixelType::kU8);
  // Constant image: JPEG keeps it within 2 levels of round(255 * (albedo cos / pi)^(1/2.2)).
  const double linear = 0.8 / std::numbers::pi * std::cos(Radians(45));
  const double expected = 255.0 * std::pow(linear, 1.0 / 2.2);
  for (float v : image::ReadFloat(one.string()).pixels) EXPECT_NEAR(static_cast<double>(v) * 255.0, expected, 2.0);
}

TEST(DatasetWriter, UtiaPngIsSrgb) {
  Material m = Tiny();
  m.output.layout = Layout::kUtia;
  m.output.format = ImageFormat::kPng;
  const fs::path dir = FreshDir("utia_png");
  WriteDataset(m, dir);
  const fs::path one = dir / "tv030_pv180/tl045_pl120_tv030_pv180.png";
  ASSERT_TRUE(fs::exists(one));
  EXPECT_EQ(FilesOnDisk(dir).size(), 12u);
  const double linear = 0.8 / std::numbers::pi * std::cos(Radians(45));
  for (float v : image::ReadFloat(one.string()).pixels)
    EXPECT_NEAR(static_cast<double>(v) * 255.0, std::round(255.0 * SrgbEncode(linear)), 0.01);
}

TEST(DatasetWriter, UtiaExrXyzUsesTheRec709Matrix) {
  Material m = Tiny();
  m.albedo.colorA = {0.7f, 0.3f, 0.1f};
  m.albedo.colorB = m.albedo.colorA;
  m.output.layout = Layout::kUtia;
  m.output.format = ImageFormat::kExr;
  m.output.colorSpace = ColorSpace::kXyz;
  const fs::path dir = FreshDir("utia_xyz");
  WriteDataset(m, dir);
  const fs::path one = dir / "tv000_pv000/tl000_pl000_tv000_pv000.exr";
  EXPECT_EQ(ExrChannelNames(one), (std::vector<std::string>{"X", "Y", "Z"}));
  const std::vector<float> stored = image::ReadFloat(one.string()).pixels;
  const std::vector<float> truth = RenderImage(m, Deg(0, 0), Deg(0, 0));
  const double rgb[3] = {truth[0], truth[1], truth[2]};
  const double y = 0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2];
  EXPECT_NEAR(stored[1], y, 1e-6);
  EXPECT_NEAR(stored[0], 0.4124564 * rgb[0] + 0.3575761 * rgb[1] + 0.1804375 * rgb[2], 1e-6);
}

TEST(DatasetWriter, MultispectralExrKeepsEveryBand) {
  Material m = Tiny(8, 5);
  m.albedo.colorA = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
  m.albedo.colorB = m.albedo.colorA;
  const fs::path dir = FreshDir("multispectral");
  WriteDataset(m, dir);
  const fs::path one = dir / "tv030_pv000/tl045_pl000_tv030_pv000.exr";
  EXPECT_EQ(ExrChannelNames(one), (std::vector<std::string>{"S0", "S1", "S2", "S3", "S4"}));
  const image::FloatImage img = image::ReadFloat(one.string());
  EXPECT_EQ(img.spec.channels, 5);
  EXPECT_EQ(img.pixels, RenderImage(m, Deg(30, 0), Deg(45, 0)));
  m.output.format = ImageFormat::kPng;
  EXPECT_THROW(WriteDataset(m, FreshDir("multispectral_png")), Error);
}

TEST(DatasetWriter, AtriumHdrIsLinearFloatWithBonnNames) {
  Material m = Tiny();
  m.output.layout = Layout::kAtrium;
  m.output.format = ImageFormat::kHdr;
  m.output.intensity = 1000.0;
  m.specular.push_back({.color = {0.9f, 0.9f, 0.9f}, .alphaX = 0.02, .alphaY = 0.02});
  const fs::path dir = FreshDir("atrium");
  WriteDataset(m, dir);
  const fs::path one = dir / "tv030_pv180/00008 tl000 pl000 tv030 pv180.hdr";
  ASSERT_TRUE(fs::exists(one));
  EXPECT_EQ(image::ReadSpec(one.string()).format, "hdr");
  const std::vector<float> stored = image::ReadFloat(one.string()).pixels;
  const std::vector<float> truth = RenderImage(m, Deg(30, 180), Deg(0, 0));
  for (std::size_t k = 0; k < truth.size(); ++k)
    EXPECT_NEAR(stored[k], truth[k], 0.01 * static_cast<double>(truth[k]));  // RGBE: 8-bit mantissa
  EXPECT_GT(truth[0], 1.0f);                                                 // above the range of an 8-bit format
}

TEST(DatasetWriter, SameMaterialSameBytesWhateverTheThreads) {
  Material m = Tiny();
  m.albedo.pattern = Pattern::kNoise;
  m.heightField.enabled = true;
  m.defects.noiseSigma = 0.01;
  const fs::path a = FreshDir("determinism_a"), b = FreshDir("determinism_b");
  WriteDataset(m, a, {.threads = 1});
  WriteDataset(m, b, {.threads = 2});
  for (const std::string& f : DatasetFiles(m)) EXPECT_EQ(Bytes(a / f), Bytes(b / f)) << f;
}

TEST(DatasetWriter, MissingAndDuplicateDefects) {
  Material m = Tiny();
  m.defects.missing = {{1, 2}};
  m.defects.duplicates = {{2, 3}};
  const fs::path dir = FreshDir("defects");
  const DatasetSummary s = WriteDataset(m, dir);
  EXPECT_EQ(s.images, 12);
  EXPECT_FALSE(fs::exists(dir / "tv030_pv000/00006 tl045 pl120 tv030 pv000.jpg"));
  const fs::path original = dir / "tv030_pv180/00011 tl045 pl240 tv030 pv180.jpg";
  const fs::path duplicate = dir / "tv030_pv180/00012 tl045 pl240 tv030 pv180.jpg";
  ASSERT_TRUE(fs::exists(original));
  ASSERT_TRUE(fs::exists(duplicate));
  EXPECT_EQ(Bytes(original), Bytes(duplicate));
  EXPECT_EQ(FilesOnDisk(dir).size(), 12u);

  m.output.layout = Layout::kUtia;  // no running numbers: the duplicate spells azimuth + 360
  m.output.format = ImageFormat::kPng;
  const fs::path utia = FreshDir("defects_utia");
  WriteDataset(m, utia);
  EXPECT_TRUE(fs::exists(utia / "tv030_pv180/tl045_pl600_tv030_pv180.png"));
  EXPECT_FALSE(fs::exists(utia / "tv030_pv000/tl045_pl120_tv030_pv000.png"));
}

// Sensor noise: zero mean, the configured sigma (within 15 % over 8*8*3*12 samples), seeded.
TEST(DatasetWriter, SensorNoiseHasTheConfiguredSigma) {
  Material m = Tiny();
  m.output.layout = Layout::kUtia;
  m.output.format = ImageFormat::kExr;
  m.albedo.colorA.assign(3, 2.0f);  // far from 0, so that clipping at 0 never cuts the noise
  m.albedo.colorB = m.albedo.colorA;
  m.defects.noiseSigma = 0.05;
  const fs::path dir = FreshDir("noise");
  WriteDataset(m, dir);
  const Renderer r(m);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const Direction v : m.views)
    for (const Direction l : m.lights) {
      const fs::path f = dir / ViewFolderName(v) / ImageFileName(m.output, 0, v, l);
      const std::vector<float> stored = image::ReadFloat(f.string()).pixels, truth = r.Render(v, l);
      for (std::size_t k = 0; k < truth.size(); ++k, ++n) {
        const double d = static_cast<double>(stored[k]) - static_cast<double>(truth[k]);
        sum += d;
        sum2 += d * d;
      }
    }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sigma, 0.05, 0.0075);
}

TEST(DatasetWriter, LowJpegQualityGivesArtefacts) {
  Material m = Tiny(32);
  m.albedo.pattern = Pattern::kNoise;
  m.albedo.scale = 2;
  m.albedo.colorB.assign(3, 0.05f);
  m.views = {Deg(0, 0)};
  m.lights = {Deg(0, 0)};
  const auto error = [&](int quality) {
    m.defects.jpegQuality = quality;
    const fs::path dir = FreshDir(fmt::format("jpeg_q{}", quality));
    WriteDataset(m, dir);
    const std::vector<float> stored = image::ReadFloat((dir / DatasetFiles(m)[0]).string()).pixels;
    const std::vector<float> truth = RenderImage(m, Deg(0, 0), Deg(0, 0));
    double e = 0;
    for (std::size_t k = 0; k < truth.size(); ++k)
      e += std::abs(static_cast<double>(stored[k]) - GammaEncode(truth[k], 2.2));
    return e / static_cast<double>(truth.size());
  };
  EXPECT_GT(error(5), 3.0 * error(98));
}

TEST(DatasetWriter, RefusesAFullFolderUnlessReplacing) {
  Material m = Tiny();
  const fs::path dir = FreshDir("replace");
  WriteDataset(m, dir);
  EXPECT_THROW(WriteDataset(m, dir), Error);
  fs::create_directories(dir / "keep_me");
  m.views = {Deg(0, 0)};
  WriteDataset(m, dir, {.replace = true});
  EXPECT_TRUE(fs::exists(dir / "keep_me"));  // only tv###_pv### folders are removed
  EXPECT_FALSE(fs::exists(dir / "tv030_pv000"));
  EXPECT_EQ(FilesOnDisk(dir).size(), 4u);
}

TEST(DatasetWriter, DirectionsRoundingToOneNameAreRejected) {
  Material m = Tiny();
  m.lights = {Deg(45, 10.2), Deg(45, 10.4)};
  EXPECT_THROW(WriteDataset(m, FreshDir("collide")), Error);
}

}  // namespace
}  // namespace btf::synth
