// Fuzz target: the Bonn BDI reader (fuzz_bonn.h); inputs start after "!BDIF06R2!".
#include "fuzz_bonn.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return btf::fuzz::FuzzBonn("!BDIF06R2!", data, size);
}
