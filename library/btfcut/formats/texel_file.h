// The container shared by tempBTF and onionBTF: a checksummed header, then a fixed number of
// equally sized texel records in checksummed blocks. Streamed both ways; see docs/formats.md.
#pragma once

#include "btfcut/io/atomic_file.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace btf::format {

class CheckedFile;

// The 8-byte magic of each of our formats (the first 8 bytes of the file).
enum class Kind : std::uint8_t { kTempBtf, kOnionBtf, kCodeBtf, kStateBtf, kPcaBtf };
const char* Magic(Kind kind);     // "BTFCUTTB", "BTFCUTOB", "BTFCUTCB", "BTFCUTSB", "BTFCUTPB"
const char* KindName(Kind kind);  // "tempBTF", ...
inline constexpr Kind kAllKinds[] = {Kind::kTempBtf, Kind::kOnionBtf, Kind::kCodeBtf, Kind::kStateBtf, Kind::kPcaBtf};
// Identifies a file by its magic; throws DataError if it is none of ours.
Kind DetectKind(const std::string& path);
// The format version a file of ours states (the u32 after the magic, in every format and version);
// DataError when the file is shorter than that.
std::uint32_t FileVersion(const std::string& path);

struct TexelLayout {
  std::uint64_t texelCount = 0;      // records in the file
  std::uint64_t texelBytes = 0;      // bytes per record
  std::uint32_t texelsPerBlock = 0;  // records per checksummed block (the last one may be shorter)
  std::uint64_t BlockCount() const { return (texelCount + texelsPerBlock - 1) / texelsPerBlock; }
};

// Writes header + records sequentially into a temporary file; Commit() renames it into place.
// Destroying an uncommitted writer removes the temporary, so no half file ever looks whole.
class TexelFileWriter {
 public:
  TexelFileWriter(const std::string& path, Kind kind, std::uint32_t version, std::span<const std::byte> headerPayload,
                  const TexelLayout& layout);
  ~TexelFileWriter();
  TexelFileWriter(const TexelFileWriter&) = delete;
  TexelFileWriter& operator=(const TexelFileWriter&) = delete;

  // Appends `records.size() / texelBytes` whole records.
  void Append(std::span<const std::byte> records);
  std::uint64_t Written() const { return written_; }
  // Requires every record written; flushes, fsyncs and renames.
  void Commit();

 private:
  void FlushBlock();
  io::AtomicFile file_;
  TexelLayout layout_;
  std::vector<std::byte> block_;
  std::uint64_t written_ = 0;
};

// Opens and validates a container: magic, version, header checksum, and that the file size is
// exactly what the layout implies — before anything is allocated from header values.
class TexelFileReader {
 public:
  // `parseHeader` receives the checksum-verified payload and returns the layout it describes.
  using HeaderParser = std::function<TexelLayout(std::span<const std::byte> payload)>;
  TexelFileReader(const std::string& path, Kind kind, std::uint32_t supportedVersion, const HeaderParser& parseHeader);
  ~TexelFileReader();
  TexelFileReader(const TexelFileReader&) = delete;
  TexelFileReader& operator=(const TexelFileReader&) = delete;

  const TexelLayout& Layout() const { return layout_; }
  const std::string& Path() const { return path_; }
  std::uint32_t Version() const { return version_; }
  std::uint64_t FileSize() const { return fileSize_; }

  // Reads records [first, first + count) into `out` (count * texelBytes bytes), verifying the
  // checksum of every block touched. Throws DataError naming the block on a mismatch.
  void Read(std::uint64_t first, std::uint64_t count, std::span<std::byte> out);
  // Reads and verifies every block (btfinfo --verify).
  void VerifyAll();
  // Read in two steps, for readers on several threads: the bytes of block `block` (its records
  // and checksum; one caller at a time), then their check (any thread; DataError as Read).
  void ReadBlockUnverified(std::uint64_t block, std::vector<std::byte>& raw);
  void VerifyBlock(std::uint64_t block, std::span<const std::byte> raw) const;

 private:
  void LoadBlock(std::uint64_t block);
  std::string path_;
  std::unique_ptr<CheckedFile> file_;
  std::uint32_t version_ = 0;
  std::uint64_t fileSize_ = 0;
  std::uint64_t dataOffset_ = 0;
  TexelLayout layout_;
  std::vector<std::byte> block_;  // the last block read, verified
  std::uint64_t cachedBlock_ = ~std::uint64_t{0};
};

// Bytes of the fixed preamble before the header payload.
inline constexpr std::size_t kPreambleBytes = 24;
// Upper bound on header payloads, checked before allocation.
inline constexpr std::uint32_t kMaxHeaderBytes = 64u << 20;

}  // namespace btf::format
