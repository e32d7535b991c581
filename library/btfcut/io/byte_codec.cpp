// Bounds-checked reading of header fields; every failure names the field.
#include "btfcut/io/byte_codec.h"

namespace btf::io {

void ByteWriter::PutString(std::string_view text) {
  Put(static_cast<std::uint32_t>(text.size()));
  PutBytes(std::as_bytes(std::span(text.data(), text.size())));
}

void ByteReader::Need(std::size_t count, const char* field) const {
  if (bytes_.size() - offset_ < count) {
    throw DataError(file_, field,
                    fmt::format("header ends early: {} bytes needed at offset {}, {} left", count, offset_,
                                bytes_.size() - offset_));
  }
}

std::uint32_t ByteReader::GetU32InRange(const char* field, std::uint32_t lo, std::uint32_t hi) {
  const auto value = Get<std::uint32_t>(field);
  if (value < lo || value > hi) {
    throw DataError(file_, field, fmt::format("value {} is outside [{}, {}]", value, lo, hi));
  }
  return value;
}

std::string ByteReader::GetString(const char* field, std::uint32_t maxLength) {
  const auto length = Get<std::uint32_t>(field);
  if (length > maxLength) {
    throw DataError(file_, field, fmt::format("string length {} exceeds the limit {}", length, maxLength));
  }
  Need(length, field);
  std::string text(reinterpret_cast<const char*>(bytes_.data() + offset_), length);
  offset_ += length;
  return text;
}

void ByteReader::ExpectEnd() {
  if (Remaining() != 0) {
    throw DataError(file_, "header", fmt::format("{} unexpected bytes after the last field", Remaining()));
  }
}

}  // namespace btf::io
