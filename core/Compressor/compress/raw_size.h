// The compression ratio's raw size (docs/compressor.md, ratio convention), and how it was obtained.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "compress/compressor_config.h"

#include <cstdint>
#include <string>

namespace btf::compress {

// Raw size convention: views x lights x width x height x channels x (1 byte LDR, 2 bytes HDR).
struct RawSize {
  std::uint64_t bytes = 0;
  std::uint64_t sourceSamples = 0;  // views x lights recorded in the codeBTF (0 = unknown)
  std::string basis;
};

RawSize RawSizeOf(const CompressorConfig& config, const format::OnionBtfHeader& header);

}  // namespace btf::compress
