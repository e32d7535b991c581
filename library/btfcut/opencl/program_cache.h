// Builds OpenCL programs from data/OpenCL sources (or generated text) and caches them in memory.
// Key: a hash of the full source, build options, platform, device and driver, so no stale binary is
// reused.
#pragma once

#include <CL/opencl.hpp>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>

#include "btfcut/opencl/device_selection.h"

namespace btf::opencl {

// Development switch: when set, the full text of every program built is written to
// $BTFCUT_OPENCL_DUMP_DIR/<name>-<key>.cl (generated sources can then be read and compiled
// offline).
inline constexpr const char* kDumpDirVariable = "BTFCUT_OPENCL_DUMP_DIR";

// Options every build gets unless the caller sets its own -cl-std: we write OpenCL C 1.2.
inline constexpr std::string_view kDefaultLanguageOption = "-cl-std=CL1.2";

// 64-bit FNV-1a over length-prefixed fields (so "ab"+"c" and "a"+"bc" differ).
std::uint64_t ProgramKey(std::string_view source, std::string_view options, const DeviceInfo& device);

// Thread-safe. One cache per cl::Context (Context::Programs()); programs cannot cross contexts.
class ProgramCache {
 public:
  ProgramCache(cl::Context context, cl::Device device, DeviceInfo info);

  // Program from data/OpenCL/`sourceName` (LoadSource: includes inlined), with `prelude` (typically
  // #defines specialising the kernel) placed before it. A build failure throws OpenCLError whose
  // message has the program's name and the full build log.
  cl::Program Build(std::string_view sourceName, std::string_view prelude = {}, std::string_view options = {});
  // Program from complete source text (generated code, tests); `programName` is for logs and
  // errors.
  cl::Program BuildSource(std::string_view programName, std::string_view source, std::string_view options = {});

  std::size_t Size() const;
  // Compilations done so far (cache misses), to check that a cache hit did not rebuild.
  std::size_t BuildCount() const;
  void Clear();

 private:
  struct Entry {
    std::string source;
    std::string options;
    cl::Program program;
  };

  cl::Program Compile(std::string_view programName, const std::string& source, const std::string& options,
                      std::uint64_t key);

  cl::Context context_;
  cl::Device device_;
  DeviceInfo info_;
  mutable std::mutex mutex_;
  std::unordered_map<std::uint64_t, Entry> programs_;
  std::size_t buildCount_ = 0;
};

}  // namespace btf::opencl
