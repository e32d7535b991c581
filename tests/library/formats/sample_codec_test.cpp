// Transfer functions of 8-bit samples against their closed forms, and code round trips.
#include "btfcut/formats/sample_codec.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf::format {
namespace {

TEST(SampleCodec, EightBitCodesDecodeThroughTheirTransferFunction) {
  const SampleEncoding gamma{SampleType::kU8, Transfer::kGamma, 2.2f};
  const SampleEncoding srgb{SampleType::kU8, Transfer::kSrgb, 2.2f};
  const SampleEncoding linear{SampleType::kU8, Transfer::kLinear, 2.2f};
  EXPECT_FLOAT_EQ(LinearFromCode(gamma, 0), 0.0f);
  EXPECT_FLOAT_EQ(LinearFromCode(gamma, 255), 1.0f);
  EXPECT_NEAR(LinearFromCode(gamma, 128), std::pow(128.0f / 255.0f, 2.2f), 1e-6f);
  EXPECT_NEAR(LinearFromCode(srgb, 10), 10.0f / 255.0f / 12.92f, 1e-7f) << "sRGB's linear toe";
  EXPECT_NEAR(LinearFromCode(srgb, 200), std::pow((200.0f / 255.0f + 0.055f) / 1.055f, 2.4f), 1e-6f);
  EXPECT_FLOAT_EQ(LinearFromCode(linear, 51), 0.2f);
}

TEST(SampleCodec, EveryEightBitCodeSurvivesDecodeThenEncode) {
  for (const Transfer transfer : {Transfer::kLinear, Transfer::kGamma, Transfer::kSrgb}) {
    const SampleEncoding e{SampleType::kU8, transfer, 2.2f};
    std::vector<std::byte> codes(256);
    for (unsigned i = 0; i < 256; ++i) codes[i] = static_cast<std::byte>(i);
    std::vector<float> linear(256);
    DecodeToLinear(e, codes, linear);
    std::vector<std::byte> again(256);
    EncodeFromLinear(e, linear, again);
    EXPECT_EQ(again, codes) << ToString(transfer);
  }
}

TEST(SampleCodec, EncodingClampsOutOfRangeLdrValues) {
  const SampleEncoding e{SampleType::kU8, Transfer::kLinear, 2.2f};
  const std::vector<float> values = {-0.5f, 2.0f};
  std::vector<std::byte> out(2);
  EncodeFromLinear(e, values, out);
  EXPECT_EQ(out[0], std::byte{0});
  EXPECT_EQ(out[1], std::byte{255});
}

}  // namespace
}  // namespace btf::format
