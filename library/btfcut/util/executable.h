// Where the running program lies: the tools find their installed data and modules relative to it.
#pragma once

#include <filesystem>

namespace btf::util {

// The folder of this process's executable (/proc/self/exe); empty when there is no /proc.
std::filesystem::path ExecutableDir();

}  // namespace btf::util
