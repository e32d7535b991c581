// pcaBTF reading and writing: one checksummed header (material, discretization, transform, per
// channel K, the value ranges and the section table), then one code section per channel.
#include "btfcut/formats/pca_btf.h"

#include "btfcut/errors.h"
#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/material_codec.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"
#include "common/color_transforms.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace btf::format {
namespace {

constexpr std::uint32_t kMaxTransform = BTF_TRANSFORM_LOGLUV;
constexpr std::uint32_t kRangeBytes = 8;

std::uint64_t BytesPerCode(std::uint8_t bits) { return bits / 8u; }

std::vector<std::byte> SectionBytes(const PcaBtf& pca, const PcaChannel& channel) {
  std::vector<std::byte> bytes(channel.codes.size() * BytesPerCode(pca.bits));
  if (pca.bits == 8) {
    for (std::size_t i = 0; i < channel.codes.size(); ++i) bytes[i] = static_cast<std::byte>(channel.codes[i]);
  } else {
    std::memcpy(bytes.data(), channel.codes.data(), bytes.size());  // little-endian host (byte_codec.h)
  }
  return bytes;
}

// `withSections`: the CRCs are computed from the codes (writing); without, zeros (sizing only).
std::vector<std::byte> EncodeHeader(const PcaBtf& pca, bool withSections) {
  io::ByteWriter out;
  PutMaterialAndDiscretization(out, pca.material, pca.discretization);
  out.PutString(pca.compressor);
  out.Put<std::uint32_t>(pca.sourceViews);
  out.Put<std::uint32_t>(pca.sourceLights);
  out.Put<std::uint8_t>(static_cast<std::uint8_t>(pca.transform));
  out.Put<std::uint8_t>(pca.bits);
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(pca.channels.size()));
  for (const PcaChannel& c : pca.channels) {
    out.Put<std::uint32_t>(c.components);
    out.Put<float>(c.values.minimum);
    out.Put<float>(c.values.maximum);
    BTF_CHECK_EQ(c.ranges.size(), 1 + 2 * std::size_t{c.components});
    for (const QuantizedRange& r : c.ranges) {
      out.Put<float>(r.minimum);
      out.Put<float>(r.maximum);
    }
    out.Put<std::uint64_t>(pca.ChannelCodes(c.components) * BytesPerCode(pca.bits));
    out.Put<std::uint32_t>(withSections ? io::Crc32(SectionBytes(pca, c)) : 0u);
  }
  return out.Bytes();
}

void CheckConsistent(const PcaBtf& pca) {
  if (pca.bits != 8 && pca.bits != 16) throw InternalError(fmt::format("pcaBTF with {} bits per code", pca.bits));
  BTF_CHECK_EQ(pca.channels.size(), std::size_t{pca.material.Channels()});
  const std::uint32_t top = (1u << pca.bits) - 1u;
  for (const PcaChannel& c : pca.channels) {
    BTF_CHECK_EQ(c.codes.size(), pca.ChannelCodes(c.components));
    for (std::uint16_t code : c.codes) BTF_CHECK(code <= top);
  }
}

void ValidateTransform(const std::string& path, std::uint32_t transform, std::uint32_t channels) {
  if (transform > kMaxTransform)
    throw DataError(path, "transform", fmt::format("unknown transform {} (0 identity, 1 YCbCr, 2 LogLuv)", transform));
  if (transform != 0 && channels != 3) {
    throw DataError(path, "transform",
                    fmt::format("colour transform {} needs 3 channels, the material has {}", transform, channels));
  }
}

}  // namespace

QuantizedRange RangeOf(std::span<const float> values) {
  if (values.empty()) return {};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (!std::isfinite(*lo) || !std::isfinite(*hi)) throw InternalError("RangeOf: a value is not finite");
  return {*lo, *hi};
}

void Quantize(std::span<const float> values, QuantizedRange range, unsigned bits, std::span<std::uint16_t> codes) {
  BTF_CHECK_EQ(values.size(), codes.size());
  const double top = static_cast<double>((1u << bits) - 1u);
  const double lo = range.minimum, span = static_cast<double>(range.maximum) - lo;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double t = span > 0 ? (static_cast<double>(values[i]) - lo) / span : 0.0;
    codes[i] = static_cast<std::uint16_t>(std::lround(std::clamp(t, 0.0, 1.0) * top));
  }
}

std::uint64_t PcaBtfFileBytes(const PcaBtf& pca) {
  std::uint64_t bytes = kPreambleBytes + EncodeHeader(pca, false).size();
  for (const PcaChannel& c : pca.channels) bytes += pca.ChannelCodes(c.components) * BytesPerCode(pca.bits);
  return bytes;
}

void WritePcaBtf(const std::string& path, const PcaBtf& pca) {
  CheckConsistent(pca);
  const std::vector<std::byte> header = EncodeHeader(pca, true);
  if (header.size() > kMaxHeaderBytes) throw InternalError("pcaBTF header exceeds 64 MiB");
  io::AtomicFile file(path);
  WriteCheckedHeader(file, Magic(Kind::kPcaBtf), kPcaBtfVersion, header);
  for (const PcaChannel& c : pca.channels) file.Write(SectionBytes(pca, c));
  file.Commit();
}

PcaBtf ReadPcaBtf(const std::string& path) {
  CheckedFile file(path, Magic(Kind::kPcaBtf), "pcaBTF", kPcaBtfVersion, kPcaBtfVersion);
  const std::vector<std::byte>& payload = file.Header();
  const std::uint64_t fileSize = file.FileSize();
  io::ByteReader in(payload, path);
  PcaBtf pca;
  GetMaterialAndDiscretization(in, path, pca.material, pca.discretization);
  pca.compressor = in.GetString("compressor");
  pca.sourceViews = in.GetU32InRange("source views", 0, kMaxDirections);
  pca.sourceLights = in.GetU32InRange("source lights", 0, kMaxDirections);
  pca.transform = in.Get<std::uint8_t>("transform");
  ValidateTransform(path, pca.transform, pca.material.Channels());
  pca.bits = in.Get<std::uint8_t>("bits");
  if (pca.bits != 8 && pca.bits != 16)
    throw DataError(path, "bits", fmt::format("{} bits per code, expected 8 or 16", pca.bits));
  const std::uint32_t channelCount =
      in.GetU32InRange("channel count", pca.material.Channels(), pca.material.Channels());
  const std::uint64_t maxComponents = std::min(pca.Samples(), pca.Texels());
  std::vector<std::pair<std::uint64_t, std::uint32_t>> table;  // bytes, crc
  std::uint64_t dataBytes = 0;
  pca.channels.resize(channelCount);
  for (std::uint32_t c = 0; c < channelCount; ++c) {
    PcaChannel& channel = pca.channels[c];
    const std::string field = fmt::format("channel {} ('{}')", c, pca.material.channelNames[c]);
    channel.components = in.Get<std::uint32_t>("components");
    if (channel.components > maxComponents) {
      throw DataError(
          path, field,
          fmt::format("{} components, at most min(samples, texels) = {}", channel.components, maxComponents));
    }
    channel.values.minimum = in.Get<float>("value minimum");
    channel.values.maximum = in.Get<float>("value maximum");
    if (!(channel.values.minimum <= channel.values.maximum))
      throw DataError(path, field, "the value range is inverted");
    const std::uint64_t ranges = 1 + 2 * std::uint64_t{channel.components};
    if (ranges * kRangeBytes > in.Remaining()) throw DataError(path, field, "value ranges run past the header");
    channel.ranges.resize(ranges);
    for (QuantizedRange& r : channel.ranges) {
      r.minimum = in.Get<float>("range minimum");
      r.maximum = in.Get<float>("range maximum");
      if (!(r.minimum <= r.maximum)) throw DataError(path, field, "a value range is inverted");
    }
    const std::uint64_t bytes = in.Get<std::uint64_t>("section bytes");
    const std::uint32_t crc = in.Get<std::uint32_t>("section checksum");
    const std::uint64_t expected = pca.ChannelCodes(channel.components) * BytesPerCode(pca.bits);
    if (bytes != expected) {
      throw DataError(path, field,
                      fmt::format("section of {} bytes, {} components of {}-bit codes need {}", bytes,
                                  channel.components, pca.bits, expected));
    }
    if (bytes > fileSize - kPreambleBytes - payload.size() - dataBytes) {
      throw DataError(path, field, "section runs past the end of the file: truncated");
    }
    dataBytes += bytes;
    table.emplace_back(bytes, crc);
  }
  in.ExpectEnd();
  const std::uint64_t expected = kPreambleBytes + payload.size() + dataBytes;
  if (expected != fileSize) {
    throw DataError(path, "file size",
                    fmt::format("file is {} bytes, its header implies {}{}", fileSize, expected,
                                fileSize < expected ? ": truncated" : ": trailing bytes"));
  }
  std::vector<std::byte> bytes;
  for (std::uint32_t c = 0; c < channelCount; ++c) {
    bytes.resize(table[c].first);
    file.Read(bytes, "a section");
    if (io::ChecksumMismatch(io::Crc32(bytes), table[c].second)) {
      throw DataError(path, fmt::format("channel {} section", c), "checksum mismatch: the codes are corrupt");
    }
    std::vector<std::uint16_t>& codes = pca.channels[c].codes;
    codes.resize(pca.ChannelCodes(pca.channels[c].components));
    if (pca.bits == 8) {
      for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = static_cast<std::uint16_t>(bytes[i]);
    } else {
      std::memcpy(codes.data(), bytes.data(), bytes.size());
    }
  }
  return pca;
}

}  // namespace btf::format
