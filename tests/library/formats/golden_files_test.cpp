// Frozen tempBTF, onionBTF, pcaBTF and codeBTF v1/v3/v4 (MLVQ and factor-coded) files (golden/, and the Evaluator's
// codeBTF v2 files): each must keep reading as the values it was written from, today's writers must give the same
// bytes, and every truncated or corrupted copy must fail cleanly. Regenerate rewrites the files of the current versions
// (run by hand only, after a deliberate format change).
#include "format_fixtures.h"

#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/formats/pca_btf.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/corrupted_copies.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace btf {
namespace {

const std::string kGoldenDir = BTFCUT_FORMATS_GOLDEN_DIR;
const std::string kTempGolden = kGoldenDir + "/small_v1.tempBTF";
const std::string kOnionGolden = kGoldenDir + "/small_v1.onionBTF";
const std::string kPcaGolden = kGoldenDir + "/small_v1.pcaBTF";
const std::string kCodeV2Golden = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF";
const std::string kCodeV3Golden = kGoldenDir + "/ldr_hfm10_v3.codeBTF";
const std::string kCodeV1Golden = kGoldenDir + "/ldr_hfm10_v1.codeBTF";     // no Huffman tables yet
const std::string kCodeV4Golden = kGoldenDir + "/ldr_hfm10_v4.codeBTF";     // the codec byte (0: MLVQ)
const std::string kFactorGolden = kGoldenDir + "/small_factor_v4.codeBTF";  // codec 1
const std::string kCodeExpected = kGoldenDir + "/ldr_hfm10.expected";

// Values exact in f32: sample i of the file is i / 8.
std::vector<float> Ramp(std::uint64_t count) {
  std::vector<float> values(count);
  for (std::uint64_t i = 0; i < count; ++i) values[i] = static_cast<float>(i) / 8.0f;
  return values;
}

format::TempBtfHeader TempHeader() { return test::SmallTempHeader(SampleType::kF32); }
format::OnionBtfHeader OnionHeader() { return test::SmallOnionHeader(SampleType::kF32); }

std::vector<float> ReadTemp(const std::string& path, format::TempBtfHeader* header = nullptr) {
  format::TempBtfReader reader(path);
  if (header) *header = reader.Header();
  std::vector<float> values(reader.Header().SamplesPerTexel() * reader.Header().material.TexelCount());
  reader.ReadLinear(0, reader.Header().material.TexelCount(), values);
  return values;
}

std::vector<float> ReadOnion(const std::string& path, format::OnionBtfHeader* header = nullptr) {
  format::OnionBtfReader reader(path);
  if (header) *header = reader.Header();
  std::vector<float> values(reader.Header().ValuesPerTexel() * reader.Header().material.TexelCount());
  reader.ReadLinear(0, reader.Header().material.TexelCount(), values);
  return values;
}

// Every 13th value of texels (0, 0) and (width-1, height-1) as the C++ decoder reference gives
// them: every pipeline node, channel and angular dimension takes part, in a file of a few KB.
std::vector<float> DecodeCorners(const std::string& path) {
  const format::CodeBtf code = format::ReadCodeBtf(path);
  mlvq::TexelDecoder decoder(code, path);
  std::vector<float> values(2 * decoder.ValuesPerTexel());
  decoder.DecodeTexel(0, 0, std::span(values).first(decoder.ValuesPerTexel()));
  decoder.DecodeTexel(code.material.width - 1, code.material.height - 1,
                      std::span(values).last(decoder.ValuesPerTexel()));
  std::vector<float> sampled;
  for (std::size_t i = 0; i < values.size(); i += 13) sampled.push_back(values[i]);
  return sampled;
}

std::vector<float> ReadExpected(const std::string& path) {
  std::ifstream in(path);
  std::vector<float> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    values.push_back(std::stof(line));
  }
  return values;
}

TEST(GoldenFiles, TempBtfReadsAsWritten) {
  format::TempBtfHeader header;
  const std::vector<float> values = ReadTemp(kTempGolden, &header);
  EXPECT_EQ(header, TempHeader());
  EXPECT_EQ(values, Ramp(values.size()));
}

TEST(GoldenFiles, OnionBtfReadsAsWritten) {
  format::OnionBtfHeader header;
  const std::vector<float> values = ReadOnion(kOnionGolden, &header);
  EXPECT_EQ(header, OnionHeader());
  EXPECT_EQ(values, Ramp(values.size()));
}

TEST(GoldenFiles, PcaBtfReadsAsWritten) { EXPECT_EQ(format::ReadPcaBtf(kPcaGolden), test::SmallPcaBtf(8)); }

TEST(GoldenFiles, CodeBtfVersions1To4DecodeToTheFrozenValues) {
  const std::vector<float> expected = ReadExpected(kCodeExpected);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(DecodeCorners(kCodeV1Golden), expected);
  EXPECT_EQ(DecodeCorners(kCodeV2Golden), expected);
  EXPECT_EQ(DecodeCorners(kCodeV3Golden), expected);
  EXPECT_EQ(DecodeCorners(kCodeV4Golden), expected);
  EXPECT_EQ(format::ReadCodeBtf(kCodeV3Golden), format::ReadCodeBtf(kCodeV2Golden));
  EXPECT_EQ(format::ReadCodeBtf(kCodeV4Golden), format::ReadCodeBtf(kCodeV2Golden));
  EXPECT_EQ(format::ReadCodeBtf(kCodeV1Golden), format::ReadCodeBtf(kCodeV2Golden));
  // Not the same file read three times: each version's layout differs.
  EXPECT_NE(test::Slurp(kCodeV1Golden).size(), test::Slurp(kCodeV2Golden).size());
  EXPECT_NE(test::Slurp(kCodeV2Golden).size(), test::Slurp(kCodeV3Golden).size());
  EXPECT_EQ(test::Slurp(kCodeV3Golden).size() + 1, test::Slurp(kCodeV4Golden).size());  // the codec byte
}

TEST(GoldenFiles, FactorCodeBtfReadsAsWritten) {
  EXPECT_EQ(format::ReadCodeBtf(kFactorGolden), test::SmallFactorCodeBtf());
}

// The golden files of the current versions, written by today's writers into `dir`.
void WriteCurrentVersions(const std::string& dir) {
  const std::vector<float> temp = Ramp(TempHeader().SamplesPerTexel() * TempHeader().material.TexelCount());
  format::TempBtfWriter tempWriter(dir + "/small_v1.tempBTF", TempHeader());
  tempWriter.AppendRaw(std::as_bytes(std::span(temp)));
  tempWriter.Commit();
  format::OnionBtfWriter onion(dir + "/small_v1.onionBTF", OnionHeader());
  onion.AppendLinear(Ramp(OnionHeader().ValuesPerTexel() * OnionHeader().material.TexelCount()));
  onion.Commit();
  format::WritePcaBtf(dir + "/small_v1.pcaBTF", test::SmallPcaBtf(8));
  format::WriteCodeBtf(dir + "/ldr_hfm10_v4.codeBTF", format::ReadCodeBtf(kCodeV2Golden));
  format::WriteCodeBtf(dir + "/ldr_hfm10_v3.codeBTF", format::ReadCodeBtf(kCodeV2Golden), 3);
  // zlib 1.2.13 (Debian 12) at level 9: another zlib may deflate to other (equally valid) bytes.
  format::WriteCodeBtf(dir + "/small_factor_v4.codeBTF", test::SmallFactorCodeBtf());
  // Version 1 (the layout before Huffman coding) from the same content: the writer keeps that layout
  // for this file only, so that the reader's version-1 path stays tested.
  format::WriteCodeBtf(dir + "/ldr_hfm10_v1.codeBTF", format::ReadCodeBtf(kCodeV2Golden), 1);
}

// The writers of today give the frozen bytes (the shared header parts included).
TEST(GoldenFiles, TodaysWritersGiveTheFrozenBytes) {
  test::TempDir dir;
  WriteCurrentVersions(dir.Path().string());
  for (const std::string& golden :
       {kTempGolden, kOnionGolden, kPcaGolden, kCodeV4Golden, kCodeV3Golden, kCodeV1Golden, kFactorGolden}) {
    const std::string name = std::filesystem::path(golden).filename().string();
    EXPECT_EQ(test::Slurp(dir.File(name)), test::Slurp(golden)) << name;
  }
}

TEST(GoldenFiles, EveryDamagedCopyFails) {
  test::TempDir dir;
  const std::string bad = dir.File("bad");
  test::ExpectEveryTruncationAndFlipFails(test::Slurp(kTempGolden), bad, [](const std::string& p) { ReadTemp(p); });
  test::ExpectEveryTruncationAndFlipFails(test::Slurp(kOnionGolden), bad, [](const std::string& p) { ReadOnion(p); });
  test::ExpectEveryTruncationAndFlipFails(test::Slurp(kPcaGolden), bad,
                                          [](const std::string& p) { format::ReadPcaBtf(p); });
  for (const std::string& code : {kCodeV1Golden, kCodeV2Golden, kCodeV3Golden, kCodeV4Golden}) {
    test::ExpectEveryTruncationAndFlipFails(test::Slurp(code), bad, [](const std::string& p) { DecodeCorners(p); });
  }
  test::ExpectEveryTruncationAndFlipFails(test::Slurp(kFactorGolden), bad,
                                          [](const std::string& p) { format::ReadCodeBtf(p); });
}

TEST(GoldenFiles, Regenerate) {
  WriteCurrentVersions(kGoldenDir);
  std::ofstream expected(kCodeExpected);
  expected << "# every 13th value of texels (0, 0) and (width-1, height-1) of ldr_hfm10 (TexelDecoder)\n";
  for (float v : DecodeCorners(kCodeV2Golden)) expected << fmt::format("{:.9g}\n", v);
}

}  // namespace
}  // namespace btf
