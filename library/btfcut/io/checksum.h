// CRC-32 (zlib's: polynomial 0xEDB88320 reflected, seed-chained) of byte ranges, the checksum of
// every header and data block in our formats.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace btf::io {

std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t seed = 0);

// Every reader decides "corrupt" here. The fuzzing build (cmake -DBTFCUT_FUZZING=ON, which defines
// libFuzzer's FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION) still computes each checksum but never
// rejects one, so that mutated files reach the parsing behind it; no other build defines it.
inline bool ChecksumMismatch(std::uint32_t computed, std::uint32_t stored) {
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  static_cast<void>(computed);
  static_cast<void>(stored);
  return false;
#else
  return computed != stored;
#endif
}

}  // namespace btf::io
