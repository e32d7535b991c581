// What every fuzz harness shares: our readers open paths, so each input is written to a scratch
// file first (in /dev/shm where there is one: an input per execution must not cost a disk write).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace btf::fuzz {

// A folder of this process's own, removed at exit; `name` inside it holds the input.
inline std::string ScratchFolder() {
  static const std::string folder = [] {
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    const std::filesystem::path dir = base / ("btfcut-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    static const std::string kept = dir.string();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(kept, ec);
    });
    return dir.string();
  }();
  return folder;
}

inline std::string WriteInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchFolder() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// A property that must hold for every input (not a rejected one): a crash libFuzzer reports.
#define BTF_FUZZ_ASSERT(condition)                                                                 \
  do {                                                                                             \
    if (!(condition)) {                                                                            \
      std::fprintf(stderr, "fuzz assertion failed: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                                \
    }                                                                                              \
  } while (0)

}  // namespace btf::fuzz
