// Process memory figures for reports and benchmarks (Linux /proc), and the memory budget type.
#pragma once

#include <cstdint>

namespace btf::util {

// Peak resident set size of this process (VmHWM), 0 if unknown.
std::uint64_t PeakRssBytes();
// Current resident set size (VmRSS), 0 if unknown.
std::uint64_t CurrentRssBytes();
// The machine's memory (MemTotal), 0 if unknown.
std::uint64_t PhysicalMemoryBytes();

}  // namespace btf::util
