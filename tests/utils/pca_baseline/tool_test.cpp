// pca_baseline as users run it, on a real material: the Synthesizer's default material at 4 x 4
// texels, preprocessed and resampled by the real tools, then compress / decode / quality / bench
// and bad input, checking the reports against the files.
#include "pca_test_data.h"

#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/pca_btf.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>

namespace btf {
namespace {

std::string DataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

// One real onionBTF for the whole suite (the chain takes a few seconds).
class PcaTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    std::string material = test::Slurp(DataDir() + "/materials/default.xml");
    material =
        std::regex_replace(material, std::regex("width=\"[0-9]+\" height=\"[0-9]+\""), "width=\"4\" height=\"4\"");
    std::ofstream(dir_->File("material.xml")) << material;
    const auto run = [](const char* tool, const std::string& arguments) {
      const test::ToolResult r = test::RunTool(tool, arguments + " --quiet", dir_->Path().string());
      ASSERT_EQ(r.exitCode, 0) << tool << ": " << r.err;
    };
    run("synthesizer", fmt::format("'{}' '{}'", dir_->File("material.xml"), dir_->File("raw")));
    run("preprocessor", fmt::format("{}/configs/preprocess_ubo2003.xml '{}' '{}'", DataDir(), dir_->File("raw"),
                                    dir_->File("m.tempBTF")));
    run("resampler", fmt::format("{}/configs/resample.xml '{}' '{}'", DataDir(), dir_->File("m.tempBTF"), Onion()));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    if (!std::filesystem::exists(Onion())) GTEST_FAIL() << "the chain did not produce the onionBTF";
  }
  static std::string Onion() { return dir_->File("m.onionBTF"); }
  static test::ToolResult Pca(const std::string& arguments) {
    return test::RunTool("pca_baseline", arguments, dir_->Path().string());
  }
  static nlohmann::json Report(const std::string& path) { return nlohmann::json::parse(test::Slurp(path)); }
  static test::TempDir* dir_;
};
test::TempDir* PcaTool::dir_ = nullptr;

TEST_F(PcaTool, CompressReportsSizesRatioTimeAndQualityThatMatchTheFiles) {
  const std::string out = dir_->File("k3.pcaBTF"), report = dir_->File("k3.json");
  const test::ToolResult r = Pca(fmt::format("compress '{}' '{}' --components 3 --report '{}'", Onion(), out, report));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = Report(report);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["output"]["bytes"].get<std::uint64_t>(), std::filesystem::file_size(out));
  const format::OnionBtfReader onion(Onion());
  const auto& h = onion.Header();
  // The Compressor's convention: views x lights x texels x channels x 1 byte (LDR).
  const std::uint64_t raw =
      std::uint64_t{h.sourceViews} * h.sourceLights * h.material.TexelCount() * h.material.Channels();
  EXPECT_EQ(j["raw"]["bytes"].get<std::uint64_t>(), raw);
  EXPECT_DOUBLE_EQ(j["compression_ratio"].get<double>(),
                   static_cast<double>(raw) / static_cast<double>(std::filesystem::file_size(out)));
  EXPECT_EQ(j["components"], nlohmann::json({3, 3, 3}));
  EXPECT_EQ(j["transform"], "ycbcr");
  EXPECT_GT(j["compress_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(j["phases"].contains("svd"));
  const double rmse = j["quality"]["rmse"], rel = j["quality"]["relative_rmse"];
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rel, 0.5) << "3 components of a 16-texel material keep most of it";

  // decode -> onionBTF with the same header; its values are the decoder's.
  const std::string decoded = dir_->File("k3.onionBTF");
  ASSERT_EQ(Pca(fmt::format("decode '{}' '{}'", out, decoded)).exitCode, 0);
  format::OnionBtfReader back(decoded);
  EXPECT_EQ(back.Header().discretization, h.discretization);
  EXPECT_EQ(back.Header().material, h.material);
  const std::vector<float> all = test::DecodeAll(out);
  std::vector<float> texel(back.Header().ValuesPerTexel());
  back.ReadLinear(5, 1, texel);
  for (std::size_t i = 0; i < texel.size(); ++i) ASSERT_EQ(texel[i], all[5 * texel.size() + i]) << i;

  // quality: the same RMSE as the compress report.
  const std::string q = dir_->File("q.json");
  ASSERT_EQ(Pca(fmt::format("quality '{}' '{}' --report '{}'", out, Onion(), q)).exitCode, 0);
  EXPECT_DOUBLE_EQ(Report(q)["quality"]["rmse"].get<double>(), rmse);
}

TEST_F(PcaTool, MoreBytesBuyQualityAndTheBudgetHolds) {
  double previous = 1e9;
  for (std::uint64_t budget : {60000u, 120000u, 240000u}) {
    const std::string out = dir_->File("b.pcaBTF"), report = dir_->File("b.json");
    const test::ToolResult r =
        Pca(fmt::format("compress '{}' '{}' --bytes {} --report '{}'", Onion(), out, budget, report));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = Report(report);
    EXPECT_LE(j["output"]["bytes"].get<std::uint64_t>(), budget);
    const double rel = j["quality"]["relative_rmse"];
    EXPECT_LT(rel, previous) << budget;
    previous = rel;
  }
  // --match takes a file's size as the budget.
  const std::string report = dir_->File("m.json");
  ASSERT_EQ(Pca(fmt::format("compress '{}' '{}' --match '{}' --no-quality --report '{}'", Onion(),
                            dir_->File("m.pcaBTF"), dir_->File("b.pcaBTF"), report))
                .exitCode,
            0);
  EXPECT_EQ(Report(report)["output"]["bytes"], std::filesystem::file_size(dir_->File("b.pcaBTF")));
}

TEST_F(PcaTool, BenchReportsMediansForBothPaths) {
  const std::string out = dir_->File("bench.pcaBTF"), report = dir_->File("bench.json");
  ASSERT_EQ(Pca(fmt::format("compress '{}' '{}' --components 2 --no-quality", Onion(), out)).exitCode, 0);
  const test::ToolResult r = Pca(fmt::format("bench '{}' --queries 2000 --repeats 1 --report '{}'", out, report));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = Report(report)["bench"];
  for (const char* path : {"cpp", "opencl"}) {
    for (const char* kind : {"samples", "nearest", "4d", "6d"}) {
      ASSERT_TRUE(j[path].contains(kind)) << path << " " << kind;
      const double rate = j[path][kind]["evaluations_per_second"];
      EXPECT_TRUE(std::isfinite(rate) && rate > 0) << path << " " << kind;
    }
  }
}

TEST_F(PcaTool, UsageAndBadInputFailWithTheRightStatus) {
  const test::ToolResult help = Pca("--help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("compress"), std::string::npos);
  EXPECT_EQ(Pca("").exitCode, 2) << "a subcommand is required";
  EXPECT_EQ(Pca(fmt::format("compress '{}' '{}'", Onion(), dir_->File("x.pcaBTF"))).exitCode, 2)
      << "neither K nor bytes";
  EXPECT_EQ(Pca(fmt::format("compress '{}' '{}' --components 2 --bytes 9", Onion(), dir_->File("x.pcaBTF"))).exitCode,
            2);
  EXPECT_EQ(Pca(fmt::format("compress '{}' '{}' --components 17", Onion(), dir_->File("x.pcaBTF"))).exitCode, 2)
      << "K above min(16 texels, samples)";
  EXPECT_EQ(Pca(fmt::format("compress '{}' '{}' --components 2 --bits 12", Onion(), dir_->File("x.pcaBTF"))).exitCode,
            2);
  // A corrupt pcaBTF: exit 1, the message names the file and the field.
  const std::string good = dir_->File("good.pcaBTF"), bad = dir_->File("bad.pcaBTF");
  ASSERT_EQ(Pca(fmt::format("compress '{}' '{}' --components 1 --no-quality", Onion(), good)).exitCode, 0);
  std::string bytes = test::Slurp(good);
  bytes.resize(bytes.size() - 10);
  std::ofstream(bad, std::ios::binary) << bytes;
  const test::ToolResult r = Pca(fmt::format("decode '{}' '{}'", bad, dir_->File("bad.onionBTF")));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_->File("bad.onionBTF")));
  // Not a pcaBTF at all.
  const test::ToolResult wrong = Pca(fmt::format("bench '{}'", Onion()));
  EXPECT_EQ(wrong.exitCode, 1);
  EXPECT_NE(wrong.err.find("magic"), std::string::npos) << wrong.err;
}

}  // namespace
}  // namespace btf
