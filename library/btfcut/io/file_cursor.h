// Sequential little-endian reads from a large file of another project's format: every read is
// checked against the bytes left and names the field, so a truncated file is a DataError.
#pragma once

#include "btfcut/errors.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>

namespace btf::io {

class FileCursor {
 public:
  explicit FileCursor(const std::string& path);
  ~FileCursor();
  FileCursor(const FileCursor&) = delete;
  FileCursor& operator=(const FileCursor&) = delete;

  // Unlike ByteReader::Get, floats are returned as stored (NaN included): foreign formats hold
  // factor matrices whose values the caller checks with their own context.
  template <typename T>
  requires std::is_arithmetic_v<T> T Get(const char* field) {
    T value;
    ReadBytes(std::as_writable_bytes(std::span(&value, 1)), field);
    return value;
  }
  // Throws unless `lo <= value <= hi`.
  std::uint32_t GetU32InRange(const char* field, std::uint32_t lo, std::uint32_t hi);
  // `length` bytes; stops at the first NUL (fixed-size, zero-padded text fields).
  std::string GetText(std::uint64_t length, const char* field);
  void ReadBytes(std::span<std::byte> out, const char* field);
  // Throws unless `count` more bytes exist (checked before allocating what a header claims).
  void Need(std::uint64_t count, const char* field) const;
  void Skip(std::uint64_t count, const char* field);
  void SeekTo(std::uint64_t offset);

  std::uint64_t Offset() const { return offset_; }
  std::uint64_t Size() const { return size_; }
  std::uint64_t Remaining() const { return size_ - offset_; }
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
};

}  // namespace btf::io
