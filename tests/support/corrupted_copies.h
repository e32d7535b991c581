// The loops that freeze a reader's handling of damaged files: every truncated prefix and every
// byte flipped must fail with one of our errors (never crash, never read as valid).
#pragma once

#include "btfcut/errors.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace btf::test {

inline void WriteBytes(const std::string& path, const std::string& bytes, std::size_t size) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(size));
}

// Calls `read(scratch)` on every prefix of `bytes` shorter than the whole and on every copy with
// one byte XORed by `flip`, each written to `scratch`; each must throw btf::Error.
template <typename Read>
void ExpectEveryTruncationAndFlipFails(const std::string& bytes, const std::string& scratch, Read read,
                                       char flip = 0x21) {
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    WriteBytes(scratch, bytes, n);
    EXPECT_THROW(read(scratch), Error) << "prefix of " << n << " bytes";
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ flip);
    WriteBytes(scratch, flipped, flipped.size());
    EXPECT_THROW(read(scratch), Error) << "byte " << i << " flipped";
  }
}

}  // namespace btf::test
