// btfexport on real files: an onionBTF of known low-rank values and a golden codeBTF go out as
// DFMF, come back through the Preprocessor's Bonn reader and are compared, at the views whose
// lights fall on grid nodes, with the input records; bad inputs fail naming the file, writing nothing.
#include "library/formats/format_fixtures.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include "btfcut/formats/bonn_dfmf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "preprocess/bonn_btf_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace btf {
namespace {

constexpr double kPi = std::numbers::pi;

// 8x8 texels, 3 channels; a grid symmetric in alpha and beta, so that at view azimuths 0 and pi
// every Bonn light lies on a node: (alpha, beta) at azimuth 0 is (-alpha, -beta) at pi.
format::OnionBtfHeader OnionHeader() {
  format::OnionBtfHeader h;
  h.material.name = "export fixture";
  h.material.width = h.material.height = 8;
  h.material.channelNames = {"R", "G", "B"};
  h.material.dynamicRange = DynamicRange::kHdr;
  h.encoding = SampleEncoding{SampleType::kF32, Transfer::kLinear, 2.2f};
  h.discretization.viewAzimuths = {0.0, kPi / 2, kPi, 3 * kPi / 2};
  h.discretization.viewElevations = {0.2, 0.6, 1.0};
  h.discretization.alphas = {-1.2, -0.6, 0.0, 0.6, 1.2};
  h.discretization.betas = {-1.0, -0.5, 0.0, 0.5, 1.0};
  h.resampler = "fixture";
  return h;
}

// Rank 3 per channel plus noise of 1e-3 (relative to values near 1): a few components hold all
// but the noise.
std::vector<float> LowRankValues(const format::OnionBtfHeader& h) {
  const std::uint64_t texels = h.material.TexelCount(), perTexel = h.ValuesPerTexel();
  const std::vector<float> noise = test::RandomValues(texels * perTexel, -1e-3f, 1e-3f);
  std::vector<float> values(texels * perTexel);
  for (std::uint64_t t = 0; t < texels; ++t)
    for (std::uint64_t s = 0; s < perTexel; ++s) {
      const double x = double(t % 8) / 8, y = double(t / 8) / 8, u = double(s) / double(perTexel);
      values[t * perTexel + s] = static_cast<float>(1.0 + 0.5 * x * std::cos(7 * u) + 0.3 * y * std::sin(13 * u) +
                                                    0.2 * x * y * u + noise[t * perTexel + s]);
    }
  return values;
}

struct Decoded {
  std::vector<float> values;  // texel, view, light, channel
  std::size_t views = 0, lights = 0;
};
Decoded ReadBack(const std::string& btf) {
  preprocess::BonnReaderOptions options;
  options.file = btf;
  const preprocess::BonnBtfReader reader(options);
  Decoded d;
  d.views = reader.Views().size();
  d.lights = reader.Lights().size();
  d.values.resize(reader.Window().Texels() * reader.SamplesPerTexel());
  reader.Decode(0, reader.Window().Texels(), d.values);
  return d;
}

struct Comparison {
  double relativeRmse = 0, relativeMax = 0;
  std::size_t samples = 0;
};
// The Bonn samples at the views of azimuth 0 and pi against the records they must equal. Lights at
// |beta| = 90 degrees are skipped: there alpha is undefined and every alpha node is one direction.
Comparison CompareOnNodes(const Decoded& d, const format::OnionDiscretization& g, std::uint32_t channels,
                          const std::vector<float>& records) {
  const std::size_t elevations = g.viewElevations.size(), alphas = g.alphas.size(), betas = g.betas.size();
  const std::size_t perTexel = g.ValuesPerChannel() * channels;
  const std::size_t texels = records.size() / perTexel;
  EXPECT_EQ(d.lights, alphas * betas);
  double error = 0, energy = 0, worst = 0, largest = 0;
  Comparison c;
  for (std::size_t az = 0; az < g.viewAzimuths.size(); ++az) {
    const bool flipped = std::abs(g.viewAzimuths[az] - kPi) < 1e-9;
    if (g.viewAzimuths[az] != 0.0 && !flipped) continue;
    for (std::size_t el = 0; el < elevations; ++el)
      for (std::size_t a = 0; a < alphas; ++a)
        for (std::size_t b = 0; b < betas; ++b) {
          if (std::abs(std::abs(g.betas[b]) - kPi / 2) < 1e-6) continue;
          const std::size_t v = az * elevations + el, l = a * betas + b;
          const std::size_t ra = flipped ? alphas - 1 - a : a, rb = flipped ? betas - 1 - b : b;
          for (std::size_t t = 0; t < texels; ++t)
            for (std::uint32_t ch = 0; ch < channels; ++ch) {
              const double got = d.values[((t * d.views + v) * d.lights + l) * channels + ch];
              const double want = records[t * perTexel + ((v * alphas + ra) * betas + rb) * channels + ch];
              error += (got - want) * (got - want);
              energy += want * want;
              worst = std::max(worst, std::abs(got - want));
              largest = std::max(largest, std::abs(want));
              ++c.samples;
            }
        }
  }
  c.relativeRmse = std::sqrt(error / energy);
  c.relativeMax = worst / largest;
  return c;
}

class BtfexportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    header_ = OnionHeader();
    values_ = LowRankValues(header_);
    format::OnionBtfWriter writer(onion_, header_);
    writer.AppendLinear(values_);
    writer.Commit();
  }
  test::ToolResult Export(const std::string& in, const std::string& out, const std::string& flags) {
    return test::RunTool("btfexport", "'" + in + "' '" + out + "' " + flags, dir_.Path().string());
  }
  test::TempDir dir_;
  std::string onion_ = dir_.File("fixture.onionBTF");
  format::OnionBtfHeader header_;
  std::vector<float> values_;
};

// Full rank, f32 factors: only the SVD's float rounding remains (measured max 1.4e-6 of the largest
// sample, RMSE 3.8e-7; 1e-5 leaves seven times that). Also checks the sign conventions: at azimuth pi the light
// (alpha, beta) of azimuth 0 is read from the record's (-alpha, -beta).
TEST_F(BtfexportTest, FullRankOnionRoundTripIsExactOnNodes) {
  const std::string out = dir_.File("full.btf");
  const auto r = Export(onion_, out, "--components 0");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Decoded d = ReadBack(out);
  EXPECT_EQ(d.views, 12u);
  const Comparison c = CompareOnNodes(d, header_.discretization, 3, values_);
  EXPECT_GT(c.samples, 0u);
  EXPECT_LT(c.relativeMax, 1e-5) << "rmse " << c.relativeRmse;
  const format::bonn::DfmfFile file = format::bonn::ReadDfmf(out);
  EXPECT_EQ(file.channels[0].scalarBytes, 4);
  EXPECT_EQ(file.header.meta.channelNames, header_.material.channelNames);
}

// Four components of f16 (btflib's precision): the noise (1e-3 amplitude, RMS 5.8e-4 of values
// near 1.2) is what four components cannot hold, f16 adds about 2^-12 relative. Measured relative
// RMSE 5.9e-4 on the nodes (the tool reports 5.8e-4 over every view); bounded by 1.5e-3. The tool's own figure (against
// its resampled samples, over every view) must agree within a factor of two.
TEST_F(BtfexportTest, FourHalfComponentsWithinNoiseAndHalfPrecision) {
  const std::string out = dir_.File("k4.btf"), report = dir_.File("k4.json");
  const auto r = Export(onion_, out, "--components 4 --half --report '" + report + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Comparison c = CompareOnNodes(ReadBack(out), header_.discretization, 3, values_);
  EXPECT_LT(c.relativeRmse, 1.5e-3);
  EXPECT_GT(c.relativeRmse, 1e-4) << "four components cannot hold the noise";
  std::ifstream in(report);
  const nlohmann::json figures = nlohmann::json::parse(in);
  const double reported = figures["quality"]["relativeRmse"].get<double>();
  EXPECT_GT(reported, c.relativeRmse / 2);
  EXPECT_LT(reported, c.relativeRmse * 2);
  EXPECT_EQ(figures["output"]["components"], 4);
  // Per channel U 300 directions x 4 and S*V 64 texels x 4 in f16 (2.9 KB) against 230 KB of f32
  // records (measured: 11.8 KB against 231 KB); the header's sampling table is most of the rest.
  EXPECT_LT(std::filesystem::file_size(out), std::filesystem::file_size(onion_) / 4);
}

// Off the nodes (view azimuths pi/2 and 3 pi/2): records linear in alpha and beta are what bilinear
// interpolation reproduces exactly, so each Bonn sample must equal that function at the (alpha,
// beta) its light has at its view - computed here from the file's light directions. Lights that
// fall outside the grid (clamped to its edge) are skipped: 198 of the 300 (view, light) pairs are
// checked. Measured max error 6.7e-7 (values near 1).
TEST_F(BtfexportTest, OffNodeViewsInterpolateInTheirSlice) {
  const format::OnionDiscretization& g = header_.discretization;
  const auto linear = [](std::size_t view, double alpha, double beta, std::uint32_t channel) {
    return 1.0 + 0.2 * alpha + 0.1 * beta + 0.01 * double(view) + 0.05 * channel;
  };
  std::vector<float> values(values_.size());
  const std::size_t perTexel = header_.ValuesPerTexel();
  for (std::size_t t = 0; t < header_.material.TexelCount(); ++t)
    for (std::size_t v = 0; v < g.viewAzimuths.size() * g.viewElevations.size(); ++v)
      for (std::size_t a = 0; a < g.alphas.size(); ++a)
        for (std::size_t b = 0; b < g.betas.size(); ++b)
          for (std::uint32_t c = 0; c < 3; ++c)
            values[t * perTexel + ((v * g.alphas.size() + a) * g.betas.size() + b) * 3 + c] =
                static_cast<float>(linear(v, g.alphas[a], g.betas[b], c));
  const std::string linearOnion = dir_.File("linear.onionBTF"), out = dir_.File("linear.btf");
  {
    format::OnionBtfWriter writer(linearOnion, header_);
    writer.AppendLinear(values);
    writer.Commit();
  }
  ASSERT_EQ(Export(linearOnion, out, "--components 0").exitCode, 0);
  preprocess::BonnReaderOptions options;
  options.file = out;
  const preprocess::BonnBtfReader reader(options);
  const Decoded d = ReadBack(out);
  double worst = 0;
  std::size_t checked = 0;
  for (std::size_t v = 0; v < d.views; ++v)
    for (std::size_t l = 0; l < d.lights; ++l) {
      const geometry::OnionSlices at = geometry::SphericalToOnionSlices(reader.Views()[v].azimuth, reader.Lights()[l]);
      if (at.alpha < g.alphas.front() || at.alpha > g.alphas.back() || at.beta < g.betas.front() ||
          at.beta > g.betas.back())
        continue;
      for (std::uint32_t c = 0; c < 3; ++c) {
        const double got = d.values[(v * d.lights + l) * 3 + c];  // texel 0
        worst = std::max(worst, std::abs(got - linear(v, at.alpha, at.beta, c)));
        ++checked;
      }
    }
  EXPECT_GT(checked, d.views * d.lights * 3 / 2);  // most pairs lie inside the grid
  EXPECT_LT(worst, 1e-5);
}

// A codeBTF is decoded by the reference texel decoder first: the export must reproduce those
// decoded records (full rank, f32) on the nodes: measured max 7.0e-7 of the largest sample.
TEST_F(BtfexportTest, CodeBtfRoundTripMatchesTheDecodedRecords) {
  const std::string code = BTFCUT_EXPORT_GOLDEN_CODEBTF, out = dir_.File("code.btf");
  const auto r = Export(code, out, "--components 0");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const format::CodeBtf file = format::ReadCodeBtf(code);
  const std::vector<float> records = mlvq::TexelDecoder(file, code).DecodeAllTexels();
  const Comparison c = CompareOnNodes(ReadBack(out), file.discretization, file.material.Channels(), records);
  EXPECT_GT(c.samples, 0u);
  EXPECT_LT(c.relativeMax, 1e-5) << "rmse " << c.relativeRmse;
}

// Wrong kind, truncated input, missing file, impossible component count: exit 1, a message naming
// the file, and no output file (not even a temporary).
TEST_F(BtfexportTest, BadInputsFailCleanlyWithoutOutput) {
  const std::string temp = dir_.File("small.tempBTF");
  {
    const format::TempBtfHeader h = test::SmallTempHeader(SampleType::kF32);
    format::TempBtfWriter writer(temp, h);
    const std::vector<float> v = test::RandomValues(h.SamplesPerTexel() * h.material.TexelCount(), 0.0f, 1.0f);
    writer.AppendRaw(std::as_bytes(std::span(v)));
    writer.Commit();
  }
  std::vector<char> bytes = test::ReadAll(onion_);
  bytes.resize(bytes.size() / 2);
  const std::string truncated = dir_.File("truncated.onionBTF");
  test::WriteAll(truncated, bytes);
  const std::string outDir = dir_.File("out");
  for (const auto& [in, flags, expect] : {std::tuple<std::string, std::string, std::string>{temp, "", "small.tempBTF"},
                                          {truncated, "", "truncated.onionBTF"},
                                          {dir_.File("missing.codeBTF"), "", "missing.codeBTF"},
                                          {onion_, "--components 100000", "components"},
                                          {onion_, "--memory-budget 64KiB", "--memory-budget"}}) {
    const auto r = Export(in, outDir + "/x.btf", flags);
    EXPECT_EQ(r.exitCode, 1) << in << ": " << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
    EXPECT_TRUE(!std::filesystem::exists(outDir) || std::filesystem::is_empty(outDir)) << in;
  }
  const auto help = test::RunTool("btfexport", "--help", dir_.Path().string());
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--components"), std::string::npos);
}

}  // namespace
}  // namespace btf
