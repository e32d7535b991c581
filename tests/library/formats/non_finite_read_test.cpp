// A NaN or infinity stored in a tempBTF or onionBTF (f16/f32 can hold them; the writers refuse
// them) is a DataError naming the texel when read, never a value handed on (found by fuzz_temp_btf).
#include "btfcut/formats/texel_file.h"
#include "format_fixtures.h"
#include "support/temp_dir.h"

#include <cmath>
#include <cstring>

namespace btf::format {
namespace {

void ExpectTexelRefused(const std::function<void()>& read, const std::string& texel) {
  try {
    read();
    ADD_FAILURE() << "a non-finite sample was read";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'samples': " + texel), std::string::npos) << e.what();
  }
}

TEST(NonFiniteRead, AnF16NanInATempBtfIsRefusedNamingItsTexel) {
  test::TempDir dir;
  const TempBtfHeader h = test::SmallTempHeader(SampleType::kF16);
  std::vector<std::byte> records(h.material.TexelCount() * h.TexelBytes(), std::byte{0});  // f16 zeros
  const std::size_t nan = 7 * h.TexelBytes() + 2 * 5;  // texel 7, sample 5: 0x7e00, a quiet NaN
  records[nan] = std::byte{0x00};
  records[nan + 1] = std::byte{0x7e};
  const std::string path = dir.File("nan.tempBTF");
  TempBtfWriter writer(path, h);
  writer.AppendRaw(records);
  writer.Commit();
  TempBtfReader reader(path);
  std::vector<float> values(h.SamplesPerTexel());
  reader.ReadLinear(6, 1, values);  // its neighbours read fine
  reader.ReadLinear(8, 1, values);
  // 5 x 3 texels, 2 views x 3 lights x RGB: sample 5 is view 0, light 1, channel 2.
  ExpectTexelRefused([&] { reader.ReadLinear(7, 1, values); }, "texel 7 (x 2, y 1), view 0, light 1, channel 2 is nan");
  std::vector<float> all(h.SamplesPerTexel() * h.material.TexelCount());
  ExpectTexelRefused([&] { reader.ReadLinear(0, h.material.TexelCount(), all); }, "texel 7 (x 2, y 1)");
}

TEST(NonFiniteRead, AnF32InfinityInAnOnionBtfIsRefusedNamingItsTexel) {
  test::TempDir dir;
  const OnionBtfHeader h = test::SmallOnionHeader(SampleType::kF32);
  std::vector<float> values(h.ValuesPerTexel() * h.material.TexelCount(), 0.25f);
  values[4 * h.ValuesPerTexel() + 3] = INFINITY;
  // The container directly: OnionBtfWriter refuses the value this test needs in the file.
  const std::string path = dir.File("inf.onionBTF");
  TexelFileWriter writer(path, Kind::kOnionBtf, kOnionBtfVersion, EncodeOnionBtfHeader(h),
                         TexelLayout{h.material.TexelCount(), h.TexelBytes(), h.texelsPerBlock});
  writer.Append(std::as_bytes(std::span<const float>(values)));
  writer.Commit();
  OnionBtfReader reader(path);
  std::vector<float> texel(h.ValuesPerTexel());
  reader.ReadLinear(3, 1, texel);
  ExpectTexelRefused([&] { reader.ReadLinear(4, 1, texel); }, "texel 4 (x 1, y 1), value 3 is inf");
}

}  // namespace
}  // namespace btf::format
