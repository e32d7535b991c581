// What the factorised Bonn layouts (DFMF, FMF, PVF) share: their scalars (f16, f32 or f64 on disk,
// chosen per factor block), the common header with btflib's two rotation sizes, the end check.
// Internal to the bonn_* readers and writers; the public API is in bonn_dfmf.h and bonn_pvf.h.
#pragma once

#include "btfcut/formats/bonn_btf.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::format::bonn {

// Reads the `u8` scalar size and throws DataError (naming `where`) unless it is 2, 4 or 8.
std::uint8_t GetScalarSize(io::FileCursor& in, const std::string& where);
// Appends `count` scalars of `scalarBytes` each, read at the cursor, to `out`.
void ReadScalars(io::FileCursor& in, std::uint64_t count, std::uint8_t scalarBytes, const char* field,
                 std::vector<float>& out);
void PutScalar(io::ByteWriter& out, float value, std::uint8_t scalarBytes);

// Throws DataError unless the cursor stands at the end of the file: the factor layouts have no
// sizes of their own, so the file size is what tells a 9-float rotation block from a 3-float one.
void ExpectEnd(const io::FileCursor& in);

// Throws DataError unless the file's signature (read at the cursor) is of `expected`.
Signature ExpectSignature(io::FileCursor& in, Variant expected);

// Reads meta data, sampling and extent after the signature, then the rotations (signatures ending
// in 'R') and `body()`: first with 9 floats per rotation (what btflib writes) and, if the rest
// does not fit, again with the 3 its readers assume. The first error is the one reported.
template <typename Body>
void ReadCommonHeaderAndBody(io::FileCursor& in, const Signature& signature, CommonHeader& header, Body&& body) {
  ReadMetaData(in, header.meta);
  ReadSampling(in, header);
  ReadExtent(in, header);
  if (!signature.rotations) {
    body();
    return;
  }
  const std::uint64_t rotationsAt = in.Offset();
  try {
    ReadRotations(in, header, 9);
    body();
  } catch (const DataError& first) {
    in.SeekTo(rotationsAt);
    try {
      ReadRotations(in, header, 3);
      body();
    } catch (const DataError&) {
      throw first;
    }
  }
}

// Signature, meta data, sampling, extent and (9-float) rotations.
void PutCommonHeader(io::ByteWriter& out, const char* signature, const CommonHeader& header);
// Writes `out` to `path` atomically.
void CommitBytes(const std::string& path, const io::ByteWriter& out);

}  // namespace btf::format::bonn
