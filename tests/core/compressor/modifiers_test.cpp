// The rotating and mirroring modifiers: the index maps are exact symmetries of the Resampler's
// grid and invertible; a block equal to a rotated or mirrored row matches it with similarity 1
// (reference and kernels on PoCL) and its token records that variant; the reconstruction, the
// reference decoder and the cache gather apply it; bad configs fail at file:line.
#include "compress/modifiers.h"
#include "compress/compare_unit.h"
#include "compress/compressor.h"
#include "compress/pipeline.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/geometry/coordinates.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "btfcut/opencl/context.h"
#include "rotated_onion.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>

namespace btf {
namespace {

using mlvq::Symmetry;

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

// The Resampler's default grid (docs/formats.md, "Which directions the Resampler samples").
struct Grid {
  std::uint32_t counts[4] = {16, 7, 11, 11};
  std::vector<double> axes[4];
  Grid() {
    const double pi = std::numbers::pi;
    for (std::uint32_t k = 0; k < counts[0]; ++k) axes[0].push_back(k * 2 * pi / counts[0]);
    for (std::uint32_t j = 0; j < counts[1]; ++j) axes[1].push_back(j * (pi / 2) / (counts[1] - 1));
    for (int d : {2, 3}) {
      for (std::uint32_t i = 0; i < counts[d]; ++i) axes[d].push_back(-pi / 2 + pi * i / (counts[d] - 1));
    }
  }
  // Sample s of a block at `depth` as indices of the four dimensions (`fixed` above the depth).
  void Indices(std::uint64_t s, std::uint32_t depth, const std::uint32_t (&fixed)[4], std::uint32_t (&out)[4]) const {
    for (int d = 3; d >= 0; --d) {
      if (static_cast<std::uint32_t>(d) < depth) {
        out[d] = fixed[d];
      } else {
        out[d] = static_cast<std::uint32_t>(s % counts[d]);
        s /= counts[d];
      }
    }
  }
  glm::dvec3 View(const std::uint32_t (&i)[4]) const {
    return geometry::SphericalToCartesian({axes[1][i[1]], axes[0][i[0]]});
  }
  glm::dvec3 Light(const std::uint32_t (&i)[4]) const {
    return geometry::OnionSlicesToLight(axes[0][i[0]], {axes[2][i[2]], axes[3][i[3]]});
  }
};

bool IsPermutation(std::vector<std::uint32_t> map) {
  std::sort(map.begin(), map.end());
  for (std::uint32_t i = 0; i < map.size(); ++i) {
    if (map[i] != i) return false;
  }
  return true;
}

double Distance(const glm::dvec3& d) { return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z); }

glm::dvec3 Turn(const glm::dvec3& v, double angle) {
  return {std::cos(angle) * v.x - std::sin(angle) * v.y, std::sin(angle) * v.x + std::cos(angle) * v.y, v.z};
}

TEST(Modifiers, IndexMapsAreExactSymmetriesOfTheResamplerGrid) {
  // Tolerance 1e-12: the directions are computed from the grid values in double.
  const Grid g;
  const double step = 2 * std::numbers::pi / g.counts[0];
  const std::uint32_t none[4] = {0, 0, 0, 0};
  for (std::uint32_t m = 0; m < 2; ++m) {
    for (std::uint32_t r = 0; r < g.counts[0]; ++r) {
      const Symmetry sym{r, m == 1};
      const auto source = mlvq::SourceSamples(g.counts, 0, sym);
      ASSERT_TRUE(IsPermutation(source)) << r << " " << m;
      // Sample source[s] is sample s turned by the one rigid motion T = Turn(r steps) o Mirror(m).
      for (std::uint64_t s = 0; s < source.size(); s += 7) {
        std::uint32_t a[4], b[4];
        g.Indices(s, 0, none, a);
        g.Indices(source[s], 0, none, b);
        const auto T = [&](glm::dvec3 v) {
          if (m) v.y = -v.y;
          return Turn(v, r * step);
        };
        ASSERT_LT(Distance(g.View(b) - T(g.View(a))), 1e-12) << s;
        ASSERT_LT(Distance(g.Light(b) - T(g.Light(a))), 1e-12) << s;
      }
    }
  }
  // Below the view-azimuth split, mirror is the reflection across the view's own plane.
  for (std::uint32_t depth : {1u, 2u}) {
    const auto source = mlvq::SourceSamples(g.counts, depth, {0, true});
    ASSERT_TRUE(IsPermutation(source));
    for (std::uint32_t azimuth = 0; azimuth < g.counts[0]; ++azimuth) {
      const std::uint32_t fixed[4] = {azimuth, 3, 0, 0};
      for (std::uint64_t s = 0; s < source.size(); ++s) {
        std::uint32_t a[4], b[4];
        g.Indices(s, depth, fixed, a);
        g.Indices(source[s], depth, fixed, b);
        const double phi = g.axes[0][azimuth];
        glm::dvec3 reflected = Turn(g.Light(a), -phi);
        reflected.y = -reflected.y;
        ASSERT_LT(Distance(g.View(b) - g.View(a)), 1e-12);
        ASSERT_LT(Distance(g.Light(b) - Turn(reflected, phi)), 1e-12) << depth << " " << s;
      }
    }
  }
  mlvq::NodeLayout both;
  both.rotate = both.mirror = true;
  EXPECT_EQ(mlvq::SymmetryGridProblem(both, g.axes[0], g.axes[2]), "");
  std::vector<double> uneven = g.axes[0], lopsided = g.axes[2];
  uneven[3] += 1e-6;
  lopsided[0] -= 1e-6;
  EXPECT_NE(mlvq::SymmetryGridProblem(both, uneven, g.axes[2]).find("view azimuths"), std::string::npos);
  EXPECT_NE(mlvq::SymmetryGridProblem(both, g.axes[0], lopsided).find("alphas symmetric"), std::string::npos);
}

TEST(Modifiers, VariantsAreAGroupOfEveryRotationTimesPlainAndMirrored) {
  const Grid g;
  mlvq::NodeLayout node;
  node.rotate = node.mirror = true;
  const compress::Variants v = compress::Variants::For(node, g.counts);
  ASSERT_EQ(v.count, 32u);
  EXPECT_TRUE(v.symmetries[0].Identity());
  std::map<std::vector<std::uint32_t>, std::uint32_t> maps;
  for (std::uint32_t i = 0; i < v.count; ++i) {
    EXPECT_EQ(v.IndexOf(v.symmetries[i]), i);
    const auto s = v.Source(i);
    maps.emplace(std::vector<std::uint32_t>(s.begin(), s.end()), i);
  }
  ASSERT_EQ(maps.size(), 32u);  // all different
  // Closed under inversion and composition: every variant is undone and composed by variants.
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const auto a = v.Source(i);
    std::vector<std::uint32_t> inverse(a.size()), composed(a.size());
    for (std::uint32_t s = 0; s < a.size(); ++s) inverse[a[s]] = s;
    EXPECT_TRUE(maps.count(inverse)) << i;
    const auto b = v.Source((i * 7 + 3) % v.count);
    for (std::uint32_t s = 0; s < a.size(); ++s) composed[s] = a[b[s]];
    EXPECT_TRUE(maps.count(composed)) << i;
  }
  node.rotate = false;
  node.depth = 2;
  const compress::Variants m = compress::Variants::For(node, g.counts);
  EXPECT_EQ(m.count, 2u);
  EXPECT_EQ(m.samples, 121u);
  EXPECT_EQ(compress::Variants::For(mlvq::NodeLayout{}, g.counts).count, 1u);
}

// One input block (texel 0 of a one-texel window) equal to Y through `symmetry`, searched
// against Y and an unrelated block.
void ExpectMatchInItsVariant(compress::Backend& backend, const std::string& type) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.05f, 0.95f);
  mlvq::NodeLayout node;
  node.rotate = node.mirror = true;
  node.planeChannels = node.channelCount = 3;
  const compress::Variants variants = compress::Variants::For(node, kCounts);
  const std::uint64_t samples = variants.samples, e = samples * 3;
  std::vector<float> candidates(2 * e);
  for (auto& x : candidates) x = unit(random);
  compress::CompareUnitConfig config;
  config.type = type;
  auto compareUnit = (*compress::FindCompareUnitType(type))(config, backend);
  for (const Symmetry symmetry : {Symmetry{0, false}, Symmetry{3, false}, Symmetry{0, true}, Symmetry{2, true}}) {
    compress::Window w;
    w.samples = samples;
    w.texels = 1;
    w.weights = {1.0f};
    w.planes.resize(1);
    w.planes[0].channels = 3;
    w.planes[0].data.resize(e);
    const auto source = mlvq::SourceSamples(kCounts, 0, symmetry);
    for (std::uint64_t s = 0; s < samples; ++s) {
      for (int c = 0; c < 3; ++c) w.planes[0].data[s * 3 + c] = candidates[e + source[s] * 3 + c];  // row 1
    }
    const compress::Task task[1] = {{0}};
    const std::uint32_t which[1] = {0};
    auto prepared = compareUnit->Prepare(w, node, samples, task, variants);
    std::vector<compress::SearchResult> results(1), pruned(1);
    compareUnit->Compare(*prepared, which, candidates, 2, 0, 0.999, false, results);
    // With early termination the block units prune by the bound (one check per row covers every
    // variant): the same decision.
    compareUnit->Compare(*prepared, which, candidates, 2, 0, 0.999, true, pruned);
    EXPECT_EQ(pruned[0].first, results[0].first) << type;
    EXPECT_EQ(pruned[0].firstVariant, results[0].firstVariant) << type;
    // The exact match: similarity 1 up to float rounding of the moments (1e-5); every other
    // variant and the unrelated row stay far below (random blocks: |SSIM| < 0.5).
    EXPECT_EQ(results[0].first, 1u) << type;
    EXPECT_EQ(results[0].firstVariant, variants.IndexOf(symmetry)) << type;
    EXPECT_NEAR(results[0].firstSimilarity, 1.0f, 1e-5f) << type;
    EXPECT_EQ(results[0].best, 1u);
    EXPECT_EQ(results[0].bestVariant, results[0].firstVariant);
  }
}

TEST(Modifiers, ARotatedOrMirroredBlockMatchesItsRowInThatVariant) {
  compress::CpuBackend cpu;
  opencl::Context context;
  const auto cl = compress::MakeOpenCLBackend(context, 0);  // minWork 0: always the kernels
  for (const char* type : {"BlockSSIM", "BlockSSIMScaling", "SSIM"}) {
    ExpectMatchInItsVariant(cpu, type);
    ExpectMatchInItsVariant(*cl, type);
  }
  // The gather of the reconstruction with sample maps: kernel against reference, exact (one
  // multiplication per value).
  mlvq::NodeLayout node;
  node.rotate = node.mirror = true;
  const compress::Variants variants = compress::Variants::For(node, kCounts);
  std::mt19937 random(6);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto samples = static_cast<std::uint32_t>(variants.samples);
  std::vector<float> source(3 * samples * 2);
  for (auto& x : source) x = unit(random);
  const std::vector<std::uint32_t> sourceOffset = {0, samples * 2, samples * 4, samples * 2};
  const std::vector<std::uint32_t> targetOffset = {1, samples * 3 + 1, samples * 6 + 1, samples * 9 + 1};
  const std::vector<std::uint32_t> variant = {0, 5, 7, 1};
  const std::vector<float> factor = {1.0f, 0.5f, -2.0f, 3.25f};
  compress::GatherInput in{source, sourceOffset, factor, targetOffset, samples, 2, 3, variants.source, variant};
  std::vector<float> gpu(samples * 12 + 2, 7.0f), ref(gpu.size(), 7.0f);
  cl->Gather(in, gpu);
  cpu.Gather(in, ref);
  EXPECT_EQ(gpu, ref);
  for (std::uint32_t s = 0; s < samples; ++s) {  // job 2 against the map by hand
    const std::uint32_t from = variants.Source(7)[s];
    EXPECT_EQ(ref[samples * 6 + 1 + s * 3 + 1], -2.0f * source[samples * 4 + from * 2 + 1]);
  }
}

// P4 rotates and mirrors, P3 and P2 mirror; lossless codebooks, one stage.
std::string ModifierPipeline(bool cache) {
  return fmt::format(R"(<Pipeline root="P4">
  <CompareUnit id="ssim" type="BlockSSIM"/>
  <Node id="P4" type="FindOrSplit" compare="ssim" child="P3" threshold="0.999" rotate="true" mirror="true"/>
  <Node id="P3" type="FindOrSplit" compare="ssim" child="P2" threshold="0.999" mirror="true"/>
  <Node id="P2" type="FindOrSplit" compare="ssim" child="P1" threshold="0.999" mirror="true"/>
  <Node id="P1" type="FindOrSave" compare="ssim" threshold="0.999"/>
</Pipeline><Stages><Stage texels="rest"><Node id="P4" cache="{0}"/><Node id="P3" cache="{0}"/></Stage></Stages>
<WindowManager><Window size="1"/></WindowManager><CodeBTF><Options optimizeCodebooks="false"/></CodeBTF>)",
                     cache);
}

TEST(Modifiers, TokensRecordTheVariantAndEveryDecoderAppliesIt) {
  for (int run = 0; run < 4; ++run) {
    const bool cache = run % 2 == 0, pairs = run >= 2;
    SCOPED_TRACE(
        fmt::format("{}, {}", cache ? "cache" : "no cache", pairs ? "mirrored sub-blocks" : "plain sub-blocks"));
    test::TempDir dir;
    const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
    const test::RotatedOnion in = test::WriteRotatedOnion(args[0], 6, 2, kCounts, 2, 0, pairs);
    const auto doc = test::CompressorDocument(ModifierPipeline(cache), args);
    const std::uint64_t perTexel = in.onion.header.ValuesPerTexel();
    std::map<std::uint64_t, std::vector<float>> rebuilt;
    compress::CpuBackend cpu;
    compress::Compress(test::ParseCompressorConfig(doc, args), cpu, nullptr,
                       [&](compress::Pipeline& p, std::uint64_t texel) {
                         std::vector<float> values(perTexel);
                         p.ReconstructTexel(texel, values);
                         rebuilt[texel] = values;
                       });
    const format::CodeBtf code = format::ReadCodeBtf(args[1]);
    const auto books = format::UnpackCodebooks(args[1], code);
    const mlvq::NodeLayout& p4 = code.pipeline.nodes[1];
    ASSERT_TRUE(p4.rotate && p4.mirror);
    ASSERT_EQ(books[1].Rows(), 2u);  // one row per base function: every other texel is a variant
    if (pairs) {
      // Odd view azimuths are P3 variants of the even ones (2 x 2 rows), odd elevations P2
      // variants (4 x 2 rows): the rows above are rebuilt through mirrored sub-blocks.
      EXPECT_EQ(books[2].Rows(), 4u);
      EXPECT_EQ(books[3].Rows(), 8u);
    }
    mlvq::TexelDecoder decoder(code, args[1]);
    std::vector<float> decoded(perTexel);
    for (std::uint32_t t = 0; t < 12; ++t) {
      const auto token = books[0].Row(t);
      EXPECT_EQ(token[0], in.kinds[t]) << t;
      // (Mirrored sub-blocks give the base functions symmetries of their own: another variant of
      // the same row may then be the first to match exactly.)
      if (!pairs) {
        EXPECT_EQ(mlvq::TokenSymmetry(p4, token), in.symmetries[t]) << t;
      }
      decoder.DecodeTexel(t % 6, t / 6, decoded);
      // Raw codebooks and a permutation: bit for bit, and equal to the compressor's own.
      const std::vector<float> input(in.onion.values.begin() + t * perTexel,
                                     in.onion.values.begin() + (t + 1) * perTexel);
      EXPECT_EQ(decoded, input) << t;
      EXPECT_EQ(rebuilt.at(t), input) << t;
    }
    // A reader refuses a rotation outside the view azimuths (the maps would index out of the block).
    auto bad = books[0];
    bad.words[p4.RotationWord()] = kCounts[0];
    format::CodeBtf corrupt = code;
    mlvq::PackOptions raw;
    raw.quantizeFloats = raw.packIndices = false;
    corrupt.codebooks[0].codebook = mlvq::Pack(bad, corrupt.pipeline.nodes[0], raw);
    try {
      format::UnpackCodebooks(args[1], corrupt);
      ADD_FAILURE() << "an out-of-range rotation was accepted";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("rotation 4"), std::string::npos) << e.what();
    }
  }
}

TEST(Modifiers, BundledConfigFindsTheVariantsThroughTheExecutable) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF"), out = dir.File("out.codeBTF"), report = dir.File("r.json");
  const test::RotatedOnion input = test::WriteRotatedOnion(in, 6, 6, kCounts, 3);
  const char* data = std::getenv("BTFCUT_DATA_DIR");
  const test::ToolResult r =
      test::RunTool("compressor",
                    fmt::format("{}/configs/compress_modifiers.xml '{}' '{}' --report '{}' --quiet",
                                data ? data : "data", in, out, report),
                    dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream file(report);
  const auto json = nlohmann::json::parse(file);
  ASSERT_EQ(json["modifiers"][0]["node"], "P4");
  // 33 of the 36 texels are variants of the first three; a few are the identity by construction.
  EXPECT_GE(json["modifiers"][0]["modified"].get<int>(), 24);
  const format::CodeBtf code = format::ReadCodeBtf(out);
  EXPECT_EQ(format::UnpackCodebooks(out, code)[1].Rows(), 3u);
  // btfinfo names each modifier and the nodes that carry it, as the pipeline config sets them.
  const test::ToolResult info = test::RunTool("btfinfo", "'" + out + "' --json", dir.Path().string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto summary = nlohmann::json::parse(info.out);
  EXPECT_EQ(summary["container"]["version"], format::kCodeBtfVersion);
  ASSERT_EQ(summary["pipeline"].size(), code.pipeline.nodes.size());
  for (std::size_t i = 0; i < code.pipeline.nodes.size(); ++i) {
    const auto& node = summary["pipeline"][i];
    const mlvq::NodeLayout& layout = code.pipeline.nodes[i];
    const auto has = [&](const char* m) {
      return std::count(node["modifiers"].begin(), node["modifiers"].end(), m) == 1;
    };
    EXPECT_EQ(has("rotation"), layout.rotate) << node["id"];
    EXPECT_EQ(has("mirror"), layout.mirror) << node["id"];
    EXPECT_EQ(has("scaling"), layout.scaling) << node["id"];
  }
  const test::ToolResult text = test::RunTool("btfinfo", "'" + out + "'", dir.Path().string());
  EXPECT_NE(text.out.find("rotation on P4; mirror on P4, P3, M"), std::string::npos) << text.out;
  // Everything below P4 is random and mostly stored: the error is the 8-bit quantization and the
  // 0.97 threshold of the few lower-level matches (measured 0.012; deterministic).
  EXPECT_LT(json["quality"]["relative_rmse"].get<double>(), 0.02);
  std::printf("bundled modifiers config: relative RMSE %.5f, P4 %d of 36 tokens a variant\n",
              json["quality"]["relative_rmse"].get<double>(), json["modifiers"][0]["modified"].get<int>());
}

void ExpectConfigError(const std::string& pipeline, int line, const std::string& fragment, double azimuthJitter = 0) {
  test::TempDir dir;
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  test::WriteRotatedOnion(args[0], 2, 2, kCounts, 1, azimuthJitter);
  try {
    const auto doc = test::CompressorDocument(pipeline + "<Stages><Stage/></Stages>", args);
    compress::CheckConfig(test::ParseCompressorConfig(doc, args));
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format("test.xml:{}", line)), std::string::npos)
        << e.what();  // the node's
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(args[1]));
}

TEST(Modifiers, AModifierOnANodeWithoutItsDimensionFailsAtFileAndLine) {
  const std::string head = "<Pipeline root=\"A\"><CompareUnit id=\"s\" type=\"BlockSSIM\"/>\n";
  ExpectConfigError(head +
                        "<Node id=\"A\" type=\"FindOrSplit\" compare=\"s\" child=\"B\"/>\n"
                        "<Node id=\"B\" type=\"FindOrSave\" compare=\"s\" rotate=\"true\"/></Pipeline>",
                    4, "rotate needs the view azimuth");
  ExpectConfigError(head +
                        "<Node id=\"A\" type=\"FindOrSplit\" compare=\"s\" child=\"B\"/>\n"
                        "<Node id=\"B\" type=\"FindOrSplit\" compare=\"s\" child=\"C\"/>\n"
                        "<Node id=\"C\" type=\"FindOrSplit\" compare=\"s\" child=\"D\" mirror=\"true\"/>\n"
                        "<Node id=\"D\" type=\"FindOrSave\" compare=\"s\" mirror=\"true\"/></Pipeline>",
                    6, "mirror needs alpha");
  // Not a compare node: the attribute is unknown there (strict configs).
  ExpectConfigError(head +
                        "<Node id=\"A\" type=\"Lookup\" child=\"B\" rotate=\"true\"/>\n"
                        "<Node id=\"B\" type=\"FindOrSave\" compare=\"s\"/></Pipeline>",
                    3, "rotate");
  ExpectConfigError(head + "<Node id=\"A\" type=\"FindOrSave\" compare=\"s\" rotate=\"maybe\"/></Pipeline>", 3,
                    "rotate");
  // The input's view azimuths are not k 360 / n: rotation would not be a symmetry of the grid.
  ExpectConfigError(head + "\n<Node id=\"A\" type=\"FindOrSave\" compare=\"s\" rotate=\"true\"/></Pipeline>", 4,
                    "needs view azimuths", 0.01);
}

}  // namespace
}  // namespace btf
