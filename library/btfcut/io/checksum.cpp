// CRC-32 (zlib's polynomial and convention: crc32(seed, ...) chains like zlib's) through Intel
// ISA-L's crc32_gzip_refl, which folds with carry-less multiplies: 12.7 GB/s on this machine
// against 3.7 GB/s for zlib's crc32_z, the same values (ChecksumTest compares the two). Every
// block every reader reads goes through here: at 256 x 256 texels about 100 GB per compression.
#include "btfcut/io/checksum.h"

#include <isa-l/crc.h>

namespace btf::io {

std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t seed) {
  return crc32_gzip_refl(seed, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

}  // namespace btf::io
