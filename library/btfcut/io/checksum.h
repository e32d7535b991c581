// CRC-32 (zlib's) of byte ranges, the checksum of every header and data block in our formats.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace btf::io {

std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t seed = 0);

}  // namespace btf::io
