// Fuzz target: the tempBTF reader (header, then the first and last texels through the blocks).
#include "btfcut/errors.h"
#include "btfcut/formats/temp_btf.h"
#include "fuzz_input.h"

#include <cmath>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.tempBTF", data, size);
  try {
    btf::format::TempBtfReader reader(path);
    const auto& h = reader.Header();
    const std::uint64_t texels = h.material.TexelCount();
    // The header was checked against the file size, so one texel's values are affordable.
    std::vector<float> values(h.SamplesPerTexel());
    for (std::uint64_t t : {std::uint64_t{0}, texels / 2, texels - 1}) {
      reader.ReadLinear(t, 1, values);
      for (float v : values) BTF_FUZZ_ASSERT(!std::isnan(v));
    }
  } catch (const btf::Error&) {
  }
  return 0;
}
