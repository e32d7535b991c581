// The factor-coded codeBTF (version 4, codec 1): what is written reads back exactly, at every code
// width; every damage is a DataError naming what is wrong; a header that could decode past the
// float range is refused; tools that need codebooks refuse the file clearly.
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/formats/factor_section_writer.h"
#include "format_fixtures.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstring>

namespace btf {
namespace {

std::string Written(const test::TempDir& dir, const format::CodeBtf& code, const char* name = "f.codeBTF") {
  const std::string path = (dir.Path() / name).string();
  format::WriteCodeBtf(path, code);
  return path;
}

std::string ErrorOf(const std::string& path) {
  try {
    format::ReadCodeBtf(path);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(FactorCodeBtf, ReadsBackExactlyAtEveryCodeWidth) {
  test::TempDir dir;
  const format::CodeBtf code = test::SmallFactorCodeBtf();
  const std::string path = Written(dir, code);
  EXPECT_EQ(format::ReadCodeBtf(path), code);
  EXPECT_EQ(std::filesystem::file_size(path), format::CodeBtfFileBytes(code));
  // The fixture's channels 1..3 need 1, 2 and 4 bytes per code: each width is really used.
  const format::FactorStreams streams = format::DeflateFactorStreams(*code.factor);
  std::vector<int> widths;
  for (const auto& e : streams.entries) widths.push_back(e.width);
  EXPECT_EQ(widths, (std::vector<int>{1, 1, 1, 1, 1, 2, 2, 2, 2, 1, 4, 4, 4, 4, 4, 4}));
}

TEST(FactorCodeBtf, ChannelsWithoutComponentsAndTheYCbCrDomainsRoundTrip) {
  test::TempDir dir;
  format::CodeBtf code = test::SmallFactorCodeBtf();
  code.material.channelNames = {"R", "G", "B"};
  code.factor->channels.resize(3);  // channel 0 has no component: a constant-over-texels channel
  for (auto domain : {factor::ColourDomain::kYCbCr, factor::ColourDomain::kSquareRootYCbCr}) {
    code.factor->domain = domain;
    EXPECT_EQ(format::ReadCodeBtf(Written(dir, code)), code);
  }
}

TEST(FactorCodeBtf, EveryTruncationAndEveryFlippedByteIsADataError) {
  test::TempDir dir;
  const std::string path = Written(dir, test::SmallFactorCodeBtf());
  const std::vector<char> bytes = test::ReadAll(path);
  const std::string damaged = (dir.Path() / "d.codeBTF").string();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    test::WriteAll(damaged, std::vector<char>(bytes.begin(), bytes.begin() + std::ptrdiff_t(n)));
    EXPECT_NE(ErrorOf(damaged), "") << "truncated to " << n << " bytes";
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::vector<char> flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x41);
    test::WriteAll(damaged, flipped);
    EXPECT_NE(ErrorOf(damaged), "") << "byte " << i << " flipped";
  }
  std::vector<char> longer = bytes;
  longer.push_back(0);
  test::WriteAll(damaged, longer);
  EXPECT_NE(ErrorOf(damaged).find("trailing bytes"), std::string::npos);
}

TEST(FactorCodeBtf, ValuesThatCouldLeaveTheFloatRangeAreRefused) {
  test::TempDir dir;
  format::CodeBtf code = test::SmallFactorCodeBtf();
  // Channel 3's codes reach 1e5 each: a scale of 1e9 lets one product reach 1e19 > 1e18.
  code.factor->channels[3].scales[0] = 1e9f;
  const std::string message = ErrorOf(Written(dir, code));
  EXPECT_NE(message.find("factor channel 3"), std::string::npos) << message;
  EXPECT_NE(message.find("decoded values could reach"), std::string::npos) << message;
}

TEST(FactorCodeBtf, HeaderFieldsOutsideTheirRulesNameTheField) {
  test::TempDir dir;
  format::CodeBtf code = test::SmallFactorCodeBtf();
  code.factor->domain = factor::ColourDomain::kYCbCr;  // 4 channels: no YCbCr
  EXPECT_THROW(Written(dir, code), InternalError);
  code = test::SmallFactorCodeBtf();
  code.factor->channels[2].meanMinimum = 5.0f;  // above its maximum
  EXPECT_NE(ErrorOf(Written(dir, code)).find("factor channel 2 mean range"), std::string::npos);
  code = test::SmallFactorCodeBtf();
  code.factor->channels[1].singularValues[0] = -1.0f;
  EXPECT_NE(ErrorOf(Written(dir, code)).find("singular value"), std::string::npos);
  code = test::SmallFactorCodeBtf();
  code.pipeline.planes = 1;
  code.pipeline.nodes.resize(1);  // a factor file holds no pipeline
  EXPECT_THROW(Written(dir, code), InternalError);
  // Without any component no stream bounds the texels: the layout bound does (1025 x 1024 texels,
  // 4 channels of 8 columns: 134 MB of rows for a few KB of means), and 512 x 512 (34 MB) passes.
  code = test::SmallFactorCodeBtf();
  for (auto& ch : code.factor->channels) {
    ch.scales.clear();
    ch.singularValues.clear();
    ch.basisCodes.clear();
    ch.coefficientCodes.clear();
  }
  for (std::uint32_t side : {1025u, 512u}) {
    code.material.width = side;
    code.material.height = side == 1025 ? 1024 : side;
    for (auto& ch : code.factor->channels) ch.texels = static_cast<std::uint32_t>(code.material.TexelCount());
    const std::string message = ErrorOf(Written(dir, code));
    if (side == 1025) {
      EXPECT_NE(message.find("the decoder's layout would take"), std::string::npos) << message;
    } else {
      EXPECT_EQ(message, "");
    }
  }
  // Zero codes deflate 1000:1: a small file may not ask for a decoder layout beyond 256 x its codes
  // + 64 MiB (here one component over 2048 x 2048 texels: 134 MB of layout for a few KB).
  code = test::SmallFactorCodeBtf();
  code.material.width = code.material.height = 2048;
  code.material.channelNames = {"Y"};
  code.factor->channels.resize(2);
  code.factor->channels.erase(code.factor->channels.begin());  // channel 1: one component
  code.factor->channels[0].texels = 2048 * 2048;
  code.factor->channels[0].coefficientCodes.assign(2048 * 2048, 0);
  const std::string layout = ErrorOf(Written(dir, code));
  EXPECT_NE(layout.find("the decoder's layout would take"), std::string::npos) << layout;
  // Version 3 cannot hold a factor code.
  EXPECT_THROW(format::WriteCodeBtf((dir.Path() / "v3.codeBTF").string(), test::SmallFactorCodeBtf(), 3),
               InternalError);
}

TEST(FactorCodeBtf, UnpackingCodebooksOfAFactorFileSaysItHasNone) {
  test::TempDir dir;
  const std::string path = Written(dir, test::SmallFactorCodeBtf());
  try {
    format::UnpackCodebooks(path, format::ReadCodeBtf(path));
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("factor-coded"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace btf
