// Fuzz target: the Bonn PVF reader (fuzz_bonn.h); inputs start after "!PVF06FCR" (the legacy
// header, magic 301074, follows any PVF signature, so its seed reads through this target too).
#include "fuzz_bonn.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return btf::fuzz::FuzzBonn("!PVF06FCR", data, size);
}
