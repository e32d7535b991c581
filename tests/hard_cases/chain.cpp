// The hard-case chain (chain.h): runs the real executables, then reads every output back with the
// library's readers (tempBTF, onionBTF, codeBTF through the Evaluator's public API, images).
#include "chain.h"

#include "btfcut/evaluator.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/image/image_file.h"
#include "support/run_tool.h"
#include "synth/material_xml.h"
#include "synth/renderer.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace btf::test::hard {

void ValueStats::Add(float value) {
  ++count;
  if (!std::isfinite(value)) {
    ++nonFinite;
    return;
  }
  min = std::min(min, static_cast<double>(value));
  max = std::max(max, static_cast<double>(value));
  sum += static_cast<double>(value);
  sumSquares += static_cast<double>(value) * static_cast<double>(value);
}

double ValueStats::Mean() const { return count > nonFinite ? sum / static_cast<double>(count - nonFinite) : 0.0; }

double ValueStats::StdDev() const {
  const double n = static_cast<double>(count - nonFinite), mean = Mean();
  return n > 1 ? std::sqrt(std::max(0.0, (sumSquares - n * mean * mean) / (n - 1))) : 0.0;
}

bool ChainResult::Completed() const { return stages.size() == 5 && !Failed(); }

const Stage* ChainResult::Failed() const {
  for (const Stage& s : stages)
    if (s.exitCode != 0) return &s;
  return nullptr;
}

double ChainResult::Seconds() const {
  double sum = 0;
  for (const Stage& s : stages) sum += s.seconds;
  return sum;
}

std::string DataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

namespace {

constexpr double kInsidePole = 89.9 * std::numbers::pi / 180.0;

std::string Quote(const std::string& path) { return "'" + path + "'"; }

bool RunStage(ChainResult& result, const std::string& tool, const std::string& arguments, const TempDir& dir) {
  const auto start = std::chrono::steady_clock::now();
  const ToolResult r = RunTool(tool, arguments + " --quiet", dir.Path().string());
  result.stages.push_back(
      {tool, r.exitCode, r.err, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
  return r.exitCode == 0;
}

void ReadTempBtf(const std::string& path, ValueStats& stats, format::TempBtfHeader& header) {
  format::TempBtfReader reader(path);
  header = reader.Header();
  std::vector<float> texel(reader.Header().SamplesPerTexel());
  for (std::uint64_t t = 0; t < reader.Header().material.TexelCount(); ++t) {
    reader.ReadLinear(t, 1, texel);
    for (float v : texel) stats.Add(v);
  }
}

// Reads the onionBTF and decodes the codeBTF at the same grid points (nearest: the stored leaf values).
void ReadOnionAndDecode(const std::string& onionPath, const std::string& codePath, ChainResult& result) {
  format::OnionBtfReader reader(onionPath);
  const format::OnionBtfHeader& h = reader.Header();
  const format::OnionDiscretization& d = h.discretization;
  const std::uint32_t channels = h.material.Channels();
  const std::uint64_t texels = h.material.TexelCount();
  std::vector<float> onion(texels * h.ValuesPerTexel());
  reader.ReadLinear(0, texels, onion);
  for (float v : onion) result.onionBtf.Add(v);

  eval::Options options;
  options.backend = eval::Backend::kCpu;  // the compare already decodes on OpenCL
  eval::Material code = eval::Material::Load(codePath, options);
  ASSERT_EQ(code.Channels(), channels);
  std::vector<eval::Query> queries;
  queries.reserve(texels * d.ValuesPerChannel());
  for (std::uint64_t t = 0; t < texels; ++t) {
    eval::Query q;
    q.x = (static_cast<float>(t % h.material.width) + 0.5f) / static_cast<float>(h.material.width);
    q.y = (static_cast<float>(t / h.material.width) + 0.5f) / static_cast<float>(h.material.height);
    // Spherical, so that the view azimuth stays explicit at view elevation 0 (a vector would lose it).
    for (double azimuth : d.viewAzimuths)
      for (double elevation : d.viewElevations)
        for (double alpha : d.alphas)
          for (double beta : d.betas) {
            q.viewAzimuth = static_cast<float>(azimuth);
            q.viewElevation = static_cast<float>(elevation);
            // At beta = +-90 deg every alpha is the same direction and decodes as alpha = 0; a
            // tenth of a degree inside, alpha is defined and beta's nearest sample is still +-90.
            const geometry::Spherical light =
                geometry::OnionSlicesToSpherical(azimuth, {alpha, std::clamp(beta, -kInsidePole, kInsidePole)});
            q.lightAzimuth = static_cast<float>(light.azimuth);
            q.lightElevation = static_cast<float>(light.elevation);
            queries.push_back(q);
          }
  }
  std::vector<float> decoded(queries.size() * channels);
  code.Evaluate(queries, decoded, {eval::Interpolation::kNearest, eval::Wrap::kTile});
  double error = 0, energy = 0;
  for (std::size_t k = 0; k < decoded.size(); ++k) {
    result.decoded.Add(decoded[k]);
    // Query order is the onionBTF's record order, so value k of both is the same sample.
    const double diff = static_cast<double>(decoded[k]) - static_cast<double>(onion[k]);
    error += diff * diff;
    energy += static_cast<double>(onion[k]) * static_cast<double>(onion[k]);
  }
  result.decodedRmse = std::sqrt(error / static_cast<double>(decoded.size()));
  result.decodedRelativeRmse = energy > 0 ? std::sqrt(error / energy) : 0.0;
}

void ReadImages(const std::string& folder, ValueStats& stats) {
  for (const char* name : {"original", "compressed", "difference"})
    for (const char* ext : {".png", ".exr"})
      for (float v : image::ReadFloat(folder + "/" + name + ext).pixels) stats.Add(v);
}

// Every number of a report is finite (JSON has no NaN: nlohmann writes it as null).
void ExpectNoNullIn(const nlohmann::json& j, const std::string& where) {
  if (j.is_null()) {
    ADD_FAILURE() << where << " is null (a NaN written as JSON)";
  }
  if (j.is_number_float()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) ExpectNoNullIn(it.value(), where + "." + it.key());
  }
  if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) ExpectNoNullIn(j[k], where + "[" + std::to_string(k) + "]");
  }
}

void ExpectAllFinite(const ValueStats& s, const char* what) {
  EXPECT_GT(s.count, 0u) << what << ": nothing read";
  EXPECT_EQ(s.nonFinite, 0u) << what << ": " << s.nonFinite << " of " << s.count << " values are not finite";
}

std::string ConfigPath(const std::string& config) {
  return config.find('/') == std::string::npos ? DataDir() + "/configs/" + config : config;
}

}  // namespace

Stage Preprocess(const std::string& preprocessConfig, const TempDir& dir) {
  ChainResult result;
  RunStage(result, "preprocessor",
           Quote(ConfigPath(preprocessConfig)) + " " + Quote(dir.File("raw")) + " " + Quote(dir.File("m.tempBTF")),
           dir);
  return result.stages.back();
}

ChainResult RunChain(const std::string& material, const std::string& preprocessConfig, const TempDir& dir,
                     bool stopAfterSynthesis) {
  ChainResult result;
  const std::string xml = DataDir() + "/materials/hard/" + material + ".xml";
  const std::string raw = dir.File("raw"), temp = dir.File("m.tempBTF"), onion = dir.File("m.onionBTF"),
                    code = dir.File("m.codeBTF"), compare = dir.File("compare");
  if (!RunStage(result, "synthesizer", Quote(xml) + " " + Quote(raw), dir) || stopAfterSynthesis) return result;
  result.stages.push_back(Preprocess(preprocessConfig, dir));
  if (result.stages.back().exitCode != 0) return result;
  if (!RunStage(result, "resampler", DataDir() + "/configs/resample.xml " + Quote(temp) + " " + Quote(onion), dir))
    return result;
  if (!RunStage(result, "compressor",
                DataDir() + "/configs/compress.xml " + Quote(onion) + " " + Quote(code) + " --report " +
                    Quote(dir.File("compress.json")),
                dir))
    return result;
  result.compress = nlohmann::json::parse(Slurp(dir.File("compress.json")));
  if (!RunStage(result, "previewer",
                DataDir() + "/configs/compare.xml " + Quote(temp) + " " + Quote(code) + " " + Quote(compare) +
                    " --report " + Quote(dir.File("compare.json")),
                dir))
    return result;
  result.compare = nlohmann::json::parse(Slurp(dir.File("compare.json")));
  ReadTempBtf(temp, result.tempBtf, result.tempHeader);
  ReadOnionAndDecode(onion, code, result);
  ReadImages(compare, result.images);
  return result;
}

double WorstExcessOverTruth(const std::string& material, const std::string& tempBtf, double absolute, double relative) {
  const synth::Renderer truth(synth::LoadMaterial(DataDir() + "/materials/hard/" + material + ".xml",
                                                  config::Markers::FromEnvironment({"raw"})));
  format::TempBtfReader reader(tempBtf);
  const format::TempBtfHeader& h = reader.Header();
  const std::uint64_t texels = h.material.TexelCount();
  const std::uint32_t channels = h.material.Channels();
  std::vector<float> records(texels * h.SamplesPerTexel());
  reader.ReadLinear(0, texels, records);
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < h.views.size(); ++v)
    for (std::size_t l = 0; l < h.lights.size(); ++l) {
      const std::vector<float> image = truth.Render(h.views[v], h.lights[l]);
      for (std::uint64_t t = 0; t < texels; ++t)
        for (std::uint32_t c = 0; c < channels; ++c) {
          const double expected = image[t * channels + c];
          const double stored = records[t * h.SamplesPerTexel() + h.SampleIndex(v, l, c)];
          worst = std::max(worst, std::abs(stored - expected) - (absolute + relative * std::abs(expected)));
        }
    }
  return worst;
}

void ExpectFiniteEverywhere(const ChainResult& r) {
  for (const Stage& s : r.stages) EXPECT_EQ(s.exitCode, 0) << s.tool << ": " << s.err;
  ASSERT_TRUE(r.Completed());
  ExpectAllFinite(r.tempBtf, "tempBTF");
  ExpectAllFinite(r.onionBtf, "onionBTF");
  ExpectAllFinite(r.decoded, "codeBTF decoded by the Evaluator");
  ExpectAllFinite(r.images, "compare images");
  ExpectNoNullIn(r.compress, "compressor report");
  ExpectNoNullIn(r.compare, "compare report");
  const nlohmann::json& q = r.compress["quality"];
  for (const char* key : {"mean_ssim", "relative_rmse", "rmse"}) ASSERT_TRUE(q[key].is_number()) << key;
  EXPECT_GE(q["mean_ssim"].get<double>(), -1.0);
  EXPECT_LE(q["mean_ssim"].get<double>(), 1.0);
  EXPECT_GE(q["relative_rmse"].get<double>(), 0.0);
  EXPECT_GT(r.compress["compression_ratio"].get<double>(), 0.0);
  // The compressor measures its own file with its own decoder; the Evaluator is the independent
  // reader. Same samples, same definition: they agree to float rounding of the sums (1e-4 relative
  // to the signal covers 2e5 float samples of 24-bit precision with room to spare).
  EXPECT_NEAR(r.decodedRelativeRmse, q["relative_rmse"].get<double>(), 1e-4)
      << "Evaluator and compressor disagree on the codeBTF";
  const nlohmann::json& c = r.compare["compare"];
  ASSERT_TRUE(c["mssim"].is_number());
  EXPECT_GE(c["mssim"].get<double>(), -1.0);
  EXPECT_LE(c["mssim"].get<double>(), 1.0);
  EXPECT_TRUE(c["linearRmse"].is_number() && std::isfinite(c["linearRmse"].get<double>()));
  // PSNR is infinite exactly when the PNGs are identical; the report spells that "inf".
  if (c["psnr"].is_string()) {
    EXPECT_EQ(c["psnr"], "inf");
    EXPECT_EQ(c["rmse"].get<double>(), 0.0);
  } else {
    EXPECT_TRUE(std::isfinite(c["psnr"].get<double>()));
  }
}

void PrintFigures(const std::string& name, const ChainResult& r) {
  std::string stages;
  for (const Stage& s : r.stages) stages += fmt::format(" {} {} ({:.1f} s)", s.tool, s.exitCode, s.seconds);
  if (!r.Completed()) {
    std::printf("[ figures ] %s: exit codes%s; stopped: %s\n", name.c_str(), stages.c_str(),
                r.Failed() ? r.Failed()->err.c_str() : "");
    return;
  }
  const nlohmann::json& q = r.compress["quality"];
  const nlohmann::json& c = r.compare["compare"];
  std::printf(
      "[ figures ] %s: tempBTF %.3g..%.3g, onionBTF %.3g..%.3g, decoded %.3g..%.3g; compressor mean SSIM %.4f, "
      "relative RMSE %.4g, RMSE %.3g, ratio 1:%.2f; Evaluator relative RMSE %.4g; compare MSSIM %.4f, PSNR %s dB, "
      "linear RMSE %.3g; exit codes%s; %.1f s\n",
      name.c_str(), r.tempBtf.min, r.tempBtf.max, r.onionBtf.min, r.onionBtf.max, r.decoded.min, r.decoded.max,
      q["mean_ssim"].get<double>(), q["relative_rmse"].get<double>(), q["rmse"].get<double>(),
      r.compress["compression_ratio"].get<double>(), r.decodedRelativeRmse, c["mssim"].get<double>(),
      c["psnr"].is_string() ? c["psnr"].get<std::string>().c_str()
                            : fmt::format("{:.2f}", c["psnr"].get<double>()).c_str(),
      c["linearRmse"].get<double>(), stages.c_str(), r.Seconds());
}

}  // namespace btf::test::hard
