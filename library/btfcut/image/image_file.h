// Reading and writing single images (JPEG, PNG, OpenEXR, Radiance HDR, ...) through OpenImageIO.
// Errors name the file; pixels are interleaved, row-major, top row first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::image {

enum class PixelType { kU8, kU16, kF16, kF32 };

struct ImageSpec {
  int width = 0;
  int height = 0;
  int channels = 0;
  PixelType storedType = PixelType::kU8;  // what the file holds
  std::string format;                     // OpenImageIO's format name: "jpeg", "png", "openexr", "hdr"
  std::vector<std::string> channelNames;  // as the file names them (EXR: "R", "G", "B" or "450nm", ...)
};

// Reads only the header.
ImageSpec ReadSpec(const std::string& path);

// Reads all pixels converted to `type` into `out` (exactly width*height*channels elements of that
// type). Throws DataError if the file's size or channel count differs from `expected`.
void ReadPixels(const std::string& path, const ImageSpec& expected, PixelType type, std::span<std::byte> out);

// Like ReadPixels, but also returns the file's spec (callers check the stored type without opening
// the file twice) and treats decoder warnings as errors: a truncated JPEG otherwise decodes to
// grey with only a warning. For data sets, where a damaged file must not pass silently.
ImageSpec ReadPixelsStrict(const std::string& path, const ImageSpec& expected, PixelType type,
                           std::span<std::byte> out);

// Convenience: whole image as linear-as-stored floats (no transfer function is undone).
struct FloatImage {
  ImageSpec spec;
  std::vector<float> pixels;
};
FloatImage ReadFloat(const std::string& path);

struct WriteOptions {
  int jpegQuality = 95;                   // 1..100, JPEG only
  std::vector<std::string> channelNames;  // empty: OpenImageIO's defaults (R, G, B, A); else one per channel,
                                          // and no channel is treated as alpha (a 4th band is a band)
};

// Writes `pixels` (type `type`, width*height*channels elements) to `path`; the format follows the
// extension. Written to a temporary file first and renamed, so no half image is ever left behind.
void Write(const std::string& path, int width, int height, int channels, PixelType type,
           std::span<const std::byte> pixels, const WriteOptions& options = {});

std::size_t BytesPerValue(PixelType type);

}  // namespace btf::image
