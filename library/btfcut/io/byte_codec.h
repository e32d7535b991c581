// Little-endian serialization of header fields. The reader checks every read against the bytes
// left and names the field that ran out, so a corrupt header is a DataError, never a crash.
#pragma once

#include "btfcut/errors.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace btf::io {

static_assert(std::endian::native == std::endian::little, "btfcut's formats assume a little-endian host");

class ByteWriter {
 public:
  template <typename T>
  requires std::is_arithmetic_v<T>
  void Put(T value) {
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void PutString(std::string_view text);
  void PutBytes(std::span<const std::byte> data) { bytes_.insert(bytes_.end(), data.begin(), data.end()); }
  const std::vector<std::byte>& Bytes() const { return bytes_; }

 private:
  std::vector<std::byte> bytes_;
};

class ByteReader {
 public:
  ByteReader(std::span<const std::byte> bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

  template <typename T>
  requires std::is_arithmetic_v<T> T Get(const char* field) {
    Need(sizeof(T), field);
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    if constexpr (std::is_floating_point_v<T>) {
      if (!(value == value) || value - value != 0) throw DataError(file_, field, "is not a finite number");
    }
    return value;
  }
  // Reads a u32 and checks lo <= value <= hi.
  std::uint32_t GetU32InRange(const char* field, std::uint32_t lo, std::uint32_t hi);
  std::string GetString(const char* field, std::uint32_t maxLength = 4096);
  std::size_t Remaining() const { return bytes_.size() - offset_; }
  // Throws unless every byte was consumed (a header longer than its fields is corrupt too).
  void ExpectEnd();
  const std::string& File() const { return file_; }

 private:
  void Need(std::size_t count, const char* field) const;
  std::span<const std::byte> bytes_;
  std::size_t offset_ = 0;
  std::string file_;
};

}  // namespace btf::io
