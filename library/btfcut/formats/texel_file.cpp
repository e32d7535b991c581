// The shared container of tempBTF and onionBTF: preamble, checksummed header, checksummed blocks.
// The reader trusts nothing: every size is checked against the real file size before allocating.
#include "btfcut/formats/texel_file.h"

#include "btfcut/formats/checked_header.h"

#include "btfcut/errors.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"

#include <cstring>
#include <filesystem>
#include <limits>

namespace btf::format {
namespace {

constexpr std::uint64_t kMaxBlockBytes = 1ull << 30;

// a * b, or throws when it overflows 64 bits.
std::uint64_t CheckedMul(std::uint64_t a, std::uint64_t b, const std::string& path, const char* what) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
    throw DataError(path, what, "size overflows 64 bits");
  }
  return a * b;
}

std::uint64_t CheckedAdd(std::uint64_t a, std::uint64_t b, const std::string& path, const char* what) {
  if (b > std::numeric_limits<std::uint64_t>::max() - a) throw DataError(path, what, "size overflows 64 bits");
  return a + b;
}

void PutU32(std::byte* out, std::uint32_t value) { std::memcpy(out, &value, 4); }
std::uint32_t GetU32(const std::byte* in) {
  std::uint32_t value;
  std::memcpy(&value, in, 4);
  return value;
}

std::uint64_t BlockBytes(const TexelLayout& layout) { return std::uint64_t{layout.texelsPerBlock} * layout.texelBytes; }

}  // namespace

// ---------------------------------------------------------------------------------------------

TexelFileWriter::TexelFileWriter(const std::string& path, Kind kind, std::uint32_t version,
                                 std::span<const std::byte> headerPayload, const TexelLayout& layout)
    : file_(path), layout_(layout) {
  if (layout.texelBytes == 0 || layout.texelsPerBlock == 0) throw InternalError("TexelFileWriter: empty layout");
  if (BlockBytes(layout) > kMaxBlockBytes) throw InternalError("TexelFileWriter: block too large");
  if (headerPayload.size() > kMaxHeaderBytes) throw InternalError("TexelFileWriter: header too large");
  std::byte preamble[kPreambleBytes] = {};
  std::memcpy(preamble, Magic(kind), 8);
  PutU32(preamble + 8, version);
  PutU32(preamble + 12, static_cast<std::uint32_t>(headerPayload.size()));
  PutU32(preamble + 16, io::Crc32(headerPayload));
  PutU32(preamble + 20, 0);
  file_.Write(std::span<const std::byte>(preamble, kPreambleBytes));
  file_.Write(headerPayload);
  block_.reserve(BlockBytes(layout));
}

TexelFileWriter::~TexelFileWriter() = default;

void TexelFileWriter::Append(std::span<const std::byte> records) {
  if (records.size() % layout_.texelBytes != 0) throw InternalError("TexelFileWriter: partial record");
  const std::uint64_t count = records.size() / layout_.texelBytes;
  if (written_ + count > layout_.texelCount) {
    throw InternalError(fmt::format("TexelFileWriter: {} records appended, the header declares {}", written_ + count,
                                    layout_.texelCount));
  }
  const std::uint64_t blockBytes = BlockBytes(layout_);
  std::size_t offset = 0;
  while (offset < records.size()) {
    const std::size_t take = std::min<std::size_t>(records.size() - offset, blockBytes - block_.size());
    block_.insert(block_.end(), records.begin() + static_cast<std::ptrdiff_t>(offset),
                  records.begin() + static_cast<std::ptrdiff_t>(offset + take));
    offset += take;
    if (block_.size() == blockBytes) FlushBlock();
  }
  written_ += count;
}

void TexelFileWriter::FlushBlock() {
  if (block_.empty()) return;
  file_.Write(block_);
  std::byte crc[4];
  PutU32(crc, io::Crc32(block_));
  file_.Write(std::span<const std::byte>(crc, 4));
  block_.clear();
}

void TexelFileWriter::Commit() {
  if (written_ != layout_.texelCount) {
    throw InternalError(
        fmt::format("TexelFileWriter: {} of {} records written at commit", written_, layout_.texelCount));
  }
  FlushBlock();
  file_.Commit();
}

// ---------------------------------------------------------------------------------------------

TexelFileReader::TexelFileReader(const std::string& path, Kind kind, std::uint32_t supportedVersion,
                                 const HeaderParser& parseHeader)
    : path_(path), file_(std::make_unique<CheckedFile>(path, Magic(kind), KindName(kind), 1, supportedVersion)) {
  version_ = file_->Version();
  fileSize_ = file_->FileSize();
  const std::vector<std::byte>& payload = file_->Header();
  layout_ = parseHeader(payload);
  if (layout_.texelBytes == 0 || layout_.texelsPerBlock == 0) {
    throw DataError(path, "layout", "texel size and block size must be positive");
  }
  const std::uint64_t blockBytes = CheckedMul(layout_.texelsPerBlock, layout_.texelBytes, path, "block size");
  if (blockBytes > kMaxBlockBytes) {
    throw DataError(path, "texels per block",
                    fmt::format("blocks of {} bytes exceed the limit of {}", blockBytes, kMaxBlockBytes));
  }
  dataOffset_ = kPreambleBytes + payload.size();
  const std::uint64_t dataBytes = CheckedMul(layout_.texelCount, layout_.texelBytes, path, "data size");
  const std::uint64_t expected = CheckedAdd(CheckedAdd(dataOffset_, dataBytes, path, "file size"),
                                            CheckedMul(layout_.BlockCount(), 4, path, "file size"), path, "file size");
  if (expected != fileSize_) {
    throw DataError(
        path, "file size",
        fmt::format("file is {} bytes, its header implies {} ({} texels of {} bytes){}", fileSize_, expected,
                    layout_.texelCount, layout_.texelBytes, fileSize_ < expected ? ": truncated" : ": trailing bytes"));
  }
}

TexelFileReader::~TexelFileReader() = default;

void TexelFileReader::ReadBlockUnverified(std::uint64_t block, std::vector<std::byte>& raw) {
  if (block >= layout_.BlockCount())
    throw InternalError(fmt::format("TexelFileReader: block {} of {}", block, layout_.BlockCount()));
  const std::uint64_t fullBytes = BlockBytes(layout_);
  const std::uint64_t firstTexel = block * layout_.texelsPerBlock;
  const std::uint64_t texels = std::min<std::uint64_t>(layout_.texelsPerBlock, layout_.texelCount - firstTexel);
  raw.resize(texels * layout_.texelBytes + 4);
  file_->ReadAt(dataOffset_ + block * (fullBytes + 4), raw, fmt::format("block {}", block));
}

void TexelFileReader::VerifyBlock(std::uint64_t block, std::span<const std::byte> raw) const {
  const std::uint64_t bytes = raw.size() - 4;
  if (io::ChecksumMismatch(io::Crc32(raw.first(bytes)), GetU32(raw.data() + bytes))) {
    throw DataError(path_, fmt::format("block {}", block), "checksum mismatch: the data are corrupt");
  }
}

void TexelFileReader::LoadBlock(std::uint64_t block) {
  if (block == cachedBlock_) return;
  cachedBlock_ = ~std::uint64_t{0};
  ReadBlockUnverified(block, block_);
  VerifyBlock(block, block_);
  cachedBlock_ = block;
}

void TexelFileReader::Read(std::uint64_t first, std::uint64_t count, std::span<std::byte> out) {
  if (first > layout_.texelCount || count > layout_.texelCount - first) {
    throw InternalError(
        fmt::format("TexelFileReader: records [{}, {}) outside [0, {})", first, first + count, layout_.texelCount));
  }
  if (out.size() != count * layout_.texelBytes) throw InternalError("TexelFileReader: output size mismatch");
  std::uint64_t texel = first;
  std::byte* dst = out.data();
  while (texel < first + count) {
    const std::uint64_t block = texel / layout_.texelsPerBlock;
    LoadBlock(block);
    const std::uint64_t inBlock = texel - block * layout_.texelsPerBlock;
    const std::uint64_t blockTexels = (block_.size() - 4) / layout_.texelBytes;
    const std::uint64_t take = std::min(blockTexels - inBlock, first + count - texel);
    std::memcpy(dst, block_.data() + inBlock * layout_.texelBytes, take * layout_.texelBytes);
    dst += take * layout_.texelBytes;
    texel += take;
  }
}

void TexelFileReader::VerifyAll() {
  for (std::uint64_t block = 0; block < layout_.BlockCount(); ++block) LoadBlock(block);
}

}  // namespace btf::format
