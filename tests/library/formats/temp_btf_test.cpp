// tempBTF round trips in every sample encoding, streaming in pieces, and header validation.
#include "format_fixtures.h"
#include "support/temp_dir.h"

#include "btfcut/formats/sample_codec.h"

#include <filesystem>

namespace btf::format {
namespace {

using test::SmallTempHeader;

std::vector<std::byte> EncodeAll(const TempBtfHeader& h, const std::vector<float>& linear) {
  std::vector<std::byte> raw(linear.size() * BytesPerSample(h.encoding.type));
  EncodeFromLinear(h.encoding, linear, raw);
  return raw;
}

class TempBtfRoundTrip : public ::testing::TestWithParam<SampleEncoding> {};

TEST_P(TempBtfRoundTrip, HeaderAndSamplesSurviveWhateverTheEncoding) {
  test::TempDir dir;
  TempBtfHeader h = SmallTempHeader(GetParam().type, GetParam().transfer);
  const std::size_t samples = h.SamplesPerTexel() * h.material.TexelCount();
  const std::vector<float> linear = test::RandomValues(samples, 0.0f, 1.0f);
  const std::vector<std::byte> raw = EncodeAll(h, linear);
  {
    TempBtfWriter writer(dir.File("a.tempBTF"), h);
    // Uneven pieces cross block boundaries: 1 texel, then 6, then the remaining 8.
    const std::size_t texelBytes = h.TexelBytes();
    writer.AppendRaw(std::span(raw).subspan(0, texelBytes));
    writer.AppendRaw(std::span(raw).subspan(texelBytes, 6 * texelBytes));
    writer.AppendRaw(std::span(raw).subspan(7 * texelBytes));
    writer.Commit();
  }
  TempBtfReader reader(dir.File("a.tempBTF"));
  EXPECT_EQ(reader.Header(), h);
  EXPECT_EQ(reader.Container().Layout().BlockCount(), 4u);

  std::vector<std::byte> back(raw.size());
  reader.ReadRaw(0, h.material.TexelCount(), back);
  EXPECT_EQ(back, raw) << "raw records must come back bit-exact";

  // Linear decoding: the stored code's exact linear value; the error against the input is bounded
  // by the encoding's resolution (u8: half a code step of the encoded value; f16: 2^-11 relative).
  std::vector<float> decoded(h.SamplesPerTexel() * 3);
  reader.ReadLinear(5, 3, decoded);  // texels 5..7 span two blocks
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    const float expected = linear[5 * h.SamplesPerTexel() + i];
    const float tolerance = h.encoding.type == SampleType::kU8    ? 0.5f / 255.0f * 3.0f  // slope of gamma <= ~3 here
                            : h.encoding.type == SampleType::kF16 ? std::abs(expected) / 2048.0f + 1e-7f
                                                                  : 0.0f;
    EXPECT_NEAR(decoded[i], expected, tolerance) << "sample " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, TempBtfRoundTrip,
                         ::testing::Values(SampleEncoding{SampleType::kU8, Transfer::kLinear, 2.2f},
                                           SampleEncoding{SampleType::kU8, Transfer::kGamma, 2.2f},
                                           SampleEncoding{SampleType::kU8, Transfer::kSrgb, 2.2f},
                                           SampleEncoding{SampleType::kF16, Transfer::kLinear, 2.2f},
                                           SampleEncoding{SampleType::kF32, Transfer::kLinear, 2.2f}));

TEST(TempBtf, SampleIndexIsViewMajorThenLightThenChannel) {
  const TempBtfHeader h = SmallTempHeader(SampleType::kF32);
  EXPECT_EQ(h.SampleIndex(0, 0, 0), 0u);
  EXPECT_EQ(h.SampleIndex(0, 0, 2), 2u);
  EXPECT_EQ(h.SampleIndex(0, 1, 0), 3u);
  EXPECT_EQ(h.SampleIndex(1, 0, 0), 9u);
  EXPECT_EQ(h.SamplesPerTexel(), 18u);
}

TEST(TempBtf, WriterPicksBlocksOfAboutFourMebibytes) {
  test::TempDir dir;
  TempBtfHeader h = SmallTempHeader(SampleType::kU8);
  h.texelsPerBlock = 0;
  TempBtfWriter writer(dir.File("b.tempBTF"), h);
  EXPECT_EQ(writer.Header().texelsPerBlock, 15u) << "a tiny file is one block";
}

TEST(TempBtf, InvalidHeadersAreRejectedBeforeAnythingIsWritten) {
  test::TempDir dir;
  const std::string path = dir.File("bad.tempBTF");
  auto expectRejected = [&](TempBtfHeader h, const std::string& field) {
    try {
      TempBtfWriter writer(path, h);
      FAIL() << "accepted a header with a bad " << field;
    } catch (const DataError& e) {
      EXPECT_EQ(e.Field(), field) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  };
  TempBtfHeader h = SmallTempHeader(SampleType::kU8);
  h.material.width = 0;
  expectRejected(h, "width");
  h = SmallTempHeader(SampleType::kU8);
  h.material.channelNames.clear();
  expectRejected(h, "channels");
  h = SmallTempHeader(SampleType::kU8);
  h.lights.clear();
  expectRejected(h, "lights");
  h = SmallTempHeader(SampleType::kU8);
  h.views[1].azimuth = 7.0;  // beyond 2 pi
  expectRejected(h, "views");
  h = SmallTempHeader(SampleType::kF16, Transfer::kGamma);
  expectRejected(h, "transfer");
}

TEST(TempBtf, ANonFiniteSampleCannotBeEncoded) {
  const TempBtfHeader h = SmallTempHeader(SampleType::kF16);
  const std::vector<float> values = {0.5f, std::nanf(""), 1.0f};
  std::vector<std::byte> out(values.size() * 2);
  EXPECT_THROW(EncodeFromLinear(h.encoding, values, out), Error);
}

}  // namespace
}  // namespace btf::format
