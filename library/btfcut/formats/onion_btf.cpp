// onionBTF header layout and the reader/writer on top of the shared texel container.
#include "btfcut/formats/onion_btf.h"

#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/material_codec.h"
#include "btfcut/formats/sample_codec.h"

#include <cmath>
#include <cstring>
#include <numbers>

namespace btf::format {
namespace {

TexelLayout LayoutOf(const OnionBtfHeader& header) {
  return TexelLayout{header.material.TexelCount(), header.TexelBytes(), header.texelsPerBlock};
}

}  // namespace

std::vector<std::byte> EncodeOnionBtfHeader(const OnionBtfHeader& header) {
  io::ByteWriter out;
  PutMaterial(out, header.material);
  PutEncoding(out, header.encoding);
  PutDiscretization(out, header.discretization);
  out.PutString(header.resampler);
  out.Put(header.sourceViews);
  out.Put(header.sourceLights);
  out.Put(header.texelsPerBlock);
  return out.Bytes();
}

OnionBtfHeader DecodeOnionBtfHeader(const std::string& path, std::span<const std::byte> payload) {
  io::ByteReader in(payload, path);
  OnionBtfHeader header;
  header.material = GetMaterial(in);
  header.encoding = GetEncoding(in);
  header.discretization = GetDiscretization(in);
  header.resampler = in.GetString("resampler", 1u << 16);
  header.sourceViews = in.GetU32InRange("source views", 0, kMaxDirections);
  header.sourceLights = in.GetU32InRange("source lights", 0, kMaxDirections);
  header.texelsPerBlock = in.GetU32InRange("texels per block", 1, 1u << 30);
  in.ExpectEnd();
  ValidateOnionBtfHeader(path, header);
  return header;
}

OnionBtfWriter::OnionBtfWriter(const std::string& path, OnionBtfHeader header) : header_(std::move(header)) {
  if (header_.texelsPerBlock == 0) {
    header_.texelsPerBlock = DefaultTexelsPerBlock(header_.TexelBytes(), header_.material.TexelCount());
  }
  ValidateOnionBtfHeader(path, header_);
  writer_ = std::make_unique<TexelFileWriter>(path, Kind::kOnionBtf, kOnionBtfVersion, EncodeOnionBtfHeader(header_),
                                              LayoutOf(header_));
}

void OnionBtfWriter::AppendLinear(std::span<const float> values) {
  if (values.size() % header_.ValuesPerTexel() != 0) throw InternalError("OnionBtfWriter: partial texel");
  if (header_.encoding.type == SampleType::kF32) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) throw Error(fmt::format("onionBTF value {} is not a finite number", i));
    }
    writer_->Append(std::as_bytes(values));
    return;
  }
  scratch_.resize(values.size() * BytesPerSample(header_.encoding.type));
  EncodeFromLinear(header_.encoding, values, scratch_);
  writer_->Append(scratch_);
}

void OnionBtfWriter::Commit() { writer_->Commit(); }

OnionBtfReader::OnionBtfReader(const std::string& path) {
  reader_ = std::make_unique<TexelFileReader>(path, Kind::kOnionBtf, kOnionBtfVersion,
                                              [&](std::span<const std::byte> payload) {
                                                header_ = DecodeOnionBtfHeader(path, payload);
                                                return LayoutOf(header_);
                                              });
}

void OnionBtfReader::ReadLinear(std::uint64_t firstTexel, std::uint64_t count, std::span<float> out) {
  if (header_.encoding.type == SampleType::kF32) {
    reader_->Read(firstTexel, count, std::as_writable_bytes(out));
    CheckFinite(firstTexel, out.first(count * header_.ValuesPerTexel()));
  } else {
    scratch_.resize(count * header_.TexelBytes());
    reader_->Read(firstTexel, count, scratch_);
    DecodeLinear(scratch_, firstTexel, out);
  }
}

void OnionBtfReader::DecodeLinear(std::span<const std::byte> records, std::uint64_t firstTexel,
                                  std::span<float> out) const {
  const std::uint64_t count = records.size() / header_.TexelBytes();
  if (out.size() < count * header_.ValuesPerTexel())
    throw InternalError("OnionBtfReader::DecodeLinear: output too small");
  if (header_.encoding.type == SampleType::kF32) {
    std::memcpy(out.data(), records.data(), count * header_.TexelBytes());
  } else {
    DecodeToLinear(header_.encoding, records, out);
  }
  CheckFinite(firstTexel, out.first(count * header_.ValuesPerTexel()));
}

void OnionBtfReader::CheckFinite(std::uint64_t firstTexel, std::span<const float> values) const {
  if (header_.encoding.type == SampleType::kU8) return;  // a u8 code cannot encode one
  if (const auto bad = FirstNonFinite(values)) {
    const std::uint64_t t = firstTexel + *bad / header_.ValuesPerTexel();
    throw DataError(reader_->Path(), "samples",
                    fmt::format("texel {} (x {}, y {}), value {} is {}", t, t % header_.material.width,
                                t / header_.material.width, *bad % header_.ValuesPerTexel(), values[*bad]));
  }
}

}  // namespace btf::format
