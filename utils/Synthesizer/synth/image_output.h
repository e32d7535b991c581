// Internal: the synthesizer's image files (JPEG, PNG, EXR with named channels, Radiance HDR),
// written to a temporary file and renamed, so no half image is ever left behind.
#pragma once

#include "btfcut/image/image_file.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace btf::synth {

// Format from the extension of `path`. `channelNames` empty: OpenImageIO's defaults (R, G, B).
void WriteImageFile(const std::string& path, int width, int height, int channels, image::PixelType type,
                    std::span<const std::byte> pixels, const std::vector<std::string>& channelNames,
                    int jpegQuality);

}  // namespace btf::synth
