// Writing an image through libbtfcut_images.so, a module loaded on first use. OpenImageIO (and
// what Debian links into it: GDAL, HDF5, DCMTK, ...) costs a quarter of a second of relocations
// at every start of a program that links it; a tool that writes images only sometimes (the
// Compressor's comparison images) loads it only then. The module lies at <exe dir>/../lib/btfcut
// in the build tree and in an installed prefix alike (cmake/BtfcutInstallLayout.cmake).
#pragma once

#include <cstddef>
#include <span>
#include <string>

// The module's one entry point (C linkage, so no C++ exception or type crosses the boundary):
// writes width x height x channels values of `pixelType` (btf::image::PixelType's value) to
// `path` (format by extension, atomically); returns 0, or 1 with the error's message in `error`.
extern "C" {
using BtfcutWriteImageFunction = int (*)(const char* path, int width, int height, int channels, int pixelType,
                                         const void* pixels, std::size_t bytes, char* error, std::size_t errorBytes);
}

namespace btf::io {

inline constexpr const char* kImageModuleFile = "libbtfcut_images.so";
inline constexpr const char* kImageModuleSymbol = "btfcut_write_image";

// image::Write's contract through the module. Throws IoError naming the paths tried when the
// module cannot be loaded, Error with image::Write's message (naming `path`) when the write fails.
void WriteImageThroughModule(const std::string& path, int width, int height, int channels, int pixelType,
                             std::span<const std::byte> pixels);

}  // namespace btf::io
