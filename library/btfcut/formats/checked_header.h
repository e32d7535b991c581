// The opening every btfcut file shares (tempBTF, onionBTF, codeBTF, pcaBTF): a 24-byte preamble
// (8-byte magic, version, header size, header CRC-32, reserved 0), then the checksummed header.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/io/byte_codec.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace btf::format {

// Writes the preamble of `header` (magic: 8 bytes) and the header itself.
void WriteCheckedHeader(io::AtomicFile& file, const char* magic, std::uint32_t version,
                        std::span<const std::byte> header);

// Opens `path` and reads its preamble and header, checking (DataError naming the file and the
// field) the magic, a version in [minVersion, maxVersion], the header size against the file size
// before allocating, the reserved word and the header checksum. `kind` names the format.
class CheckedFile {
 public:
  CheckedFile(const std::string& path, const char* magic, const char* kind, std::uint32_t minVersion,
              std::uint32_t maxVersion);
  ~CheckedFile();
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  std::uint32_t Version() const { return version_; }
  std::uint64_t FileSize() const { return fileSize_; }
  const std::vector<std::byte>& Header() const { return header_; }
  // Reads the next `out.size()` bytes after the header (IoError naming `what` on failure).
  void Read(std::span<std::byte> out, const std::string& what);
  // Reads `out.size()` bytes at byte `offset` of the file.
  void ReadAt(std::uint64_t offset, std::span<std::byte> out, const std::string& what);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint32_t version_ = 0;
  std::uint64_t fileSize_ = 0;
  std::vector<std::byte> header_;
};

// The four value lists of an onion discretization, unchecked (the onionBTF puts its sample
// encoding between its material and these; the other formats write them right after the material).
void PutDiscretization(io::ByteWriter& out, const OnionDiscretization& discretization);
OnionDiscretization GetDiscretization(io::ByteReader& in);

// The material and its onion discretization at the start of a codeBTF or pcaBTF header; the
// reader checks them by the onionBTF's rules (ValidateOnionBtfHeader).
void PutMaterialAndDiscretization(io::ByteWriter& out, const MaterialInfo& material,
                                  const OnionDiscretization& discretization);
void GetMaterialAndDiscretization(io::ByteReader& in, const std::string& path, MaterialInfo& material,
                                  OnionDiscretization& discretization);

}  // namespace btf::format
