// Bonn University's binary BTF files (btflib, the UBO2014 database): the signatures and the header
// every variant shares - meta data, bidirectional sampling, texel extent, rotations. docs/formats.md
// ("Bonn BTF files") describes the layout field by field. Safe for untrusted input: every field
// is checked against the file size and its range before anything is allocated.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/file_cursor.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace btf::format::bonn {

enum class Variant { kDfmf, kFmf, kPvf, kBdi };
const char* ToString(Variant variant);

struct Signature {
  const char* text;  // the file's first bytes, e.g. "!DFMF08FCR"
  Variant variant;
  bool rotations;   // the header stores a rotation block (signature ends in 'R')
  bool extraField;  // FMF12: one more header field; BDI: the compression byte
};
// Every signature btflib knows; the longest one that prefixes the file wins ("!FMF06FCR" over
// "!FMF06FC"). std::nullopt when none matches.
std::optional<Signature> IdentifySignature(std::span<const std::byte> firstBytes);
inline constexpr std::size_t kLongestSignature = 10;

// The "meta data" block (struct version 1..4).
struct MetaData {
  std::uint32_t version = 4;
  std::string measurementSetup;  // fixed 80-byte, NUL-padded text fields
  std::string imageSensor;
  std::string lightSource;
  float ppmm = 0.0f;                                // texels per millimetre
  std::array<float, 3> rgbScale{1.0f, 1.0f, 1.0f};  // stored, not applied (btflib ignores it too)
  bool cosineFlag = false;                          // version >= 2: samples hold radiance times the light's cos(theta)
  std::string xml;                                  // version >= 3: the measurement's description
  std::vector<std::string> channelNames{"R", "G", "B"};  // version >= 4; before: RGB
};

struct CommonHeader {
  MetaData meta;
  // Polar angle from the normal and azimuth, radians, as stored (UBO2014 stores azimuths in
  // [-pi, pi)); every view shares one light set (btflib refuses anything else, and so do we).
  std::vector<SphericalDirection> views;
  std::vector<SphericalDirection> lights;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::array<float, 9>> rotations;  // local frames, row-major 3x3; read, unused
  std::uint32_t Channels() const { return static_cast<std::uint32_t>(meta.channelNames.size()); }
  std::uint64_t Directions() const { return std::uint64_t{views.size()} * lights.size(); }
};

// Our limits: above them a header is treated as corrupt rather than allocated.
inline constexpr std::uint32_t kMaxDirections = 100000;
inline constexpr std::uint32_t kMaxExtent = 1u << 20;
inline constexpr std::uint32_t kMaxChannels = 64;
inline constexpr std::uint32_t kMaxTextBytes = 1u << 26;

// Opens `path`, reads the signature and throws DataError unless it is one of btflib's.
Signature ReadSignature(io::FileCursor& in);
void ReadMetaData(io::FileCursor& in, MetaData& meta);
void ReadSampling(io::FileCursor& in, CommonHeader& header);
void ReadExtent(io::FileCursor& in, CommonHeader& header);
// btflib disagrees with itself on a rotation's size (9 floats when writing, 3 in its BDI reader):
// `floatsPerRotation` lets the variant readers try both against the rest of the file.
void ReadRotations(io::FileCursor& in, CommonHeader& header, std::uint32_t floatsPerRotation);

void PutMetaData(io::ByteWriter& out, const MetaData& meta);  // always struct version 4
void PutSampling(io::ByteWriter& out, const CommonHeader& header);
// The sampling, then width and height (the order every variant but legacy PVF stores them in).
void PutSamplingAndExtent(io::ByteWriter& out, const CommonHeader& header);
void PutRotations(io::ByteWriter& out, const CommonHeader& header);

// The material a reader hands on: channel names from the file, HDR (all variants store floats).
MaterialInfo MaterialOf(const CommonHeader& header, const std::string& name, const std::string& source);

}  // namespace btf::format::bonn
