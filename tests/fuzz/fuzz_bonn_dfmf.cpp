// Fuzz target: the Bonn DFMF reader (fuzz_bonn.h); inputs start after "!DFMF08FCR".
#include "fuzz_bonn.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return btf::fuzz::FuzzBonn("!DFMF08FCR", data, size);
}
