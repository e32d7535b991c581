// Scalars, signature check, common header writing and the end check of the factorised Bonn layouts.
#include "btfcut/formats/bonn_factor_io.h"

#include "btfcut/io/atomic_file.h"

#include <Imath/half.h>

#include <cstring>

namespace btf::format::bonn {
namespace {

float ScalarAt(const std::byte* p, std::uint8_t scalarBytes) {
  switch (scalarBytes) {
    case 2: {
      std::uint16_t bits;
      std::memcpy(&bits, p, 2);
      Imath::half h;
      h.setBits(bits);
      return static_cast<float>(h);
    }
    case 4: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    default: {
      double d;
      std::memcpy(&d, p, 8);
      return static_cast<float>(d);
    }
  }
}

}  // namespace

std::uint8_t GetScalarSize(io::FileCursor& in, const std::string& where) {
  const auto scalarBytes = in.Get<std::uint8_t>("scalar size");
  if (scalarBytes != 2 && scalarBytes != 4 && scalarBytes != 8) {
    throw DataError(in.Path(), "scalar size",
                    fmt::format("{}: is {}, expected 2 (half), 4 (float) or 8 (double)", where, scalarBytes));
  }
  return scalarBytes;
}

void ReadScalars(io::FileCursor& in, std::uint64_t count, std::uint8_t scalarBytes, const char* field,
                 std::vector<float>& out) {
  std::vector<std::byte> raw(count * scalarBytes);
  in.ReadBytes(raw, field);
  for (std::uint64_t i = 0; i < count; ++i) out.push_back(ScalarAt(raw.data() + i * scalarBytes, scalarBytes));
}

void PutScalar(io::ByteWriter& out, float value, std::uint8_t scalarBytes) {
  if (scalarBytes == 2) {
    out.Put<std::uint16_t>(Imath::half(value).bits());
  } else if (scalarBytes == 4) {
    out.Put<float>(value);
  } else {
    out.Put<double>(value);
  }
}

void ExpectEnd(const io::FileCursor& in) {
  if (in.Remaining() != 0) {
    throw DataError(in.Path(), "",
                    fmt::format("{} bytes follow the last factors (expected the end of the file)", in.Remaining()));
  }
}

Signature ExpectSignature(io::FileCursor& in, Variant expected) {
  const Signature signature = ReadSignature(in);
  if (signature.variant != expected) {
    throw DataError(
        in.Path(), "signature",
        fmt::format("'{}' is a {} file, expected {}", signature.text, ToString(signature.variant), ToString(expected)));
  }
  return signature;
}

void PutCommonHeader(io::ByteWriter& out, const char* signature, const CommonHeader& header) {
  out.PutBytes(std::as_bytes(std::span(signature, std::strlen(signature))));
  PutMetaData(out, header.meta);
  PutSamplingAndExtent(out, header);
  PutRotations(out, header);
}

void CommitBytes(const std::string& path, const io::ByteWriter& out) {
  io::AtomicFile target(path);
  target.Write(out.Bytes());
  target.Commit();
}

}  // namespace btf::format::bonn
