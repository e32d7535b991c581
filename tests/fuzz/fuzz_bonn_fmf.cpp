// Fuzz target: the Bonn FMF reader (fuzz_bonn.h); inputs start after "!FMF12FCER".
#include "fuzz_bonn.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return btf::fuzz::FuzzBonn("!FMF12FCER", data, size);
}
