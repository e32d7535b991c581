// Fuzz target: the onionBTF reader (header, then the first, a middle and the last texel).
#include "btfcut/errors.h"
#include "btfcut/formats/onion_btf.h"
#include "fuzz_input.h"

#include <cmath>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.onionBTF", data, size);
  try {
    btf::format::OnionBtfReader reader(path);
    const auto& h = reader.Header();
    const std::uint64_t texels = h.material.TexelCount();
    std::vector<float> values(h.ValuesPerTexel());
    for (std::uint64_t t : {std::uint64_t{0}, texels / 2, texels - 1}) {
      reader.ReadLinear(t, 1, values);
      for (float v : values) BTF_FUZZ_ASSERT(!std::isnan(v));
    }
  } catch (const btf::Error&) {
  }
  return 0;
}
