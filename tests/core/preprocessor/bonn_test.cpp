// The Bonn readers (DFMF, FMF, PVF, BDI) on files the Synthesizer writes from a known ground truth:
// round trips with half and float factors, every colour model, both factor orientations, the
// cosine flag, the legacy PVF header, crops, sparse BDI masks; then truncated and corrupted files,
// which must fail cleanly.
#include "test_sets.h"

#include "btfcut/errors.h"
#include "btfcut/formats/bonn_bdi.h"
#include "btfcut/formats/bonn_dfmf.h"
#include "btfcut/formats/bonn_pvf.h"
#include "btfcut/formats/temp_btf.h"
#include "support/run_tool.h"
#include "synth/bonn_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace btf::preprocess::test {
namespace {

namespace bonn = format::bonn;

// 4x4 texels keep the factorisation and the loops quick; the directions are TinyMaterial's
// (4 views x 5 lights, 45-degree lights so that the cosine matters).
synth::Material SmallMaterial() {
  synth::Material m = TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg);
  m.width = m.height = 4;
  return m;
}

PreprocessorConfig BonnConfig(const fs::path& in, const fs::path& out) {
  PreprocessorConfig config;
  BonnReaderOptions& bonn = config.bonn.emplace();
  bonn.file = in.string();
  bonn.outputType = OutputType::kF32;
  config.outputPath = out.string();
  config.reshape.memoryBudget = std::uint64_t{512} << 20;
  config.reshape.decodeThreads = 2;
  return config;
}

std::vector<float> Decoded(const fs::path& tempBtf) {
  format::TempBtfReader reader(tempBtf.string());
  std::vector<float> values(reader.Header().material.TexelCount() * reader.Header().SamplesPerTexel());
  reader.ReadLinear(0, reader.Header().material.TexelCount(), values);
  return values;
}

float MaxAbs(const std::vector<float>& values) {
  float m = 0;
  for (float v : values) m = std::max(m, std::abs(v));
  return m;
}

// Largest |a - b| over the tensor, relative to the largest |b|.
double RelativeError(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, double(std::abs(a[i] - b[i])));
  return worst / double{MaxAbs(b)};
}

class BonnFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = FreshDir(); }
  // Writes `material` with `options`, preprocesses it, returns the decoded samples.
  std::vector<float> RoundTrip(const synth::Material& material, const synth::BonnOptions& options,
                               BonnReaderOptions* adjust = nullptr) {
    const fs::path file = dir_ / "set.btf", out = dir_ / "set.tempBTF";
    synth::WriteBonnFile(material, options, file.string(), 1);
    PreprocessorConfig config = BonnConfig(file, out);
    if (adjust) {
      adjust->file = config.bonn->file;
      adjust->outputType = OutputType::kF32;
      config.bonn = *adjust;
    }
    const PreprocessResult result = RunPreprocessor(config, nullptr);
    // The file stores f32 radians: 1e-6 is a few of their rounding steps.
    EXPECT_EQ(result.header.views.size(), material.views.size());
    for (std::size_t v = 0; v < std::min(result.header.views.size(), material.views.size()); ++v) {
      EXPECT_NEAR(result.header.views[v].elevation, material.views[v].elevation, 1e-6);
      EXPECT_NEAR(result.header.views[v].azimuth, material.views[v].azimuth, 1e-6);
    }
    return Decoded(out);
  }
  // SmallMaterial through float factors and `options` otherwise: the largest error relative to
  // the largest sample.
  double FloatError(synth::BonnOptions options) {
    options.scalarBytes = 4;
    const synth::Material m = SmallMaterial();
    return RelativeError(RoundTrip(m, options), synth::RenderTensor(m));
  }
  fs::path dir_;
};

// Float factors of full rank: only the SVD's float rounding separates the decoded samples from
// the truth (measured 4.3e-7 of the largest value; 1e-5 leaves twenty times that).
TEST_F(BonnFiles, DfmfFloatRoundTripIsExact) { EXPECT_LT(FloatError({}), 1e-5); }

// Half factors (what btflib writes): 11-bit mantissas on both factors of up to 16 products.
// Measured 5.2e-4 of the largest sample; 2e-3 (four 2^-11 steps) bounds it with room.
TEST_F(BonnFiles, DfmfHalfRoundTripWithinHalfPrecision) {
  const synth::Material m = SmallMaterial();
  synth::BonnOptions options;
  const double error = RelativeError(RoundTrip(m, options), synth::RenderTensor(m));
  EXPECT_LT(error, 2e-3);
  EXPECT_GT(error, 0.0) << "half factors cannot be exact: were floats written?";
}

TEST_F(BonnFiles, DfmfTransposedFactorsDecodeTheSame) {
  synth::BonnOptions options;
  options.directionsInU = false;
  EXPECT_LT(FloatError(options), 1e-5);
}

// FMF: one factorisation of all channels, in both orientations (channel folded into the direction
// rows, or into the texel rows), and with its log dynamic-range reduction flag.
TEST_F(BonnFiles, FmfRoundTrips) {
  for (bool directionsInU : {true, false}) {
    for (bool log : {false, true}) {
      synth::BonnOptions options;
      options.variant = synth::BonnVariant::kFmf;
      options.directionsInU = directionsInU;
      options.logDynamicRange = log;
      EXPECT_LT(FloatError(options), 1e-5) << "directions in U " << directionsInU << ", log " << log;
    }
  }
}

// PVF: a centred PCA per view, in both orientations (weights per texel or per light), with the
// current and the legacy header; float factors of full rank, so only float rounding remains
// (measured 5.4e-8 of the largest sample in every case).
TEST_F(BonnFiles, PvfRoundTrips) {
  for (bool texelsInWeights : {true, false}) {
    for (bool legacy : {false, true}) {
      synth::BonnOptions options;
      options.variant = synth::BonnVariant::kPvf;
      options.directionsInU = texelsInWeights;
      options.legacyHeader = legacy;
      EXPECT_LT(FloatError(options), 1e-5) << "texels in weights " << texelsInWeights << ", legacy " << legacy;
      const bonn::PvfFile file = bonn::ReadPvf((dir_ / "set.btf").string());
      EXPECT_EQ(file.legacy, legacy);
      EXPECT_EQ(file.views[0].texelsInWeights, texelsInWeights);
    }
  }
  synth::BonnOptions cosine;
  cosine.variant = synth::BonnVariant::kPvf;
  cosine.cosineFlag = true;
  EXPECT_LT(FloatError(cosine), 1e-5) << "cosine flag";
}

// Half factors: mean, components and weights each rounded to 11 bits. Measured 2.7e-4 of the
// largest sample; 2e-3 bounds it as for DFMF.
TEST_F(BonnFiles, PvfHalfWithinHalfPrecision) {
  const synth::Material m = SmallMaterial();
  synth::BonnOptions options;
  options.variant = synth::BonnVariant::kPvf;
  const double half = RelativeError(RoundTrip(m, options), synth::RenderTensor(m));
  EXPECT_LT(half, 2e-3);
  EXPECT_GT(half, 0.0) << "half factors cannot be exact: were floats written?";
  format::TempBtfReader header((dir_ / "set.tempBTF").string());
  EXPECT_EQ(header.Header().material.source.rfind("bonn-PVF", 0), 0u) << header.Header().material.source;
}

// Component counts: with weights per texel each view's texels x (light, channel) matrix is, after
// centring, of rank one here (an albedo mixed from two colours times one shading per light), so
// one component is exact - only with the mean added back. With weights per light, the 5 centred
// lights span 4 dimensions: one component must cost accuracy (measured 3.4e-2), four are exact.
TEST_F(BonnFiles, PvfComponentCounts) {
  synth::BonnOptions options;
  options.variant = synth::BonnVariant::kPvf;
  options.components = 1;
  EXPECT_LT(FloatError(options), 1e-5) << "weights per texel, one component";
  options.directionsInU = false;
  EXPECT_GT(FloatError(options), 1e-2) << "weights per light, one component";
  options.components = 4;
  EXPECT_LT(FloatError(options), 1e-5) << "weights per light, four components";
}

// Every supported colour model through writer and reader, float factors: measured 1.1e-7 to
// 4.3e-7 of the largest sample; 1e-5 is far below what a wrong matrix or epsilon gives (> 1e-3).
TEST_F(BonnFiles, DfmfEveryColorModel) {
  for (auto model : {bonn::ColorModel::kRgb, bonn::ColorModel::kYuv, bonn::ColorModel::kPca, bonn::ColorModel::kYcocg,
                     bonn::ColorModel::kYlogUv, bonn::ColorModel::kYlogUlogVlog, bonn::ColorModel::kYlogUdivYVdivY,
                     bonn::ColorModel::kLogRgb}) {
    synth::BonnOptions options;
    options.colorModel = model;
    EXPECT_LT(FloatError(options), 1e-5) << ToString(model);
  }
}

// The file stores radiance times cos(theta_light) (45-degree lights: 0.71); the reader divides it out.
TEST_F(BonnFiles, CosineFlagIsDividedOut) {
  synth::BonnOptions options;
  options.cosineFlag = true;
  EXPECT_LT(FloatError(options), 1e-5);
}

// A log epsilon other than the file's writer used shifts every sample: the option is not ignored.
TEST_F(BonnFiles, LogEpsilonMatters) {
  const synth::Material m = SmallMaterial();
  synth::BonnOptions options;
  options.scalarBytes = 4;
  options.colorModel = bonn::ColorModel::kLogRgb;
  options.logEpsilon = 1e-2;
  BonnReaderOptions reader;
  reader.logEpsilon = 1e-2;
  const std::vector<float> truth = synth::RenderTensor(m);
  EXPECT_LT(RelativeError(RoundTrip(m, options, &reader), truth), 1e-5);
  reader.logEpsilon = 1e-5;
  EXPECT_GT(RelativeError(RoundTrip(m, options, &reader), truth), 1e-3);
}

TEST_F(BonnFiles, CropKeepsTheWindow) {
  const synth::Material m = TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg);  // 8x8
  const std::vector<float> truth = synth::RenderTensor(m);
  const std::size_t spt = m.views.size() * m.lights.size() * 3;
  // FMF with (texel, channel) rows and PVF with (texel, channel) components exercise the window
  // on a factor whose rows pair texels with channels.
  for (const auto& [variant, directionsInU] : {std::pair{synth::BonnVariant::kDfmf, true},
                                               {synth::BonnVariant::kFmf, false},
                                               {synth::BonnVariant::kPvf, true},
                                               {synth::BonnVariant::kPvf, false},
                                               {synth::BonnVariant::kBdi, true}}) {
    synth::BonnOptions options;
    options.variant = variant;
    options.scalarBytes = 4;
    options.directionsInU = directionsInU;
    BonnReaderOptions reader;
    reader.crop = bonn::TexelWindow{2, 3, 5, 4};
    const std::vector<float> decoded = RoundTrip(m, options, &reader);
    ASSERT_EQ(decoded.size(), 5 * 4 * spt);
    format::TempBtfReader header((dir_ / "set.tempBTF").string());
    EXPECT_EQ(header.Header().material.width, 5u);
    EXPECT_EQ(header.Header().material.height, 4u);
    double worst = 0;
    for (std::size_t y = 0; y < 4; ++y)
      for (std::size_t x = 0; x < 5; ++x)
        for (std::size_t s = 0; s < spt; ++s)
          worst = std::max(worst,
                           double(std::abs(decoded[(y * 5 + x) * spt + s] - truth[((y + 3) * 8 + x + 2) * spt + s])));
    // BDI stores halves: 2^-11 relative to samples below 1 (measured 2.9e-4); DFMF here floats.
    EXPECT_LT(worst, 1e-3) << static_cast<int>(variant) << " directions in U " << directionsInU;
  }
}

// Sparse BDI: absent texels come back black, the others within half precision (2^-11 relative,
// samples below 1); 3 scan lines per chunk leave a short last chunk.
TEST_F(BonnFiles, BdiSparseMaskAndChunks) {
  const synth::Material m = SmallMaterial();
  synth::BonnOptions options;
  options.variant = synth::BonnVariant::kBdi;
  options.scanLinesPerChunk = 3;
  options.mask.assign(16, 1);
  options.mask[5] = options.mask[10] = 0;
  const std::vector<float> decoded = RoundTrip(m, options);
  const std::vector<float> truth = synth::RenderTensor(m);
  const std::size_t spt = truth.size() / 16;
  for (std::size_t t = 0; t < 16; ++t) {
    for (std::size_t s = 0; s < spt; ++s) {
      const float expected = options.mask[t] ? truth[t * spt + s] : 0.0f;
      ASSERT_NEAR(decoded[t * spt + s], expected, std::abs(expected) * 1e-3f + 1e-6f) << "texel " << t;
    }
  }
}

TEST_F(BonnFiles, HalfOverflowNamesF32) {
  synth::Material m = SmallMaterial();
  m.output.intensity = 1e6;  // samples of ~1e5
  synth::BonnOptions options;
  options.scalarBytes = 4;
  const fs::path file = dir_ / "bright.btf";
  synth::WriteBonnFile(m, options, file.string(), 1);
  PreprocessorConfig config = BonnConfig(file, dir_ / "out" / "bright.tempBTF");
  config.bonn->outputType = OutputType::kF16;
  try {
    RunPreprocessor(config, nullptr);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("f32"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(FilesUnder(dir_ / "out").empty());
  config.bonn->outputType = OutputType::kF32;
  RunPreprocessor(config, nullptr);
  EXPECT_LT(RelativeError(Decoded(dir_ / "out" / "bright.tempBTF"), synth::RenderTensor(m)), 1e-5);
}

TEST_F(BonnFiles, GrazingLightWithCosineFlagIsRefused) {
  synth::Material m = SmallMaterial();
  m.lights.push_back({std::numbers::pi / 2, 0.0});
  synth::BonnOptions options;
  options.cosineFlag = true;
  const fs::path file = dir_ / "grazing.btf";
  synth::WriteBonnFile(m, options, file.string(), 1);
  BonnReaderOptions reader;
  reader.file = file.string();
  try {
    BonnBtfReader{reader};
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(e.Field(), "cosine flag") << e.what();
  }
}

// btflib writes 9 floats per rotation but its BDI reader takes 3; files of both kinds must read.
TEST_F(BonnFiles, RotationsOfThreeOrNineFloats) {
  const synth::Material m = SmallMaterial();
  const fs::path file = dir_ / "rot.btf";
  synth::BonnOptions options;
  options.scalarBytes = 4;
  synth::WriteBonnFile(m, options, file.string(), 1);
  bonn::DfmfFile dfmf = bonn::ReadDfmf(file.string());
  dfmf.header.rotations = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 0, -1, 0, 0, 0, 0, 1}};
  bonn::WriteDfmf(file.string(), dfmf);
  // The rotation block starts after signature, meta data, sampling and extent.
  io::ByteWriter head;
  bonn::PutMetaData(head, dfmf.header.meta);
  bonn::PutSamplingAndExtent(head, dfmf.header);
  const std::size_t rotations = 10 + head.Bytes().size() + 4;
  std::vector<std::byte> bytes = ReadAll(file);
  std::vector<std::byte> three(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(rotations));
  for (int r = 0; r < 2; ++r) {
    const auto at = bytes.begin() + static_cast<std::ptrdiff_t>(rotations + r * 36);
    three.insert(three.end(), at, at + 12);
  }
  three.insert(three.end(), bytes.begin() + static_cast<std::ptrdiff_t>(rotations + 72), bytes.end());
  std::ofstream(dir_ / "rot3.btf", std::ios::binary)
      .write(reinterpret_cast<const char*>(three.data()), static_cast<std::streamsize>(three.size()));
  const bonn::DfmfFile nine = bonn::ReadDfmf(file.string());
  const bonn::DfmfFile fewer = bonn::ReadDfmf((dir_ / "rot3.btf").string());
  ASSERT_EQ(nine.header.rotations.size(), 2u);
  ASSERT_EQ(fewer.header.rotations.size(), 2u);
  EXPECT_EQ(nine.header.rotations[1][3], -1.0f);
  EXPECT_EQ(fewer.header.rotations[1][0], 0.0f);
  EXPECT_EQ(fewer.header.rotations[1][1], 1.0f);
  EXPECT_EQ(nine.channels[2].texels, fewer.channels[2].texels);
}

TEST_F(BonnFiles, UnknownSignatureAndEmptyHeader) {
  const fs::path file = dir_ / "x.btf";
  BonnReaderOptions reader;
  reader.file = file.string();
  for (const auto& [text, field] : {std::pair<std::string, std::string>{"!XYZ0000000000", "signature"},
                                    {"!PVF06FCR" + std::string(64, '\0'), "meta data version"},
                                    {"", "signature"}}) {
    std::ofstream(file, std::ios::binary) << text;
    try {
      BonnBtfReader{reader};
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const DataError& e) {
      EXPECT_EQ(e.Field(), field) << e.what();
      EXPECT_EQ(e.File(), file.string());
    }
  }
}

// Every prefix of a small file must be a DataError naming the file (never a crash or a decode);
// every single-byte corruption either fails cleanly or decodes to finite samples.
void TruncateAndCorrupt(const fs::path& file) {
  const std::vector<std::byte> bytes = ReadAll(file);
  const fs::path broken = file.parent_path() / "broken.btf";
  BonnReaderOptions options;
  options.file = broken.string();
  const auto attempt = [&](const std::vector<std::byte>& content) -> bool {
    std::ofstream(broken, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(content.data()), static_cast<std::streamsize>(content.size()));
    try {
      const BonnBtfReader reader(options);
      std::vector<float> values(reader.Window().Texels() * reader.SamplesPerTexel());
      reader.Decode(0, reader.Window().Texels(), values);
      for (float v : values)
        if (!std::isfinite(v)) ADD_FAILURE() << "a non-finite sample escaped";
      return true;
    } catch (const DataError& e) {
      EXPECT_EQ(e.File(), broken.string()) << e.what();
      return false;
    }
  };
  for (std::size_t length = 0; length < bytes.size(); length += (length < 2048 ? 1 : 61)) {
    EXPECT_FALSE(attempt({bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length)})) << length;
  }
  int decoded = 0;
  for (std::size_t at = 0; at < std::min<std::size_t>(bytes.size(), 1500); at += 2) {
    std::vector<std::byte> corrupt = bytes;
    corrupt[at] ^= std::byte{0xA5};
    decoded += attempt(corrupt) ? 1 : 0;
  }
  EXPECT_GT(decoded, 0) << "no corruption decoded: do the loops test anything but the signature?";
}

// 2x2 texels and 2 components keep each file under 1 KB, so every prefix is tried.
void WriteTinyAndBreak(const fs::path& dir, synth::BonnVariant variant, bool directionsInU = true,
                       bool legacyHeader = false) {
  synth::Material m = SmallMaterial();
  m.width = m.height = 2;
  synth::BonnOptions options;
  options.variant = variant;
  options.directionsInU = directionsInU;
  options.legacyHeader = legacyHeader;
  options.components = 2;
  options.scanLinesPerChunk = 1;
  synth::WriteBonnFile(m, options, (dir / "small.btf").string(), 1);
  TruncateAndCorrupt(dir / "small.btf");
}

TEST_F(BonnFiles, DfmfTruncationAndCorruption) { WriteTinyAndBreak(dir_, synth::BonnVariant::kDfmf); }
TEST_F(BonnFiles, FmfTruncationAndCorruption) { WriteTinyAndBreak(dir_, synth::BonnVariant::kFmf); }
TEST_F(BonnFiles, PvfTruncationAndCorruption) {
  WriteTinyAndBreak(dir_, synth::BonnVariant::kPvf);
  WriteTinyAndBreak(dir_, synth::BonnVariant::kPvf, false);
  WriteTinyAndBreak(dir_, synth::BonnVariant::kPvf, true, true);
}
TEST_F(BonnFiles, BdiTruncationAndCorruption) { WriteTinyAndBreak(dir_, synth::BonnVariant::kBdi); }

// The tools as users run them: the bundled UBO2014-like material through `synthesizer --bonn`,
// then the bundled preprocess_bonn.xml; the 151 x 151 table arrives with azimuths in [0, 2 pi).
TEST_F(BonnFiles, ExecutablesWithTheBundledConfig) {
  const std::string data = std::getenv("BTFCUT_DATA_DIR") ? std::getenv("BTFCUT_DATA_DIR") : "data";
  for (const char* variant : {"dfmf", "bdi"}) {
    const fs::path file = dir_ / (std::string(variant) + ".btf"), out = dir_ / (std::string(variant) + ".tempBTF");
    const auto synth = btf::test::RunTool(
        "synthesizer",
        fmt::format("'{}/materials/ubo2014_dome.xml' --bonn {} --components 24 '{}'", data, variant, file.string()),
        dir_.string());
    ASSERT_EQ(synth.exitCode, 0) << synth.err;
    const auto run = btf::test::RunTool(
        "preprocessor", fmt::format("'{}/configs/preprocess_bonn.xml' '{}' '{}'", data, file.string(), out.string()),
        dir_.string());
    ASSERT_EQ(run.exitCode, 0) << run.err;
    format::TempBtfReader reader(out.string());
    const format::TempBtfHeader& h = reader.Header();
    EXPECT_EQ(h.views.size(), 151u);
    EXPECT_EQ(h.lights.size(), 151u);
    EXPECT_EQ(h.encoding.type, SampleType::kF16);
    for (const auto& d : h.lights) {
      EXPECT_GE(d.azimuth, 0.0);
      EXPECT_LT(d.azimuth, 2 * std::numbers::pi);
      EXPECT_LE(d.elevation, 75.0 * std::numbers::pi / 180 + 1e-6);
    }
  }
  const auto bad = btf::test::RunTool("preprocessor",
                                      fmt::format("'{}/configs/preprocess_bonn.xml' '{}' '{}'", data,
                                                  (dir_ / "missing.btf").string(), (dir_ / "x.tempBTF").string()),
                                      dir_.string());
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("missing.btf"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace btf::preprocess::test
