// Image output of the synthesizer. TODO(image_file.h owner): btf::image::Write asks OpenImageIO for
// a writer by ".jpg" (with the dot), which it rejects for every format, and cannot name EXR channels;
// once Write takes the file name and WriteOptions has channel names, call it instead of this file.
#include "synth/image_output.h"

#include "btfcut/errors.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <unistd.h>

namespace btf::synth {
namespace {

OIIO::TypeDesc ToOiio(image::PixelType type) {
  switch (type) {
    case image::PixelType::kU8: return OIIO::TypeDesc::UINT8;
    case image::PixelType::kU16: return OIIO::TypeDesc::UINT16;
    case image::PixelType::kF16: return OIIO::TypeDesc::HALF;
    case image::PixelType::kF32: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UNKNOWN;
}

}  // namespace

void WriteImageFile(const std::string& path, int width, int height, int channels, image::PixelType type,
                    std::span<const std::byte> pixels, const std::vector<std::string>& channelNames,
                    int jpegQuality) {
  BTF_CHECK_EQ(pixels.size(), static_cast<std::size_t>(width) * height * channels * image::BytesPerValue(type));
  const std::filesystem::path target(path);
  // Hidden, process-unique temporary in the same folder (rename must not cross file systems); it
  // keeps the real extension, although the writer is chosen from the target's name.
  const std::filesystem::path temp = target.parent_path() / fmt::format(".{}.tmp{}{}", target.stem().string(),
                                                                         getpid(), target.extension().string());
  auto output = OIIO::ImageOutput::create(target.filename().string());
  if (!output) throw IoError(path, "no image writer for this extension: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, ToOiio(type));
  if (!channelNames.empty()) {
    BTF_CHECK_EQ(channelNames.size(), static_cast<std::size_t>(channels));
    spec.channelnames = channelNames;
    spec.alpha_channel = -1;  // a fourth band is a band, not alpha
  }
  spec.attribute("CompressionQuality", jpegQuality);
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

}  // namespace btf::synth
