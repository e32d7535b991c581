// Temporary-then-rename output. The temporary lives beside the target (same file system, so the
// rename is atomic) and carries the pid, so concurrent writers never share one.
#include "btfcut/io/atomic_file.h"

#include "btfcut/errors.h"

#include <signal.h>
#include <unistd.h>
#include <cerrno>
#include <charconv>
#include <filesystem>

namespace btf::io {
namespace {

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "host";
  return name;
}

// Removes ".NAME.tmp.HOST.PID" files beside `target` whose PID is not a live process of this host.
// Temporaries of other hosts (a shared cluster file system) and of live processes are left alone;
// a PID reused by an unrelated process keeps its temporary until that process ends (the safe way).
void RemoveStaleTemporaries(const std::filesystem::path& target, const std::string& host) {
  const std::string prefix = "." + target.filename().string() + ".tmp." + host + ".";
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string_view digits = std::string_view(name).substr(prefix.size());
    pid_t pid = 0;
    const auto [end, parsed] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (parsed != std::errc() || end != digits.data() + digits.size() || pid <= 0) continue;
    if (kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::filesystem::remove(entry.path(), ec);  // best effort: another writer may race us to it
  }
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  if (target.filename().empty()) throw IoError(path_, "output path names a folder, expected a file");
  std::error_code ec;
  if (target.has_parent_path()) {
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) throw IoError(path_, "cannot create the output folder: " + ec.message());
  }
  const std::string host = HostName();
  RemoveStaleTemporaries(target, host);
  tempPath_ =
      (target.parent_path() / fmt::format(".{}.tmp.{}.{}", target.filename().string(), host, getpid())).string();
  file_ = std::fopen(tempPath_.c_str(), "wb");
  if (!file_) ThrowErrno(path_, "cannot create the output's temporary file " + tempPath_);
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
      std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() || std::fseek(file_, 0, SEEK_END) != 0) {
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
  if (std::rename(tempPath_.c_str(), path_.c_str()) != 0)
    ThrowErrno(path_, "cannot rename the finished file into place");
  committed_ = true;
}

void CheckOutputCreatable(const std::string& path) {
  AtomicFile probe(path);  // creates the folder and the temporary, then removes the temporary
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  AtomicFile file(path);
  file.Write(content.data(), content.size());
  file.Commit();
}

}  // namespace btf::io
