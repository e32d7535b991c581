// Reads VmHWM / VmRSS from /proc/self/status and MemTotal from /proc/meminfo.
#include "btfcut/util/memory.h"

#include <cstdio>
#include <cstring>

namespace btf::util {
namespace {

std::uint64_t KilobytesOf(const char* path, const char* key) {
  std::FILE* file = std::fopen(path, "r");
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

std::uint64_t PeakRssBytes() { return KilobytesOf("/proc/self/status", "VmHWM:"); }
std::uint64_t CurrentRssBytes() { return KilobytesOf("/proc/self/status", "VmRSS:"); }
std::uint64_t PhysicalMemoryBytes() { return KilobytesOf("/proc/meminfo", "MemTotal:"); }

}  // namespace btf::util
