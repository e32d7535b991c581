// The Bonn files' shared header: signature table, meta data block, sampling, extent, rotations.
#include "btfcut/formats/bonn_btf.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace btf::format::bonn {
namespace {

constexpr Signature kSignatures[] = {
    {"!DFMF08FCR", Variant::kDfmf, true, false}, {"!FMF12FCER", Variant::kFmf, true, true},
    {"!FMF06FCR", Variant::kFmf, true, false},   {"!FMF06FC", Variant::kFmf, false, false},
    {"!PVF06FCR", Variant::kPvf, true, false},   {"!PVF06FC", Variant::kPvf, false, false},
    {"!BDIF06R2!", Variant::kBdi, true, true},
};

constexpr std::uint32_t kTextField = 80;
// Polar angles are float32 radians: pi/2 itself rounds a little above it.
constexpr double kAngleSlack = 1e-4;

SphericalDirection GetDirection(io::FileCursor& in, const char* thetaField, const char* phiField) {
  const double theta = in.Get<float>(thetaField);
  const double phi = in.Get<float>(phiField);
  if (!std::isfinite(theta) || theta < -kAngleSlack || theta > std::numbers::pi / 2 + kAngleSlack) {
    throw DataError(
        in.Path(), thetaField,
        fmt::format("is {}, expected a polar angle in [0, pi/2] radians (offset {})", theta, in.Offset() - 8));
  }
  if (!std::isfinite(phi)) throw DataError(in.Path(), phiField, "is not a finite azimuth");
  return SphericalDirection{std::clamp(theta, 0.0, std::numbers::pi / 2), phi};
}

void PutText(io::ByteWriter& out, const std::string& text) {
  char field[kTextField] = {};
  std::memcpy(field, text.data(), std::min<std::size_t>(text.size(), kTextField - 1));
  out.PutBytes(std::as_bytes(std::span(field)));
}

}  // namespace

const char* ToString(Variant variant) {
  switch (variant) {
    case Variant::kDfmf:
      return "DFMF";
    case Variant::kFmf:
      return "FMF";
    case Variant::kPvf:
      return "PVF";
    case Variant::kBdi:
      return "BDI";
  }
  return "unknown";
}

std::optional<Signature> IdentifySignature(std::span<const std::byte> firstBytes) {
  std::optional<Signature> best;
  for (const Signature& s : kSignatures) {
    const std::size_t length = std::strlen(s.text);
    if (length > firstBytes.size() || std::memcmp(firstBytes.data(), s.text, length) != 0) continue;
    if (!best || length > std::strlen(best->text)) best = s;
  }
  return best;
}

Signature ReadSignature(io::FileCursor& in) {
  std::array<std::byte, kLongestSignature> first{};
  const std::size_t available = std::min<std::uint64_t>(first.size(), in.Size());
  in.ReadBytes(std::span(first).first(available), "signature");
  const auto signature = IdentifySignature(std::span(first).first(available));
  if (!signature) {
    std::string seen;
    for (std::size_t i = 0; i < available; ++i) {
      const auto c = static_cast<unsigned char>(first[i]);
      seen += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
    }
    throw DataError(in.Path(), "signature",
                    fmt::format("'{}' is none of the Bonn BTF signatures (!DFMF08FCR, !FMF12FCER, !FMF06FCR, "
                                "!FMF06FC, !PVF06FCR, !PVF06FC, !BDIF06R2!)",
                                seen));
  }
  in.SeekTo(std::strlen(signature->text));
  return *signature;
}

void ReadMetaData(io::FileCursor& in, MetaData& meta) {
  const std::uint64_t start = in.Offset();
  const std::uint32_t size = in.Get<std::uint32_t>("meta data size");
  in.Need(size >= 4 ? size - 4 : 0, "meta data");
  meta.version = in.GetU32InRange("meta data version", 1, 4);
  meta.measurementSetup = in.GetText(kTextField, "measurement setup");
  meta.imageSensor = in.GetText(kTextField, "image sensor");
  meta.lightSource = in.GetText(kTextField, "light source");
  meta.ppmm = in.Get<float>("ppmm");
  for (float& s : meta.rgbScale) s = in.Get<float>("rgb scale factor");
  meta.cosineFlag = false;
  if (meta.version >= 2) meta.cosineFlag = in.GetU32InRange("cosine flag", 0, 1) != 0;
  meta.xml.clear();
  if (meta.version >= 3) {
    const std::uint32_t xmlBytes = in.GetU32InRange("xml size", 0, kMaxTextBytes);
    meta.xml.assign(xmlBytes, '\0');
    in.ReadBytes(std::as_writable_bytes(std::span(meta.xml.data(), meta.xml.size())), "xml");
  }
  meta.channelNames = {"R", "G", "B"};
  if (meta.version >= 4) {
    const std::uint32_t channels = in.GetU32InRange("channel count", 1, kMaxChannels);
    meta.channelNames.assign(channels, "");
    for (std::uint32_t c = 0; c < channels; ++c) {
      const std::uint32_t length = in.GetU32InRange("channel name size", 0, 4096);
      meta.channelNames[c] = in.GetText(length, "channel name");
      if (meta.channelNames[c].empty()) meta.channelNames[c] = fmt::format("channel{}", c);
    }
  }
  if (in.Offset() - start != size) {
    throw DataError(in.Path(), "meta data size",
                    fmt::format("says {} bytes, but its fields (struct version {}) take {}", size, meta.version,
                                in.Offset() - start));
  }
}

void ReadSampling(io::FileCursor& in, CommonHeader& header) {
  const std::uint32_t views = in.GetU32InRange("view count", 1, kMaxDirections);
  header.views.clear();
  header.lights.clear();
  for (std::uint32_t v = 0; v < views; ++v) {
    header.views.push_back(GetDirection(in, "view theta", "view phi"));
    const std::uint32_t lights = in.GetU32InRange("light count", 1, kMaxDirections);
    if (v > 0 && lights != header.lights.size()) {
      throw DataError(in.Path(), "light count",
                      fmt::format("view {} has {} lights, view 0 has {}: only one light set shared by every view is "
                                  "supported (as in btflib)",
                                  v, lights, header.lights.size()));
    }
    in.Need(std::uint64_t{lights} * 8, "light directions");
    for (std::uint32_t l = 0; l < lights; ++l) {
      const SphericalDirection light = GetDirection(in, "light theta", "light phi");
      if (v == 0) {
        header.lights.push_back(light);
      } else if (!(light == header.lights[l])) {
        throw DataError(in.Path(), "light directions",
                        fmt::format("light {} of view {} differs from light {} of view 0: only one light set shared "
                                    "by every view is supported",
                                    l, v, l));
      }
    }
  }
}

void ReadExtent(io::FileCursor& in, CommonHeader& header) {
  header.width = in.GetU32InRange("width", 1, kMaxExtent);
  header.height = in.GetU32InRange("height", 1, kMaxExtent);
}

void ReadRotations(io::FileCursor& in, CommonHeader& header, std::uint32_t floatsPerRotation) {
  const std::uint32_t count = in.GetU32InRange("rotation count", 0, kMaxExtent);
  in.Need(std::uint64_t{count} * floatsPerRotation * 4, "rotations");
  header.rotations.assign(count, {});
  for (auto& rotation : header.rotations) {
    rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (std::uint32_t i = 0; i < floatsPerRotation; ++i) rotation[i] = in.Get<float>("rotations");
  }
}

void PutMetaData(io::ByteWriter& out, const MetaData& meta) {
  io::ByteWriter body;
  body.Put<std::uint32_t>(4);
  PutText(body, meta.measurementSetup);
  PutText(body, meta.imageSensor);
  PutText(body, meta.lightSource);
  body.Put<float>(meta.ppmm);
  for (float s : meta.rgbScale) body.Put<float>(s);
  body.Put<std::uint32_t>(meta.cosineFlag ? 1 : 0);
  body.Put<std::uint32_t>(static_cast<std::uint32_t>(meta.xml.size()));
  body.PutBytes(std::as_bytes(std::span(meta.xml.data(), meta.xml.size())));
  body.Put<std::uint32_t>(static_cast<std::uint32_t>(meta.channelNames.size()));
  for (const std::string& name : meta.channelNames) {
    body.Put<std::uint32_t>(static_cast<std::uint32_t>(name.size()));
    body.PutBytes(std::as_bytes(std::span(name.data(), name.size())));
  }
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(body.Bytes().size() + 4));  // counts itself
  out.PutBytes(body.Bytes());
}

void PutSampling(io::ByteWriter& out, const CommonHeader& header) {
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(header.views.size()));
  for (const SphericalDirection& view : header.views) {
    out.Put<float>(static_cast<float>(view.elevation));
    out.Put<float>(static_cast<float>(view.azimuth));
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(header.lights.size()));
    for (const SphericalDirection& light : header.lights) {
      out.Put<float>(static_cast<float>(light.elevation));
      out.Put<float>(static_cast<float>(light.azimuth));
    }
  }
}

void PutSamplingAndExtent(io::ByteWriter& out, const CommonHeader& header) {
  PutSampling(out, header);
  out.Put<std::uint32_t>(header.width);
  out.Put<std::uint32_t>(header.height);
}

void PutRotations(io::ByteWriter& out, const CommonHeader& header) {
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(header.rotations.size()));
  for (const auto& rotation : header.rotations)
    for (float value : rotation) out.Put<float>(value);
}

MaterialInfo MaterialOf(const CommonHeader& header, const std::string& name, const std::string& source) {
  MaterialInfo material;
  material.name = name;
  material.source = source;
  material.width = header.width;
  material.height = header.height;
  material.channelNames = header.meta.channelNames;
  const bool rgb = material.channelNames == std::vector<std::string>{"R", "G", "B"};
  material.colorSpace = rgb ? "linear-rec709" : (material.Channels() == 1 ? "linear-grey" : "spectral");
  material.dynamicRange = DynamicRange::kHdr;
  return material;
}

}  // namespace btf::format::bonn
