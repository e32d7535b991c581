// Program compilation with build-log reporting, timing, optional source dump, and the in-memory
// cache. Compiling is slow (seconds on PoCL), so each distinct (source, options, device) is built
// once per run.
#include "btfcut/opencl/program_cache.h"

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/opencl/cl_error.h"
#include "btfcut/opencl/source_loader.h"

namespace btf::opencl {
namespace {

class Fnv1a {
 public:
  void Field(std::string_view bytes) {
    const std::uint64_t size = bytes.size();
    for (int i = 0; i < 8; ++i) Byte(static_cast<unsigned char>(size >> (8 * i)));
    for (char c : bytes) Byte(static_cast<unsigned char>(c));
  }
  std::uint64_t Value() const { return hash_; }

 private:
  void Byte(unsigned char byte) {
    hash_ ^= byte;
    hash_ *= 0x100000001b3ULL;
  }
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::string WithDefaultOptions(std::string_view options) {
  std::string full(options);
  if (full.find("-cl-std=") == std::string::npos) {
    full = full.empty() ? std::string(kDefaultLanguageOption) : std::string(kDefaultLanguageOption) + " " + full;
  }
  return full;
}

// File-name-safe version of a program name ("geometry/x.cl" -> "geometry_x.cl").
std::string SafeFileName(std::string_view name) {
  std::string safe;
  for (char c : name) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return safe;
}

void Dump(std::string_view programName, const std::string& source, std::uint64_t key) {
  const char* dir = std::getenv(kDumpDirVariable);
  if (dir == nullptr || *dir == '\0') return;
  const std::filesystem::path path =
      std::filesystem::path(dir) / fmt::format("{}-{:016x}.cl", SafeFileName(programName), key);
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  std::ofstream out(path, std::ios::binary);
  out << source;
  if (!out) {
    log::Warn("could not write OpenCL source dump {}", path.string());
  } else {
    log::Debug("dumped OpenCL program '{}' to {}", programName, path.string());
  }
}

}  // namespace

std::uint64_t ProgramKey(std::string_view source, std::string_view options, const DeviceInfo& device) {
  Fnv1a hash;
  hash.Field(source);
  hash.Field(options);
  hash.Field(device.platformName);
  hash.Field(device.platformVersion);
  hash.Field(device.deviceName);
  hash.Field(device.driverVersion);
  return hash.Value();
}

ProgramCache::ProgramCache(cl::Context context, cl::Device device, DeviceInfo info)
    : context_(std::move(context)), device_(std::move(device)), info_(std::move(info)) {}

cl::Program ProgramCache::Build(std::string_view sourceName, std::string_view prelude, std::string_view options) {
  std::string source;
  if (!prelude.empty()) {
    source = "#line 1 \"<prelude>\"\n";
    source += prelude;
    if (source.back() != '\n') source += '\n';
  }
  source += LoadSource(sourceName);  // starts with its own #line 1
  return BuildSource(sourceName, source, options);
}

cl::Program ProgramCache::BuildSource(std::string_view programName, std::string_view source, std::string_view options) {
  const std::string fullOptions = WithDefaultOptions(options);
  const std::uint64_t key = ProgramKey(source, fullOptions, info_);
  // Held during compilation: two threads asking for the same program should not both compile it,
  // and builds are rare enough that serialising them costs nothing.
  std::lock_guard lock(mutex_);
  if (auto found = programs_.find(key); found != programs_.end()) {
    if (found->second.source == source && found->second.options == fullOptions) {
      log::Trace("OpenCL program '{}' from cache ({:016x})", programName, key);
      return found->second.program;
    }
    log::Warn("OpenCL program cache key collision ({:016x}); rebuilding '{}'", key, programName);
    programs_.erase(found);
  }
  std::string sourceText(source);
  cl::Program program = Compile(programName, sourceText, fullOptions, key);
  programs_.emplace(key, Entry{std::move(sourceText), fullOptions, program});
  return program;
}

cl::Program ProgramCache::Compile(std::string_view programName, const std::string& source, const std::string& options,
                                  std::uint64_t key) {
  Dump(programName, source, key);
  ++buildCount_;
  const auto start = std::chrono::steady_clock::now();
  cl::Program program;
  try {
    program = cl::Program(context_, source);
    program.build(std::vector<cl::Device>{device_}, options.c_str());
  } catch (const cl::Error& error) {
    std::string buildLog;
    try {
      if (program()) buildLog = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device_);
    } catch (const cl::Error&) {
      buildLog = "(the driver returned no build log)";
    }
    ThrowOpenCLError(error, fmt::format("OpenCL program '{}' failed to build on '{}' (driver {}) with "
                                        "options '{}'; build log:\n{}",
                                        programName, info_.deviceName, info_.driverVersion, options, buildLog));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log::Debug("built OpenCL program '{}' in {:.3f} s ({} bytes, options '{}')", programName, seconds, source.size(),
             options);
  if (log::Enabled(log::Level::kTrace)) {
    const std::string buildLog = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device_);
    if (!buildLog.empty()) log::Trace("build log of '{}':\n{}", programName, buildLog);
  }
  return program;
}

std::size_t ProgramCache::Size() const {
  std::lock_guard lock(mutex_);
  return programs_.size();
}

std::size_t ProgramCache::BuildCount() const {
  std::lock_guard lock(mutex_);
  return buildCount_;
}

void ProgramCache::Clear() {
  std::lock_guard lock(mutex_);
  programs_.clear();
}

}  // namespace btf::opencl
