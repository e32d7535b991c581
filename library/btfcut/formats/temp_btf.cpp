// tempBTF header layout and the reader/writer on top of the shared texel container.
#include "btfcut/formats/temp_btf.h"

#include "btfcut/formats/material_codec.h"
#include "btfcut/formats/sample_codec.h"

namespace btf::format {
namespace {

constexpr std::uint64_t kMaxTexelSamples = 1ull << 28;

TexelLayout LayoutOf(const TempBtfHeader& header) {
  return TexelLayout{header.material.TexelCount(), header.TexelBytes(), header.texelsPerBlock};
}

}  // namespace

std::vector<std::byte> EncodeTempBtfHeader(const TempBtfHeader& header) {
  io::ByteWriter out;
  PutMaterial(out, header.material);
  PutEncoding(out, header.encoding);
  PutDirections(out, header.views);
  PutDirections(out, header.lights);
  out.Put(header.texelsPerBlock);
  return out.Bytes();
}

TempBtfHeader DecodeTempBtfHeader(const std::string& path, std::span<const std::byte> payload) {
  io::ByteReader in(payload, path);
  TempBtfHeader header;
  header.material = GetMaterial(in);
  header.encoding = GetEncoding(in);
  header.views = GetDirections(in, "views");
  header.lights = GetDirections(in, "lights");
  header.texelsPerBlock = in.GetU32InRange("texels per block", 1, 1u << 30);
  in.ExpectEnd();
  ValidateTempBtfHeader(path, header);
  return header;
}

void ValidateTempBtfHeader(const std::string& path, const TempBtfHeader& header) {
  ValidateMaterial(path, header.material);
  ValidateEncoding(path, header.encoding);
  ValidateDirections(path, "views", header.views);
  ValidateDirections(path, "lights", header.lights);
  if (header.SamplesPerTexel() > kMaxTexelSamples) {
    throw DataError(path, "samples per texel",
                    fmt::format("{} exceed the limit of {}", header.SamplesPerTexel(), kMaxTexelSamples));
  }
  if (header.texelsPerBlock == 0) throw DataError(path, "texels per block", "must be positive");
}

TempBtfWriter::TempBtfWriter(const std::string& path, TempBtfHeader header) : header_(std::move(header)) {
  if (header_.texelsPerBlock == 0) {
    header_.texelsPerBlock = DefaultTexelsPerBlock(header_.TexelBytes(), header_.material.TexelCount());
  }
  ValidateTempBtfHeader(path, header_);
  writer_ = std::make_unique<TexelFileWriter>(path, Kind::kTempBtf, kTempBtfVersion, EncodeTempBtfHeader(header_),
                                              LayoutOf(header_));
}

void TempBtfWriter::AppendRaw(std::span<const std::byte> records) { writer_->Append(records); }

void TempBtfWriter::Commit() { writer_->Commit(); }

TempBtfReader::TempBtfReader(const std::string& path) {
  reader_ =
      std::make_unique<TexelFileReader>(path, Kind::kTempBtf, kTempBtfVersion, [&](std::span<const std::byte> payload) {
        header_ = DecodeTempBtfHeader(path, payload);
        return LayoutOf(header_);
      });
}

void TempBtfReader::ReadRaw(std::uint64_t firstTexel, std::uint64_t count, std::span<std::byte> out) {
  reader_->Read(firstTexel, count, out);
}

void TempBtfReader::ReadLinear(std::uint64_t firstTexel, std::uint64_t count, std::span<float> out) {
  scratch_.resize(count * header_.TexelBytes());
  reader_->Read(firstTexel, count, scratch_);
  DecodeToLinear(header_.encoding, scratch_, out);
  if (header_.encoding.type == SampleType::kU8) return;  // a u8 code cannot encode one
  if (const auto bad = FirstNonFinite(out.first(count * header_.SamplesPerTexel()))) {
    // Named as the Resampler names a non-finite sample: texel, view, light, channel.
    const std::uint64_t spt = header_.SamplesPerTexel(), t = firstTexel + *bad / spt, s = *bad % spt;
    const std::uint64_t channels = header_.material.Channels(), lights = header_.lights.size();
    throw DataError(
        reader_->Path(), "samples",
        fmt::format("texel {} (x {}, y {}), view {}, light {}, channel {} is {}", t, t % header_.material.width,
                    t / header_.material.width, s / channels / lights, s / channels % lights, s % channels, out[*bad]));
  }
}

}  // namespace btf::format
