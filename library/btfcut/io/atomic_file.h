// An output file that appears under its final name only when complete: written as a temporary
// beside the target, fsynced and renamed by Commit(); removed if destroyed uncommitted. A process
// killed mid-write (kill -9, OOM, power) leaves its temporary behind under a hidden name that never
// looks like the output (".NAME.tmp.HOST.PID"); the next writer of the same output on the same host
// removes the temporaries of processes that no longer exist.
#pragma once

#include <cstddef>
#include <cstdio>
#include <span>
#include <string>

namespace btf::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // creates missing parent folders
  ~AtomicFile();                          // removes the temporary unless committed; never throws
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::span<const std::byte> bytes);
  void Write(const void* data, std::size_t size);
  // Overwrites already written bytes at `offset` (e.g. a size known only at the end).
  void WriteAt(std::uint64_t offset, std::span<const std::byte> bytes);
  std::uint64_t Position() const { return position_; }
  void Commit();

  const std::string& Path() const { return path_; }
  const std::string& TempPath() const { return tempPath_; }

 private:
  std::string path_;
  std::string tempPath_;
  std::FILE* file_ = nullptr;
  std::uint64_t position_ = 0;
  bool committed_ = false;
};

// Fails now, with the error a write would give, if `path` cannot be created (folder read-only or
// missing and not creatable, path names a folder): tools call it before long work, so a bad
// output path costs seconds, not the run.
void CheckOutputCreatable(const std::string& path);

// Writes a whole small file atomically (reports, CSV dumps).
void WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace btf::io
