// io::Crc32 is ISA-L's folding CRC; every file we ever wrote was checksummed with zlib's crc32_z.
// The two must agree on every length (the folding code has separate paths for short tails, 16-
// and 64-byte strides and unaligned starts), with seeds and when chained, or no file would load.
#include "btfcut/io/checksum.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <vector>

namespace btf {
namespace {

std::uint32_t Zlib(const std::byte* data, std::size_t size, std::uint32_t seed) {
  return static_cast<std::uint32_t>(crc32_z(seed, reinterpret_cast<const Bytef*>(data), size));
}

TEST(Checksum, Crc32IsZlibsOnEveryLengthOffsetAndSeed) {
  std::mt19937 random(7);
  std::vector<std::byte> bytes(70'000);
  for (std::byte& b : bytes) b = static_cast<std::byte>(random());
  // Every length to 300 from four start offsets (alignment), then long ones around the strides.
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n <= 300; ++n) lengths.push_back(n);
  for (const std::size_t n : {1023u, 1024u, 1025u, 4096u, 65'535u, 65'536u, 69'000u}) lengths.push_back(n);
  for (const std::size_t offset : {0u, 1u, 3u, 8u}) {
    for (const std::size_t n : lengths) {
      const std::span<const std::byte> part(bytes.data() + offset, n);
      for (const std::uint32_t seed : {0u, 0x12345678u, 0xffffffffu}) {
        ASSERT_EQ(io::Crc32(part, seed), Zlib(part.data(), n, seed)) << "length " << n << " offset " << offset;
      }
    }
  }
  // Chained in two pieces, as the readers feed a header then its payload.
  const std::span<const std::byte> all(bytes);
  EXPECT_EQ(io::Crc32(all.subspan(777), io::Crc32(all.first(777))), Zlib(bytes.data(), bytes.size(), 0));
  // The standard check value of CRC-32 ("123456789" -> cbf43926) pins the convention itself.
  const char* check = "123456789";
  EXPECT_EQ(io::Crc32(std::as_bytes(std::span(check, 9))), 0xcbf43926u);
}

}  // namespace
}  // namespace btf
