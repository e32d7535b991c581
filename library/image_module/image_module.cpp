// libbtfcut_images.so: image::Write behind a C entry point, for tools that load OpenImageIO only
// when they write an image (btfcut/io/image_module.h).
#include "btfcut/io/image_module.h"
#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"

#include <cstdio>
#include <exception>
#include <type_traits>

extern "C" __attribute__((visibility("default"))) int btfcut_write_image(const char* path, int width, int height,
                                                                         int channels, int pixelType,
                                                                         const void* pixels, std::size_t bytes,
                                                                         char* error, std::size_t errorBytes) {
  try {
    btf::image::Write(path, width, height, channels, static_cast<btf::image::PixelType>(pixelType),
                      std::span<const std::byte>(static_cast<const std::byte*>(pixels), bytes));
    return 0;
  } catch (const std::exception& e) {
    std::snprintf(error, errorBytes, "%s", e.what());
    return 1;
  }
}

// The entry point's type must be the one the loader casts it to.
static_assert(std::is_same_v<decltype(&btfcut_write_image), BtfcutWriteImageFunction>);
