// Writing the comparison images through the image module (io/image_module.h: OpenImageIO loaded
// only by runs that write them; atomic, format by extension).
#include "compress/comparison_images.h"

#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"
#include "btfcut/io/image_module.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace btf::compress {

namespace {

// File names keep letters, digits, '-' and '.'; anything else becomes '_'.
std::string SafeName(const std::string& name) {
  std::string safe = name.empty() ? "material" : name;
  for (char& c : safe) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  }
  return safe;
}

}  // namespace

void CheckComparisonTexels(const ComparisonImagesConfig& config, std::uint64_t largestTexelCount) {
  if (!config.Enabled() || config.select != ComparisonImagesConfig::Select::kList) return;
  for (std::uint64_t t : config.texels) {
    if (t >= largestTexelCount) {
      config.where.Fail(
          fmt::format("attribute 'texels' of <ComparisonImages>: texel {} does not exist (the material{} {} texels)", t,
                      largestTexelCount == 1 ? " has" : "s have at most", largestTexelCount));
    }
  }
}

ComparisonImages::ComparisonImages(const ComparisonImagesConfig& config, const format::OnionBtfHeader& header)
    : config_(config) {
  const auto& d = header.discretization;
  height_ = static_cast<std::uint32_t>(d.viewAzimuths.size() * d.viewElevations.size());
  width_ = static_cast<std::uint32_t>(d.alphas.size() * d.betas.size());
  channels_ = header.material.Channels();
  hdr_ = header.material.dynamicRange == DynamicRange::kHdr;
  std::error_code ec;
  std::filesystem::create_directories(config_.directory, ec);
  if (ec) throw IoError(config_.directory, "cannot create the comparison images folder: " + ec.message());
}

void ComparisonImages::Write(const std::string& material, std::uint64_t texel, std::span<const float> original,
                             std::span<const float> compressed) const {
  const std::uint64_t values = std::uint64_t{width_} * height_ * channels_;
  if (original.size() != values || compressed.size() != values)
    throw InternalError("comparison images: texel size mismatch");
  std::vector<float> difference(values);
  for (std::uint64_t i = 0; i < values; ++i) {
    difference[i] = static_cast<float>(std::abs(double(original[i]) - double(compressed[i])) * config_.scale);
  }
  const std::string stem = fmt::format("{}/{}_texel{}_", config_.directory, SafeName(material), texel);
  WriteImage(stem + "original", original);
  WriteImage(stem + "compressed", compressed);
  WriteImage(stem + "difference", difference);
}

void ComparisonImages::WriteImage(const std::string& stem, std::span<const float> values) const {
  const std::uint64_t pixels = std::uint64_t{width_} * height_;
  const std::string extension = hdr_ ? ".exr" : ".png";
  // Three channels: one colour image; otherwise one grey image per channel.
  const std::uint32_t perImage = channels_ == 3 ? 3 : 1;
  for (std::uint32_t first = 0; first < channels_; first += perImage) {
    const std::string path = stem + (perImage == channels_ ? "" : fmt::format("_c{}", first)) + extension;
    if (hdr_) {
      std::vector<float> out(pixels * perImage);
      for (std::uint64_t p = 0; p < pixels; ++p) {
        for (std::uint32_t c = 0; c < perImage; ++c) out[p * perImage + c] = values[p * channels_ + first + c];
      }
      io::WriteImageThroughModule(path, int(width_), int(height_), int(perImage),
                                  static_cast<int>(image::PixelType::kF32), std::as_bytes(std::span(out)));
    } else {
      std::vector<std::uint8_t> out(pixels * perImage);
      for (std::uint64_t p = 0; p < pixels; ++p) {
        for (std::uint32_t c = 0; c < perImage; ++c) {
          const float v = std::clamp(values[p * channels_ + first + c], 0.0f, 1.0f);
          out[p * perImage + c] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
        }
      }
      io::WriteImageThroughModule(path, int(width_), int(height_), int(perImage),
                                  static_cast<int>(image::PixelType::kU8), std::as_bytes(std::span(out)));
    }
  }
}

}  // namespace btf::compress
