// Several materials in one set of codebooks (thesis 3.6): a batch decodes each material within the
// single-material bound, later materials reuse entries, mismatched sets and bad batch configs fail
// before any work, the version-3 codeBTF survives its truncation/corruption loops, and a batch
// resumes from a stateBTF to the bytes of an uninterrupted run.
#include "compress/compressor.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "compress/pipeline.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};
const std::string kOneStage =
    "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>";
const std::string kRaw = "<CodeBTF><Options optimizeCodebooks=\"false\"/></CodeBTF>";

// Two materials of the synthetic kind (same discretization) but of different sizes, so the
// second one's blocks largely exist already in the first one's codebooks.
struct Set {
  test::SyntheticOnion a, b;
  std::string pathA, pathB;
};

Set WriteSet(const test::TempDir& dir) {
  Set s;
  s.pathA = dir.File("a.onionBTF");
  s.pathB = dir.File("b.onionBTF");
  s.a = test::WriteSyntheticOnion(s.pathA, 4, 4, kCounts);
  s.b = test::WriteSyntheticOnion(s.pathB, 6, 4, kCounts);
  return s;
}

std::string Batch(const Set& s) {
  return fmt::format(R"(<Materials><Material name="first" file="{}"/><Material name="second" file="{}"/></Materials>)",
                     s.pathA, s.pathB);
}

compress::CompressionResult CompressSet(
    const std::string& body, const std::vector<std::string>& args,
    const std::function<void(compress::Pipeline&, std::uint64_t)>& afterTexel = {}) {
  const auto doc = test::CompressorDocument(body, args);
  compress::CpuBackend cpu;
  return compress::Compress(test::ParseCompressorConfig(doc, args), cpu, nullptr, afterTexel);
}

// Material `index` of a codeBTF decoded texel by texel (the reference decoder).
std::vector<float> Decode(const std::string& path, std::size_t index) {
  const format::CodeBtf code = format::SelectMaterial(format::ReadCodeBtf(path), index);
  return mlvq::TexelDecoder(code, path).DecodeAllTexels();
}

double RelativeRms(const std::vector<float>& a, const std::vector<float>& b) {
  double error = 0, energy = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    error += (double(a[i]) - double(b[i])) * (double(a[i]) - double(b[i]));
    energy += double(b[i]) * double(b[i]);
  }
  return std::sqrt(error / energy);
}

// Entries and stored bytes of every codebook below the root: what a set shares.
std::pair<std::uint64_t, std::uint64_t> Shared(const compress::CompressionResult& r) {
  std::uint64_t entries = 0, bytes = 0;
  for (const auto& c : r.codebooks) {
    if (c.type == "Materials") continue;
    entries += c.entries;
    bytes += c.storedBytes;
  }
  return {entries, bytes};
}

TEST(MaterialSet, EachMaterialDecodesWithinTheSingleMaterialBoundAndTheSecondReusesEntries) {
  test::TempDir dir;
  const Set s = WriteSet(dir);
  const std::string body = test::Hfm10Pipeline(0.99) + kOneStage;
  const auto alone = CompressSet(body, {s.pathA, dir.File("a.codeBTF")});
  const auto aloneB = CompressSet(body, {s.pathB, dir.File("b.codeBTF")});
  const auto both = CompressSet(Batch(s) + body, {dir.File("both.codeBTF")});

  const format::CodeBtf code = format::ReadCodeBtf(dir.File("both.codeBTF"));
  ASSERT_EQ(code.MaterialCount(), 2u);
  EXPECT_EQ(code.material.name, "first");
  EXPECT_EQ(code.moreMaterials[0].material.name, "second");
  EXPECT_EQ(code.moreMaterials[0].material.width, 6u);
  EXPECT_EQ(format::FindMaterial(code, "second"), 1u);
  EXPECT_FALSE(format::FindMaterial(code, "third"));
  // pipeline_test's bound for threshold 0.99 (measured 0.028 there, 8-bit quantization included).
  const double errorA = RelativeRms(Decode(dir.File("both.codeBTF"), 0), s.a.values);
  const double errorB = RelativeRms(Decode(dir.File("both.codeBTF"), 1), s.b.values);
  std::printf("relative RMS error in the set: first %.5f, second %.5f\n", errorA, errorB);
  EXPECT_LT(errorA, 0.05);
  EXPECT_LT(errorB, 0.05);

  // The set's codebooks below the root are smaller than those of the two separate runs together.
  const auto [entriesA, bytesA] = Shared(alone);
  const auto [entriesB, bytesB] = Shared(aloneB);
  const auto [entriesBoth, bytesBoth] = Shared(both);
  std::printf("shared codebooks: separate %llu + %llu entries (%llu + %llu B), together %llu entries (%llu B)\n",
              (unsigned long long)entriesA, (unsigned long long)entriesB, (unsigned long long)bytesA,
              (unsigned long long)bytesB, (unsigned long long)entriesBoth, (unsigned long long)bytesBoth);
  EXPECT_LT(entriesBoth, entriesA + entriesB);
  EXPECT_LT(bytesBoth, bytesA + bytesB);
  EXPECT_LT(both.codeBtfBytes, alone.codeBtfBytes + aloneB.codeBtfBytes);
  // The second material's stage found most blocks in the first one's entries.
  ASSERT_EQ(both.stages.size(), 2u);
  EXPECT_EQ(both.stages[1].material, "second");

  // Ratio: the sum of both raw sizes over the one file; quality per material.
  EXPECT_EQ(both.rawBytes, alone.rawBytes + aloneB.rawBytes);
  EXPECT_DOUBLE_EQ(both.ratio, double(both.rawBytes) / double(both.codeBtfBytes));
  ASSERT_EQ(both.materials.size(), 2u);
  EXPECT_EQ(both.materials[1].name, "second");
  for (const auto& m : both.materials) {
    EXPECT_GT(m.meanSsim, 0.9) << m.name;
    EXPECT_LT(m.meanSsim, 1.0 + 1e-9) << m.name;
  }
  EXPECT_EQ(both.materials[0].rawBytes, alone.rawBytes);
  // One root codebook each, sized by its own texels.
  EXPECT_EQ(code.codebooks[0].codebook.rows, 16u);
  EXPECT_EQ(code.moreMaterials[0].root.rows, 24u);
}

TEST(MaterialSet, TheFirstMaterialOfASetDecodesExactlyAsItsOwnRun) {
  // Unquantized codebooks: a later material only appends entries, so the first one's tokens and
  // the entries they reach are those of a run over the first material alone, bit for bit.
  test::TempDir dir;
  const Set s = WriteSet(dir);
  const std::string body = test::Hfm10Pipeline(0.97) + kOneStage + kRaw;
  CompressSet(body, {s.pathA, dir.File("a.codeBTF")});
  CompressSet(Batch(s) + body, {dir.File("both.codeBTF")});
  EXPECT_EQ(Decode(dir.File("both.codeBTF"), 0), Decode(dir.File("a.codeBTF"), 0));
}

TEST(MaterialSet, AMaterialThatDoesNotFitFailsBeforeAnyWorkNamingBothFilesAndTheField) {
  test::TempDir dir;
  const std::string a = dir.File("a.onionBTF");
  test::WriteSyntheticOnion(a, 4, 4, kCounts);
  const std::uint32_t otherBetas[4] = {4, 3, 5, 4};
  struct Case {
    std::string name, field;
    std::function<void(const std::string&)> write;
  } cases[] = {
      {"betas", "betas", [&](const std::string& p) { test::WriteSyntheticOnion(p, 4, 4, otherBetas); }},
      {"channels", "channels", [&](const std::string& p) { test::WriteSyntheticOnion(p, 4, 4, kCounts, 4); }},
      {"range", "dynamic range", [&](const std::string& p) { test::WriteSyntheticOnion(p, 4, 4, kCounts, 3, true); }},
  };
  for (const Case& c : cases) {
    const std::string b = dir.File(c.name + ".onionBTF");
    c.write(b);
    const std::string out = dir.File(c.name + ".codeBTF");
    const std::string body =
        fmt::format(R"(<Materials><Material name="a" file="{}"/><Material name="b" file="{}"/></Materials>)", a, b) +
        test::Hfm10Pipeline(0.95) + kOneStage;
    const auto doc = test::CompressorDocument(body, {out});
    const compress::CompressorConfig config = test::ParseCompressorConfig(doc, {out});
    try {
      compress::CheckConfig(config);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const DataError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(b), std::string::npos) << what;
      EXPECT_NE(what.find(a), std::string::npos) << what;
      EXPECT_NE(what.find(c.field), std::string::npos) << what;
    }
    compress::CpuBackend cpu;
    EXPECT_THROW(compress::Compress(config, cpu), DataError) << c.name;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.name;
  }
  // Two materials that both call themselves "synthetic" need names from the config.
  const std::string out = dir.File("names.codeBTF");
  const auto doc =
      test::CompressorDocument(fmt::format(R"(<Materials><Material file="{}"/><Material file="{}"/></Materials>)", a,
                                           dir.File("betas.onionBTF")) +
                                   test::Hfm10Pipeline(0.95) + kOneStage,
                               {out});
  test::WriteSyntheticOnion(dir.File("betas.onionBTF"), 2, 2, kCounts);
  try {
    compress::CheckConfig(test::ParseCompressorConfig(doc, {out}));
    ADD_FAILURE() << "two materials of one name accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic"), std::string::npos) << e.what();
  }
}

TEST(MaterialSet, BadBatchConfigsFailAtTheirLine) {
  test::TempDir dir;
  const std::string body = test::Hfm10Pipeline(0.95) + kOneStage;
  const std::vector<std::string> args = {dir.File("o.codeBTF")};
  const std::pair<std::string, std::string> cases[] = {
      {"<Materials>\n<Material name=\"x\" file=\"a\"/>\n<Material name=\"x\" file=\"b\"/></Materials>", "test.xml:4"},
      {"<Materials>\n</Materials>", "test.xml:2"},
      {"<Materials>\n<Material name=\"x\"/></Materials>", "test.xml:3"},
      {"<Materials>\n<Material name=\"x\" file=\"a\" size=\"3\"/></Materials>", "size"},
      {"<OnionBTF><Source>a</Source></OnionBTF>\n<Materials><Material file=\"a\"/></Materials>", "not both"},
  };
  for (const auto& [xml, expected] : cases) {
    try {
      const auto doc = test::CompressorDocument(xml + body, args);
      test::ParseCompressorConfig(doc, args);
      ADD_FAILURE() << "accepted: " << xml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

TEST(MaterialSet, VersionThreeFilesSurviveEveryTruncationAndFlippedByte) {
  test::TempDir dir;
  Set s;
  s.pathA = dir.File("a.onionBTF");
  s.pathB = dir.File("b.onionBTF");
  const std::uint32_t counts[4] = {2, 2, 3, 3};
  test::WriteSyntheticOnion(s.pathA, 4, 4, counts);
  test::WriteSyntheticOnion(s.pathB, 2, 3, counts);
  const std::string path = dir.File("set.codeBTF");
  CompressSet(Batch(s) + test::Hfm10Pipeline(0.95) + kOneStage + "<CodeBTF><Options huffman=\"always\"/></CodeBTF>",
              {path});
  const format::CodeBtf code = format::ReadCodeBtf(path);
  ASSERT_EQ(code.MaterialCount(), 2u);
  // Round trip, and a selected material written alone is a valid single-material file.
  format::WriteCodeBtf(dir.File("again.codeBTF"), code);
  EXPECT_EQ(test::Slurp(dir.File("again.codeBTF")), test::Slurp(path));
  format::WriteCodeBtf(dir.File("second.codeBTF"), format::SelectMaterial(code, 1));
  const format::CodeBtf second = format::ReadCodeBtf(dir.File("second.codeBTF"));
  EXPECT_EQ(second.MaterialCount(), 1u);
  EXPECT_EQ(second.material.name, "second");
  EXPECT_NO_THROW(format::UnpackCodebooks(dir.File("second.codeBTF"), second));
  EXPECT_THROW(format::SelectMaterial(code, 2), InternalError);

  // code_btf_test.cpp's loops cover the version-2 part byte by byte; here every byte of what
  // version 3 adds (the preamble, the material table at the header's end, the further roots'
  // streams at the file's end), and every 5th byte elsewhere (the loops cost file writes).
  const std::string bytes = test::Slurp(path);
  std::uint64_t headerBytes = 0, tableStart = 0, rootBytes = 0;
  {
    format::CodeBtf one = code;
    one.moreMaterials.clear();
    std::uint64_t sectionBytes = 0;
    for (const auto& sec : one.codebooks) sectionBytes += sec.codebook.bits.size();
    tableStart = format::CodeBtfFileBytes(one) - sectionBytes - 4;  // its u32 count of further materials
    for (const auto& m : code.moreMaterials) rootBytes += m.root.bits.size();
    headerBytes = bytes.size() - sectionBytes - rootBytes;
  }
  ASSERT_GT(headerBytes, tableStart + 40) << "the material table: a Material and a Packed root";
  const auto covered = [&](std::size_t i) {
    return i < 24 || (i >= tableStart && i <= headerBytes) || i + rootBytes + 1 >= bytes.size() || i % 5 == 0;
  };
  const std::string bad = dir.File("bad.codeBTF");
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    if (!covered(n)) continue;
    std::ofstream(bad, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(n));
    EXPECT_THROW(format::ReadCodeBtf(bad), Error) << "prefix of " << n << " of " << bytes.size() << " bytes";
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (!covered(i)) continue;
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    std::ofstream(bad, std::ios::binary | std::ios::trunc)
        .write(flipped.data(), static_cast<std::streamsize>(flipped.size()));
    EXPECT_THROW(format::ReadCodeBtf(bad), Error) << "byte " << i;
  }
  // Consistent but wrong sets are refused by the reader too.
  const auto refused = [&](const char* what, const std::function<void(format::CodeBtf&)>& change) {
    format::CodeBtf c = code;
    change(c);
    format::WriteCodeBtf(bad, c);
    EXPECT_THROW(format::ReadCodeBtf(bad), DataError) << what;
  };
  refused("a duplicate name", [](format::CodeBtf& c) { c.moreMaterials[0].material.name = c.material.name; });
  refused("other channels", [](format::CodeBtf& c) { c.moreMaterials[0].material.channelNames.push_back("X"); });
  refused("a root of the wrong size", [](format::CodeBtf& c) { c.moreMaterials[0].material.width = 3; });
  refused("another dynamic range",
          [](format::CodeBtf& c) { c.moreMaterials[0].material.dynamicRange = DynamicRange::kHdr; });
}

TEST(MaterialSet, ABatchResumesToTheBytesOfAnUninterruptedRun) {
  test::TempDir dir;
  const Set s = WriteSet(dir);
  const std::string body = Batch(s) + test::Hfm10Pipeline(0.97) + R"(<Stages>
  <Stage name="strict" texels="25%" order="halton"/>
  <Stage name="rest" texels="rest" order="random" seed="3"><Node id="P3" orderCache="true"/></Stage>
</Stages><WindowManager><Window size="3"/></WindowManager>)";
  CompressSet(body, {dir.File("whole.codeBTF")});
  struct Stop {};
  // 16 texels of the first material (4 + 12), 24 of the second (6 + 18): stop in each step.
  for (std::uint64_t stopAfter : {3, 16, 17, 22, 39}) {
    const std::string state = dir.File(fmt::format("s{}.stateBTF", stopAfter));
    const std::string out = dir.File(fmt::format("r{}.codeBTF", stopAfter));
    const std::string withState = body + fmt::format("<StateBTF target=\"{}\" texels=\"1\" seconds=\"0\"/>", state);
    std::uint64_t done = 0;
    EXPECT_THROW(CompressSet(withState, {out},
                             [&](compress::Pipeline&, std::uint64_t) {
                               if (++done == stopAfter) throw Stop{};
                             }),
                 Stop);
    EXPECT_EQ(format::ReadStateBtf(state).texelsDone, stopAfter);
    const auto doc = test::CompressorDocument(withState, {out});
    compress::CompressorConfig config = test::ParseCompressorConfig(doc, {out});
    config.state.resume = state;
    compress::CpuBackend cpu;
    compress::Compress(config, cpu);
    EXPECT_EQ(test::Slurp(out), test::Slurp(dir.File("whole.codeBTF"))) << "stopped after " << stopAfter;
  }
}

TEST(MaterialSet, TheExecutableCompressesABatchAndBtfinfoListsItsMaterials) {
  test::TempDir dir;
  const Set s = WriteSet(dir);
  const std::string config = dir.File("batch.xml");
  std::ofstream(config) << "<BTFCut version=\"1.0\"><Compressor><Compute backend=\"cpu\"/>"
                        << "<Materials><Material name=\"first\" file=\"BTFCUT_ARG1\"/><Material name=\"second\" "
                           "file=\"BTFCUT_ARG2\"/></Materials>"
                        << test::Hfm10Pipeline(0.95) << kOneStage
                        << "<CodeBTF><Target>BTFCUT_ARG3</Target></CodeBTF></Compressor></BTFCut>\n";
  const std::string out = dir.File("set.codeBTF");
  const test::ToolResult r = test::RunTool(
      "compressor",
      fmt::format("'{}' '{}' '{}' '{}' --quiet --report '{}'", config, s.pathA, s.pathB, out, dir.File("r.json")),
      dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(test::Slurp(dir.File("r.json")));
  ASSERT_EQ(report["materials"].size(), 2u);
  EXPECT_EQ(report["materials"][1]["name"], "second");
  EXPECT_GT(report["materials"][1]["quality"]["mean_ssim"].get<double>(), 0.9);
  const test::ToolResult info = test::RunTool("btfinfo", "'" + out + "' --verify --json", dir.Path().string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_NE(info.out.find("\"second\""), std::string::npos) << info.out;
  const test::ToolResult text = test::RunTool("btfinfo", "'" + out + "'", dir.Path().string());
  EXPECT_NE(text.out.find("material 1:"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace btf
