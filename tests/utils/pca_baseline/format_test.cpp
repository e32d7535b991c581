// pcaBTF format: round trips at 8 and 16 bits, exact size, the quantization bound, and every
// truncated prefix and every flipped byte failing with a DataError (never a crash or a NaN).
#include "pca_test_data.h"

#include "btfcut/errors.h"
#include "btfcut/formats/pca_btf.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace btf {
namespace {

format::PcaBtf SmallPca(std::uint8_t bits) {
  const std::uint32_t counts[4] = {2, 2, 2, 3};
  const format::OnionBtfHeader h = test::TinyOnionHeader(3, 2, counts);
  format::PcaBtf pca;
  pca.material = h.material;
  pca.discretization = h.discretization;
  pca.compressor = "format test";
  pca.sourceViews = 20;
  pca.sourceLights = 30;
  pca.transform = 1;
  pca.bits = bits;
  std::mt19937 rng(11);
  const std::uint32_t top = (1u << bits) - 1u;
  for (std::uint32_t c = 0; c < 3; ++c) {
    format::PcaChannel ch;
    ch.components = c;  // 0, 1, 2: an empty channel too
    ch.values = {-1.0f, 2.0f};
    for (std::uint32_t r = 0; r < 1 + 2 * c; ++r)
      ch.ranges.push_back({-0.5f * static_cast<float>(r), 0.25f + static_cast<float>(r)});
    ch.codes.resize(pca.ChannelCodes(c));
    for (auto& code : ch.codes) code = static_cast<std::uint16_t>(rng() % (top + 1));
    pca.channels.push_back(ch);
  }
  return pca;
}

std::string Slurp(const std::string& path) { return test::Slurp(path); }

void Spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(PcaBtfFormat, RoundTripAndExactSize) {
  test::TempDir dir;
  for (std::uint8_t bits : {std::uint8_t{8}, std::uint8_t{16}}) {
    const format::PcaBtf pca = SmallPca(bits);
    const std::string path = dir.File("small.pcaBTF");
    format::WritePcaBtf(path, pca);
    EXPECT_EQ(std::filesystem::file_size(path), format::PcaBtfFileBytes(pca));
    EXPECT_EQ(format::ReadPcaBtf(path), pca) << int(bits);
  }
}

TEST(PcaBtfFormat, QuantizationStaysWithinHalfAStep) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-3.0f, 7.0f);
  std::vector<float> values(5000);
  for (float& v : values) v = u(rng);
  values[0] = -3.0f;  // the range's ends are exact
  values[1] = 7.0f;
  for (unsigned bits : {8u, 16u}) {
    const format::QuantizedRange range = format::RangeOf(values);
    std::vector<std::uint16_t> codes(values.size());
    format::Quantize(values, range, bits, codes);
    // The stated bound: half a step, (max - min) / (2 (2^bits - 1)), plus float rounding of the
    // decode (a few ulp of the range's magnitude, 7).
    const double bound =
        (double{range.maximum} - double{range.minimum}) / (2.0 * ((1u << bits) - 1u)) + 8 * 7.0 * 1.2e-7;
    double worst = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      worst = std::max(worst, std::abs(static_cast<double>(format::Dequantize(codes[i], range, bits)) -
                                       static_cast<double>(values[i])));
    }
    EXPECT_LE(worst, bound) << bits;
    EXPECT_GT(worst, 0.5 * bound) << "the bound should be tight on uniform data";
    EXPECT_EQ(format::Dequantize(codes[0], range, bits), -3.0f);
    EXPECT_EQ(format::Dequantize(codes[1], range, bits), 7.0f);
  }
  // A constant vector: every code decodes to the constant.
  const std::vector<float> flat(10, 0.25f);
  std::vector<std::uint16_t> codes(flat.size());
  format::Quantize(flat, format::RangeOf(flat), 8, codes);
  EXPECT_EQ(format::Dequantize(codes[3], format::RangeOf(flat), 8), 0.25f);
}

TEST(PcaBtfFormat, EveryTruncationFailsCleanly) {
  test::TempDir dir;
  const std::string path = dir.File("t.pcaBTF"), cut = dir.File("cut.pcaBTF");
  format::WritePcaBtf(path, SmallPca(16));
  const std::string bytes = Slurp(path);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    Spit(cut, bytes.substr(0, n));
    EXPECT_THROW(format::ReadPcaBtf(cut), DataError) << "prefix of " << n << " bytes";
  }
  Spit(cut, bytes + std::string(1, '\0'));
  try {
    format::ReadPcaBtf(cut);
    ADD_FAILURE() << "a trailing byte was accepted";
  } catch (const DataError& e) {
    EXPECT_EQ(e.Field(), "file size");
    EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << "the message names the file";
  }
}

TEST(PcaBtfFormat, EveryFlippedByteFailsCleanly) {
  test::TempDir dir;
  const std::string path = dir.File("f.pcaBTF"), bad = dir.File("bad.pcaBTF");
  format::WritePcaBtf(path, SmallPca(8));
  const std::string bytes = Slurp(path);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    Spit(bad, flipped);
    EXPECT_THROW(format::ReadPcaBtf(bad), DataError) << "byte " << i;
  }
}

TEST(PcaBtfFormat, ErrorsNameTheField) {
  test::TempDir dir;
  const std::string path = dir.File("e.pcaBTF");
  format::WritePcaBtf(path, SmallPca(8));
  std::string bytes = Slurp(path);
  const auto field = [&](const std::string& content) {
    Spit(path, content);
    try {
      format::ReadPcaBtf(path);
    } catch (const DataError& e) {
      return e.Field();
    }
    return std::string("(accepted)");
  };
  std::string v = bytes;
  v[8] = 2;  // version 2
  EXPECT_EQ(field(v), "version");
  std::string m = bytes;
  m[6] = 'O';  // an onionBTF's magic
  EXPECT_EQ(field(m), "magic");
  std::string last = bytes;
  last.back() = static_cast<char>(last.back() ^ 1);
  EXPECT_EQ(field(last), "channel 2 section");
}

}  // namespace
}  // namespace btf
