// onionBTF round trips (f32 exact, f16 within half precision), layout and validation.
#include "format_fixtures.h"
#include "support/temp_dir.h"

#include <cmath>
#include <filesystem>

namespace btf::format {
namespace {

TEST(OnionBtf, F32RoundTripIsExactAndIndexingIsBetaFastest) {
  test::TempDir dir;
  const OnionBtfHeader h = test::SmallOnionHeader(SampleType::kF32);
  EXPECT_EQ(h.ValuesPerTexel(), 2u * 3 * 3 * 2 * 4);
  EXPECT_EQ(h.ValueIndex(0, 0, 0, 1, 0), 4u) << "beta is the fastest angular index";
  EXPECT_EQ(h.ValueIndex(0, 0, 1, 0, 0), 8u);
  EXPECT_EQ(h.ValueIndex(0, 1, 0, 0, 0), 24u);
  EXPECT_EQ(h.ValueIndex(1, 0, 0, 0, 3), 75u);
  const std::vector<float> values = test::RandomValues(h.ValuesPerTexel() * h.material.TexelCount(), -1.0f, 1e4f);
  {
    OnionBtfWriter writer(dir.File("a.onionBTF"), h);
    writer.AppendLinear(values);
    writer.Commit();
  }
  OnionBtfReader reader(dir.File("a.onionBTF"));
  EXPECT_EQ(reader.Header(), h);
  std::vector<float> back(values.size());
  reader.ReadLinear(0, h.material.TexelCount(), back);
  EXPECT_EQ(back, values);
}

TEST(OnionBtf, F16KeepsElevenBitsAndClampsBeyondHalfRange) {
  test::TempDir dir;
  const OnionBtfHeader h = test::SmallOnionHeader(SampleType::kF16);
  std::vector<float> values = test::RandomValues(h.ValuesPerTexel() * h.material.TexelCount(), 1e-3f, 1e3f);
  values[0] = 1e6f;  // beyond the largest half (65504): stored as 65504, never as infinity
  {
    OnionBtfWriter writer(dir.File("h.onionBTF"), h);
    writer.AppendLinear(values);
    writer.Commit();
  }
  OnionBtfReader reader(dir.File("h.onionBTF"));
  std::vector<float> back(values.size());
  reader.ReadLinear(0, h.material.TexelCount(), back);
  EXPECT_EQ(back[0], 65504.0f);
  for (std::size_t i = 1; i < values.size(); ++i) {
    // half has an 11-bit significand: relative rounding error <= 2^-11
    EXPECT_NEAR(back[i], values[i], std::abs(values[i]) / 2048.0f) << i;
  }
}

TEST(OnionBtf, RejectsNonFiniteValuesAndLeavesNoFile) {
  test::TempDir dir;
  const OnionBtfHeader h = test::SmallOnionHeader(SampleType::kF32);
  std::vector<float> values(h.ValuesPerTexel() * h.material.TexelCount(), 0.5f);
  values[17] = INFINITY;
  {
    OnionBtfWriter writer(dir.File("n.onionBTF"), h);
    EXPECT_THROW(writer.AppendLinear(values), Error);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("n.onionBTF")));
  EXPECT_TRUE(std::filesystem::is_empty(dir.Path())) << "the temporary must be removed too";
}

TEST(OnionBtf, ValidatesTheDiscretization) {
  test::TempDir dir;
  OnionBtfHeader h = test::SmallOnionHeader(SampleType::kF32);
  h.discretization.alphas = {0.0, 0.0};
  EXPECT_THROW(OnionBtfWriter(dir.File("x.onionBTF"), h), DataError) << "steps must increase";
  h = test::SmallOnionHeader(SampleType::kF32);
  h.discretization.betas = {-2.0, 0.0};
  EXPECT_THROW(OnionBtfWriter(dir.File("x.onionBTF"), h), DataError) << "beta beyond -pi/2";
  h = test::SmallOnionHeader(SampleType::kU8);
  EXPECT_THROW(OnionBtfWriter(dir.File("x.onionBTF"), h), DataError) << "8-bit onionBTF";
}

}  // namespace
}  // namespace btf::format
