// FileCursor: bounds-checked sequential reads with the field named in every error.
#include "btfcut/io/file_cursor.h"

#include <cerrno>

namespace btf::io {

FileCursor::FileCursor(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) ThrowErrno(path, "cannot open");
  if (std::fseek(file_, 0, SEEK_END) != 0) ThrowErrno(path, "cannot seek");
  const long end = std::ftell(file_);
  if (end < 0) ThrowErrno(path, "cannot tell the size");
  size_ = static_cast<std::uint64_t>(end);
  std::rewind(file_);
}

FileCursor::~FileCursor() {
  if (file_) std::fclose(file_);
}

void FileCursor::Need(std::uint64_t count, const char* field) const {
  if (count > Remaining()) {
    throw DataError(path_, field,
                    fmt::format("needs {} bytes at offset {}, but the file ends after {} more (truncated?)", count,
                                offset_, Remaining()));
  }
}

void FileCursor::ReadBytes(std::span<std::byte> out, const char* field) {
  Need(out.size(), field);
  if (!out.empty() && std::fread(out.data(), 1, out.size(), file_) != out.size()) ThrowErrno(path_, "cannot read");
  offset_ += out.size();
}

std::uint32_t FileCursor::GetU32InRange(const char* field, std::uint32_t lo, std::uint32_t hi) {
  const auto value = Get<std::uint32_t>(field);
  if (value < lo || value > hi) throw DataError(path_, field, fmt::format("is {}, expected {}..{}", value, lo, hi));
  return value;
}

std::string FileCursor::GetText(std::uint64_t length, const char* field) {
  Need(length, field);
  std::string text(length, '\0');
  ReadBytes(std::as_writable_bytes(std::span(text.data(), text.size())), field);
  text.resize(std::strlen(text.c_str()));
  return text;
}

void FileCursor::Skip(std::uint64_t count, const char* field) {
  Need(count, field);
  SeekTo(offset_ + count);
}

void FileCursor::SeekTo(std::uint64_t offset) {
  if (offset > size_)
    throw DataError(path_, "", fmt::format("offset {} lies beyond the end ({} bytes)", offset, size_));
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) ThrowErrno(path_, "cannot seek");
  offset_ = offset;
}

}  // namespace btf::io
