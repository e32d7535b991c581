// Fuzz target: the pcaBTF reader (the PCA baseline's format).
#include "btfcut/errors.h"
#include "btfcut/formats/pca_btf.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.pcaBTF", data, size);
  try {
    const btf::format::PcaBtf pca = btf::format::ReadPcaBtf(path);
    // What a decoder indexes: every channel's codes as its component count implies.
    for (const auto& c : pca.channels) {
      BTF_FUZZ_ASSERT(c.codes.size() == pca.ChannelCodes(c.components));
      BTF_FUZZ_ASSERT(c.ranges.size() == 1 + 2 * std::size_t{c.components});
    }
  } catch (const btf::Error&) {
  }
  return 0;
}
