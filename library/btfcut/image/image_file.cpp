// OpenImageIO behind btf::image: the only place that talks to it, so errors get one wording.
#include "btfcut/image/image_file.h"

#include "btfcut/errors.h"

#include <OpenImageIO/imageio.h>

#include <unistd.h>
#include <filesystem>
#include <limits>
#include <vector>

namespace btf::image {
namespace {

OIIO::TypeDesc ToOiio(PixelType type) {
  switch (type) {
    case PixelType::kU8:
      return OIIO::TypeDesc::UINT8;
    case PixelType::kU16:
      return OIIO::TypeDesc::UINT16;
    case PixelType::kF16:
      return OIIO::TypeDesc::HALF;
    case PixelType::kF32:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UNKNOWN;
}

PixelType FromOiio(const OIIO::TypeDesc& type) {
  if (type == OIIO::TypeDesc::UINT8) return PixelType::kU8;
  if (type == OIIO::TypeDesc::UINT16) return PixelType::kU16;
  if (type == OIIO::TypeDesc::HALF) return PixelType::kF16;
  return PixelType::kF32;
}

std::unique_ptr<OIIO::ImageInput> Open(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw IoError(path, "no such image file");
    throw DataError(path, "", "cannot read image: " + OIIO::geterror());
  }
  return input;
}

ImageSpec SpecOf(const OIIO::ImageInput& input) {
  const OIIO::ImageSpec& s = input.spec();
  return ImageSpec{s.width, s.height, s.nchannels, FromOiio(s.format), input.format_name(), s.channelnames};
}

}  // namespace

std::size_t BytesPerValue(PixelType type) {
  switch (type) {
    case PixelType::kU8:
      return 1;
    case PixelType::kU16:
      return 2;
    case PixelType::kF16:
      return 2;
    case PixelType::kF32:
      return 4;
  }
  return 0;
}

ImageSpec ReadSpec(const std::string& path) {
  auto input = Open(path);
  ImageSpec spec = SpecOf(*input);
  input->close();
  return spec;
}

namespace {

// Decodes the whole image into `out` as `wanted`. Why not read_image(wanted) alone: OpenImageIO
// 2.4 reads any type other than "native" through a temporary of 64 MB worth of scanlines per call
// (ImageInput::read_scanlines), a 64 MB allocation per image even for a 4 x 4 JPEG, which the
// sanitizers' allocator poisons page by page (a 6,561-image tempBTF took 60 s to decode under
// ASan). So: native pixels straight into `out` when they are already the wanted type, else into a
// buffer of the image's own size and converted by the same routine read_scanlines would use.
bool ReadInto(OIIO::ImageInput& input, OIIO::TypeDesc wanted, std::span<std::byte> out) {
  const OIIO::ImageSpec& spec = input.spec();
  const std::uint64_t values = spec.image_pixels() * static_cast<std::uint64_t>(spec.nchannels);
  if (!spec.channelformats.empty() || values > std::numeric_limits<int>::max()) {
    return input.read_image(0, 0, 0, spec.nchannels, wanted, out.data());
  }
  if (spec.format == wanted) return input.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, out.data());
  std::vector<std::byte> native(spec.image_bytes(true));
  if (!input.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, native.data())) return false;
  return OIIO::convert_pixel_values(spec.format, native.data(), wanted, out.data(), static_cast<int>(values));
}

// The body of ReadPixels and ReadPixelsStrict; returns the file's spec.
ImageSpec ReadChecked(const std::string& path, const ImageSpec& expected, PixelType type, std::span<std::byte> out,
                      bool strict) {
  auto input = Open(path);
  const ImageSpec spec = SpecOf(*input);
  if (spec.width != expected.width || spec.height != expected.height) {
    throw DataError(path, "size",
                    fmt::format("image is {}x{}, expected {}x{} like the other images", spec.width, spec.height,
                                expected.width, expected.height));
  }
  if (spec.channels != expected.channels) {
    throw DataError(path, "channels",
                    fmt::format("image has {} channels, expected {}", spec.channels, expected.channels));
  }
  const std::size_t needed = static_cast<std::size_t>(spec.width) * spec.height * spec.channels * BytesPerValue(type);
  if (out.size() != needed) throw InternalError("ReadPixels: output span has the wrong size");
  if (!ReadInto(*input, ToOiio(type), out)) throw DataError(path, "", "cannot decode image: " + input->geterror());
  if (strict && input->has_error()) {
    throw DataError(path, "", "damaged image: " + input->geterror());
  }
  input->close();
  return spec;
}

}  // namespace

void ReadPixels(const std::string& path, const ImageSpec& expected, PixelType type, std::span<std::byte> out) {
  ReadChecked(path, expected, type, out, false);
}

ImageSpec ReadPixelsStrict(const std::string& path, const ImageSpec& expected, PixelType type,
                           std::span<std::byte> out) {
  return ReadChecked(path, expected, type, out, true);
}

FloatImage ReadFloat(const std::string& path) {
  FloatImage image;
  image.spec = ReadSpec(path);
  image.pixels.resize(static_cast<std::size_t>(image.spec.width) * image.spec.height * image.spec.channels);
  ReadPixels(path, image.spec, PixelType::kF32, std::as_writable_bytes(std::span(image.pixels)));
  return image;
}

void Write(const std::string& path, int width, int height, int channels, PixelType type,
           std::span<const std::byte> pixels, const WriteOptions& options) {
  const std::size_t needed = static_cast<std::size_t>(width) * height * channels * BytesPerValue(type);
  if (pixels.size() != needed) throw InternalError("image::Write: pixel span has the wrong size");
  // The temporary keeps the real extension last, because OpenImageIO picks the format from it.
  const std::filesystem::path target(path);
  const std::filesystem::path temp =
      target.parent_path() / fmt::format(".{}.tmp{}{}", target.stem().string(), getpid(), target.extension().string());
  // By file name: OpenImageIO takes a bare ".jpg" for a hidden file without extension.
  auto output = OIIO::ImageOutput::create(target.filename().string());
  if (!output) throw IoError(path, "no image writer for this extension: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, ToOiio(type));
  if (!options.channelNames.empty()) {
    if (options.channelNames.size() != static_cast<std::size_t>(channels)) {
      throw InternalError("image::Write: channel name count differs from the channel count");
    }
    spec.channelnames = options.channelNames;
    spec.alpha_channel = -1;
  }
  spec.attribute("CompressionQuality", options.jpegQuality);
  if (!output->open(temp.string(), spec)) throw IoError(path, "cannot write image: " + output->geterror());
  if (!output->write_image(ToOiio(type), pixels.data()) || !output->close()) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw IoError(path, "cannot write image: " + output->geterror());
  }
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) throw IoError(path, "cannot rename the finished image into place: " + ec.message());
}

}  // namespace btf::image
