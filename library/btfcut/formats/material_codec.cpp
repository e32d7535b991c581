// Shared header fields of our formats, read in a fixed order (see docs/formats.md); written by
// material_codec_writer.cpp.
#include "btfcut/formats/material_codec.h"

#include <cmath>
#include <numbers>

namespace btf::format {

MaterialInfo GetMaterial(io::ByteReader& in) {
  MaterialInfo material;
  material.name = in.GetString("material name");
  material.source = in.GetString("source", 1u << 16);
  material.width = in.GetU32InRange("width", 1, kMaxResolution);
  material.height = in.GetU32InRange("height", 1, kMaxResolution);
  const std::uint32_t channels = in.GetU32InRange("channels", 1, kMaxChannels);
  material.channelNames.reserve(channels);
  for (std::uint32_t c = 0; c < channels; ++c) material.channelNames.push_back(in.GetString("channel name", 256));
  material.colorSpace = in.GetString("color space", 256);
  const auto range = in.Get<std::uint8_t>("dynamic range");
  if (range > 1)
    throw DataError(in.File(), "dynamic range", fmt::format("value {} is neither 0 (LDR) nor 1 (HDR)", range));
  material.dynamicRange = static_cast<DynamicRange>(range);
  return material;
}

SampleEncoding GetEncoding(io::ByteReader& in) {
  SampleEncoding encoding;
  const auto type = in.Get<std::uint8_t>("sample type");
  if (type > 2)
    throw DataError(in.File(), "sample type", fmt::format("value {} is not 0 (u8), 1 (f16) or 2 (f32)", type));
  encoding.type = static_cast<SampleType>(type);
  const auto transfer = in.Get<std::uint8_t>("transfer");
  if (transfer > 2)
    throw DataError(in.File(), "transfer", fmt::format("value {} is not 0 (linear), 1 (gamma) or 2 (srgb)", transfer));
  encoding.transfer = static_cast<Transfer>(transfer);
  encoding.gamma = in.Get<float>("gamma");
  return encoding;
}

std::vector<SphericalDirection> GetDirections(io::ByteReader& in, const char* field) {
  const std::uint32_t count = in.GetU32InRange(field, 1, kMaxDirections);
  if (in.Remaining() / 16 < count) {
    throw DataError(in.File(), field, fmt::format("{} directions do not fit in the header", count));
  }
  std::vector<SphericalDirection> directions(count);
  for (SphericalDirection& d : directions) {
    d.elevation = in.Get<double>(field);
    d.azimuth = in.Get<double>(field);
  }
  return directions;
}

std::vector<double> GetDoubles(io::ByteReader& in, const char* field, std::uint32_t maxCount) {
  const std::uint32_t count = in.GetU32InRange(field, 1, maxCount);
  if (in.Remaining() / 8 < count)
    throw DataError(in.File(), field, fmt::format("{} values do not fit in the header", count));
  std::vector<double> values(count);
  for (double& v : values) v = in.Get<double>(field);
  return values;
}

void ValidateMaterial(const std::string& path, const MaterialInfo& material) {
  if (material.width < 1 || material.width > kMaxResolution) {
    throw DataError(path, "width", fmt::format("{} is outside [1, {}]", material.width, kMaxResolution));
  }
  if (material.height < 1 || material.height > kMaxResolution) {
    throw DataError(path, "height", fmt::format("{} is outside [1, {}]", material.height, kMaxResolution));
  }
  if (material.Channels() < 1 || material.Channels() > kMaxChannels) {
    throw DataError(path, "channels", fmt::format("{} is outside [1, {}]", material.Channels(), kMaxChannels));
  }
}

void ValidateEncoding(const std::string& path, const SampleEncoding& encoding) {
  if (encoding.transfer != Transfer::kLinear && encoding.type != SampleType::kU8) {
    throw DataError(path, "transfer", "a transfer function is only allowed with 8-bit samples");
  }
  if (encoding.transfer == Transfer::kGamma && !(encoding.gamma >= 0.1f && encoding.gamma <= 10.0f)) {
    throw DataError(path, "gamma", fmt::format("{} is outside [0.1, 10]", encoding.gamma));
  }
}

void ValidateDirections(const std::string& path, const char* field, const std::vector<SphericalDirection>& directions) {
  if (directions.empty() || directions.size() > kMaxDirections) {
    throw DataError(path, field, fmt::format("{} directions, expected 1..{}", directions.size(), kMaxDirections));
  }
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const SphericalDirection& d = directions[i];
    if (!(d.elevation >= 0.0 && d.elevation <= std::numbers::pi) ||
        !(d.azimuth >= 0.0 && d.azimuth < 2.0 * std::numbers::pi)) {
      throw DataError(path, field,
                      fmt::format("direction {} (elevation {}, azimuth {} rad) is outside elevation "
                                  "[0, pi] x azimuth [0, 2pi)",
                                  i, d.elevation, d.azimuth));
    }
  }
}

std::uint32_t DefaultTexelsPerBlock(std::uint64_t texelBytes, std::uint64_t texelCount) {
  const std::uint64_t target = 4ull << 20;
  std::uint64_t texels = texelBytes >= target ? 1 : target / texelBytes;
  texels = std::min<std::uint64_t>(texels, std::max<std::uint64_t>(texelCount, 1));
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(texels, 1u << 30));
}

}  // namespace btf::format
