// Files of data/ compiled into the binaries by cmake/BtfcutEmbed.cmake (OpenCL sources).
// Each embedded set is a sorted table of paths relative to its directory.
#pragma once

#include <span>
#include <string_view>

namespace btf::embedded {

struct File {
  std::string_view path;  // relative to the embedded directory, '/' separated
  std::string_view bytes;
};

// data/OpenCL/**/*.cl and *.h
std::span<const File> OpenclSources();

}  // namespace btf::embedded
