// CRC-32 through zlib, fed in chunks because zlib's length argument is 32-bit.
#include "btfcut/io/checksum.h"

#include <zlib.h>

#include <algorithm>

namespace btf::io {

std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t seed) {
  uLong crc = seed;
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data());
  std::size_t left = bytes.size();
  while (left > 0) {
    const std::size_t chunk = std::min<std::size_t>(left, 1u << 30);
    crc = crc32_z(crc, data, chunk);
    data += chunk;
    left -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace btf::io
