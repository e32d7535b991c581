// Reads VmHWM / VmRSS from /proc/self/status.
#include "btfcut/util/memory.h"

#include <cstdio>
#include <cstring>

namespace btf::util {
namespace {

std::uint64_t StatusKilobytes(const char* key) {
  std::FILE* file = std::fopen("/proc/self/status", "r");
  if (!file) return 0;
  char line[256];
  std::uint64_t kb = 0;
  const std::size_t keyLength = std::strlen(key);
  while (std::fgets(line, sizeof line, file)) {
    if (std::strncmp(line, key, keyLength) == 0) {
      unsigned long long value = 0;
      if (std::sscanf(line + keyLength, " %llu", &value) == 1) kb = value;
      break;
    }
  }
  std::fclose(file);
  return kb * 1024;
}

}  // namespace

std::uint64_t PeakRssBytes() { return StatusKilobytes("VmHWM:"); }
std::uint64_t CurrentRssBytes() { return StatusKilobytes("VmRSS:"); }

}  // namespace btf::util
