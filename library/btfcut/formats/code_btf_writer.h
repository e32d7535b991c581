// Writing codeBTF files: the Compressor's (and the tests') half of the format; decoders include
// code_btf.h only. See docs/formats.md.
#pragma once

#include "btfcut/formats/code_btf.h"

#include <cstdint>
#include <string>

namespace btf::format {

// Writes atomically (io::AtomicFile). Throws InternalError when `code` is inconsistent. `version`:
// the current one; earlier layouts (1: no Huffman tables, 2: one material) only for the golden
// files the reader keeps being tested against (InternalError when `code` needs a later version).
void WriteCodeBtf(const std::string& path, const CodeBtf& code, std::uint32_t version = kCodeBtfVersion);
// Bytes WriteCodeBtf would write (the compression ratio's denominator).
std::uint64_t CodeBtfFileBytes(const CodeBtf& code);

}  // namespace btf::format
