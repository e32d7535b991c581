// Whole Resampler runs on analytic tempBTFs: accuracy inside the measurement, HDR and multispectral
// pass-through, batches under the memory budget, and the executable with the bundled configs.
#include "resample/resampler.h"

#include "analytic_btf.h"
#include "btfcut/errors.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace btf::resample {
namespace {

ResamplerConfig SmallConfig(const test::TempDir& dir, InterpolatorType type) {
  ResamplerConfig config;
  config.input = dir.File("in.tempBTF");
  config.output = dir.File("out.onionBTF");
  config.discretization = {8, 4, 7, 7};
  config.interpolator.type = type;
  config.interpolator.k = type == InterpolatorType::kNearest ? 1 : 8;
  config.memoryBudget = 64ull << 20;
  return config;
}

struct Errors {
  double rms = 0;
  double max = 0;
  double relativeRms = 0;
};

// Error of every grid value whose view and light lie inside the measured range (75 deg).
Errors CompareWithTruth(const std::string& path, const test::AnalyticBtf& spec) {
  const double limit = 75.0 * geometry::kPi / 180.0 + 1e-9;
  double sum = 0, sumTruth = 0, worst = 0;
  std::size_t n = 0;
  test::ForEachOnionValue(path, [&](const geometry::Spherical& view, const geometry::Spherical& light, std::uint64_t t,
                                    std::uint32_t c, float value) {
    if (view.elevation > limit || light.elevation > limit) return;
    const double truth = spec.value(view, light, t, c);
    const double error = double{value} - truth;
    sum += error * error;
    sumTruth += truth * truth;
    worst = std::max(worst, std::abs(error));
    ++n;
  });
  return {std::sqrt(sum / static_cast<double>(n)), worst, std::sqrt(sum / sumTruth)};
}

TEST(Resampler, RbfIsAccurateInsideTheMeasurementAndNearestIsCoarser) {
  test::TempDir dir;
  const test::AnalyticBtf spec;
  test::WriteAnalyticBtf(dir.File("in.tempBTF"), spec);
  RunResampler(SmallConfig(dir, InterpolatorType::kRbfCpu));
  const Errors rbf = CompareWithTruth(dir.File("out.onionBTF"), spec);
  RunResampler(SmallConfig(dir, InterpolatorType::kNearest));
  const Errors nearest = CompareWithTruth(dir.File("out.onionBTF"), spec);
  EXPECT_LT(rbf.relativeRms, 0.01);
  EXPECT_LT(rbf.relativeRms, 0.5 * nearest.relativeRms);
  EXPECT_LT(nearest.relativeRms, 0.15);
}

TEST(Resampler, HdrAndMultispectralPassThrough) {
  test::TempDir dir;
  test::AnalyticBtf spec;
  spec.channels = 5;
  spec.width = 2;
  spec.height = 1;
  const format::TempBtfHeader in = test::WriteAnalyticBtf(dir.File("in.tempBTF"), spec);
  ResamplerConfig config = SmallConfig(dir, InterpolatorType::kRbfCpu);
  config.encoding = SampleType::kF16;
  RunResampler(config);
  format::OnionBtfReader reader(config.output);
  EXPECT_EQ(reader.Header().material, in.material);  // channel names, colour space, HDR flag
  EXPECT_EQ(reader.Header().encoding.type, SampleType::kF16);
  EXPECT_NE(reader.Header().resampler.find("rbf-cpu k=8"), std::string::npos);
  // The measured counts travel on, for the compression ratio's raw size.
  EXPECT_EQ(reader.Header().sourceViews, in.views.size());
  EXPECT_EQ(reader.Header().sourceLights, in.lights.size());
  const Errors errors = CompareWithTruth(config.output, spec);  // values up to ~6: no clipping at 1
  EXPECT_LT(errors.relativeRms, 0.01);
}

TEST(Resampler, BatchesUnderTheBudgetGiveTheSameResult) {
  test::TempDir dir;
  const test::AnalyticBtf spec;
  const format::TempBtfHeader in = test::WriteAnalyticBtf(dir.File("in.tempBTF"), spec);
  ResamplerConfig config = SmallConfig(dir, InterpolatorType::kRbfCpu);
  const ResampleResult whole = RunResampler(config);
  EXPECT_EQ(whole.plan.texels, 6u);
  std::vector<float> a(6 * 8 * 4 * 7 * 7 * 3), b(a.size());
  format::OnionBtfReader(config.output).ReadLinear(0, 6, a);
  // A budget that holds the geometry and two texels: three batches.
  config.memoryBudget = whole.plan.fixedBytes + 2 * whole.plan.bytesPerTexel + 100;
  const ResampleResult batched = RunResampler(config);
  EXPECT_EQ(batched.plan.texels, 2u);
  EXPECT_LE(batched.plan.PlannedBytes(), config.memoryBudget);
  format::OnionBtfReader(config.output).ReadLinear(0, 6, b);
  EXPECT_EQ(a, b);
  config.memoryBudget = whole.plan.fixedBytes;
  EXPECT_THROW(RunResampler(config), Error);
}

TEST(Resampler, OutsideTreatmentZero) {
  test::TempDir dir;
  test::AnalyticBtf spec;
  spec.width = 1;
  spec.height = 1;
  test::WriteAnalyticBtf(dir.File("in.tempBTF"), spec);
  ResamplerConfig config = SmallConfig(dir, InterpolatorType::kRbfCpu);
  config.outside = {OutsideTreatment::kZero, OutsideTreatment::kZero};
  RunResampler(config);
  format::OnionBtfReader reader(config.output);
  const auto& h = reader.Header();
  std::vector<float> values(h.ValuesPerTexel());
  reader.ReadLinear(0, 1, values);
  // The last view elevation row (90 deg) is outside the measured 75 deg: all zero.
  for (std::size_t a = 0; a < 8; ++a)
    for (std::size_t i = 0; i < 7; ++i)
      for (std::size_t j = 0; j < 7; ++j) EXPECT_EQ(values[h.ValueIndex(a, 3, i, j, 0)], 0.0f);
  EXPECT_GT(values[h.ValueIndex(0, 1, 3, 3, 0)], 0.0f);  // inside: a real value
}

// tests/support/test_main.cpp sets BTFCUT_DATA_DIR and BTFCUT_BIN_DIR for this build tree.
std::string EnsureToolEnvironment() { return std::getenv("BTFCUT_DATA_DIR"); }

TEST(ResamplerTool, RunsTheBundledConfigs) {
  test::TempDir dir;
  test::AnalyticBtf spec;
  spec.width = 2;
  spec.height = 1;
  const std::string in = dir.File("in.tempBTF");
  test::WriteAnalyticBtf(in, spec);
  const std::string data = EnsureToolEnvironment();
  for (const char* name : {"resample.xml", "resample_nn.xml", "resample_rbf_cl.xml"}) {
    const std::string out = dir.File(std::string(name) + ".onionBTF");
    const std::string report = dir.File(std::string(name) + ".json");
    const test::ToolResult result = test::RunTool(
        "resampler", data + "/configs/" + name + " " + in + " " + out + " --report " + report + " --quiet",
        dir.Path().string());
    ASSERT_EQ(result.exitCode, 0) << name << ": " << result.err;
    format::OnionBtfReader reader(out);
    EXPECT_EQ(reader.Header().discretization.ValuesPerChannel(), 13552u);
    const nlohmann::json json = nlohmann::json::parse(test::Slurp(report));
    EXPECT_GT(json["throughput"]["mbPerSecond"].get<double>(), 0.0) << json.dump();
  }
  // A typo in the config is an error naming file:line (strict configs), exit code 1.
  const std::string bad = dir.File("bad.xml");
  std::ofstream(bad) << "<BTFCut version=\"1.0\"><Resampler><Input file=\"BTFCUT_ARG1\"/>"
                        "<Output file=\"BTFCUT_ARG2\"/><Interpolator type=\"nearest\" kk=\"3\"/></Resampler></BTFCut>";
  const test::ToolResult result =
      test::RunTool("resampler", bad + " " + in + " " + dir.File("x.onionBTF"), dir.Path().string());
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("kk"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace btf::resample
