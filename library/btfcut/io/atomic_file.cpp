// Temporary-then-rename output. The temporary lives beside the target (same file system, so the
// rename is atomic) and carries the pid, so concurrent writers never share one.
#include "btfcut/io/atomic_file.h"

#include "btfcut/errors.h"

#include <filesystem>
#include <unistd.h>

namespace btf::io {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  if (target.filename().empty()) throw IoError(path_, "output path names a folder, expected a file");
  std::error_code ec;
  if (target.has_parent_path()) {
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) throw IoError(path_, "cannot create the output folder: " + ec.message());
  }
  tempPath_ = (target.parent_path() / fmt::format(".{}.tmp.{}", target.filename().string(), getpid())).string();
  file_ = std::fopen(tempPath_.c_str(), "wb");
  if (!file_) ThrowErrno(tempPath_, "cannot create the temporary output file");
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) std::remove(tempPath_.c_str());
}

void AtomicFile::Write(const void* data, std::size_t size) {
  if (!file_) throw InternalError("AtomicFile written after Commit");
  if (size && std::fwrite(data, 1, size, file_) != size) ThrowErrno(path_, "cannot write");
  position_ += size;
}

void AtomicFile::Write(std::span<const std::byte> bytes) { Write(bytes.data(), bytes.size()); }

void AtomicFile::WriteAt(std::uint64_t offset, std::span<const std::byte> bytes) {
  if (!file_) throw InternalError("AtomicFile written after Commit");
  if (offset + bytes.size() > position_) throw InternalError("AtomicFile::WriteAt beyond the end");
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() ||
      std::fseek(file_, 0, SEEK_END) != 0) {
    ThrowErrno(path_, "cannot write");
  }
}

void AtomicFile::Commit() {
  if (!file_) throw InternalError("AtomicFile committed twice");
  if (std::fflush(file_) != 0 || fsync(fileno(file_)) != 0) ThrowErrno(path_, "cannot flush");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    ThrowErrno(path_, "cannot close");
  }
  file_ = nullptr;
  if (std::rename(tempPath_.c_str(), path_.c_str()) != 0) ThrowErrno(path_, "cannot rename the finished file into place");
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  AtomicFile file(path);
  file.Write(content.data(), content.size());
  file.Commit();
}

}  // namespace btf::io
