// Fuzz target: the stateBTF reader that `compressor --resume` opens first.
#include "btfcut/errors.h"
#include "btfcut/formats/state_btf.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.stateBTF", data, size);
  try {
    const btf::format::StateBtf state = btf::format::ReadStateBtf(path);
    for (const auto& n : state.nodes)
      BTF_FUZZ_ASSERT(n.columns == 0 ? n.words.empty() : n.words.size() % n.columns == 0);
  } catch (const btf::Error&) {
  }
  return 0;
}
