// BDI reading (header, mask, chunk table) and writing. Chunk k holds the stored texels
// k * width * scanLines ... in texel order, each chunk led by its byte size.
#include "btfcut/formats/bonn_bdi.h"

#include "btfcut/io/atomic_file.h"

#include <cstring>

namespace btf::format::bonn {
namespace {

void ReadMaskAndChunks(io::FileCursor& in, BdiLayout& layout, std::uint32_t floatsPerRotation) {
  const CommonHeader& h = layout.header;
  const std::uint64_t texels = std::uint64_t{h.width} * h.height;
  in.Need(texels, "mask");
  layout.mask.assign(texels, 0);
  in.ReadBytes(std::as_writable_bytes(std::span(layout.mask)), "mask");
  ReadRotations(in, layout.header, floatsPerRotation);

  layout.storageIndex.assign(texels, BdiLayout::kAbsent);
  layout.storedTexels = 0;
  for (std::uint64_t t = 0; t < texels; ++t)
    if (layout.mask[t] != 0) layout.storageIndex[t] = layout.storedTexels++;

  const std::uint64_t perChunk = layout.TexelsPerChunk();
  const std::uint64_t abrdfBytes = layout.AbrdfSamples() * 2;
  const std::uint64_t chunks = (layout.storedTexels + perChunk - 1) / perChunk;
  layout.chunkOffsets.clear();
  for (std::uint64_t c = 0; c < chunks; ++c) {
    const std::uint32_t bytes = in.Get<std::uint32_t>("chunk size");
    const std::uint64_t count = std::min(perChunk, layout.storedTexels - c * perChunk);
    if (bytes != count * abrdfBytes) {
      throw DataError(in.Path(), "chunk size",
                      fmt::format("chunk {} of {} says {} bytes; its {} texels of {} half floats take {}", c, chunks,
                                  bytes, count, layout.AbrdfSamples(), count * abrdfBytes));
    }
    layout.chunkOffsets.push_back(in.Offset());
    in.Skip(bytes, "chunk");
  }
  if (in.Remaining() != 0) {
    throw DataError(in.Path(), "",
                    fmt::format("{} bytes follow the last chunk (expected the end of the file)", in.Remaining()));
  }
}

}  // namespace

BdiLayout ReadBdiLayout(io::FileCursor& in) {
  const Signature signature = ReadSignature(in);
  if (signature.variant != Variant::kBdi) {
    throw DataError(in.Path(), "signature",
                    fmt::format("'{}' is a {} file, expected BDI", signature.text, ToString(signature.variant)));
  }
  BdiLayout layout;
  ReadMetaData(in, layout.header.meta);
  ReadSampling(in, layout.header);
  ReadExtent(in, layout.header);
  layout.scanLinesPerChunk = in.GetU32InRange("scan lines per chunk", 1, layout.header.height);
  const auto compression = in.Get<std::uint8_t>("compression");
  if (compression != static_cast<std::uint8_t>(BdiCompression::kSparseUncompressed)) {
    throw DataError(in.Path(), "compression",
                    fmt::format("is {} ({}); only 2 (sparse uncompressed) is supported, as in btflib", compression,
                                compression == 1   ? "bzip2"
                                : compression == 0 ? "full uncompressed"
                                                   : "unknown"));
  }
  if (layout.TexelsPerChunk() * layout.AbrdfSamples() * 2 > 0xffffffffull) {
    throw DataError(in.Path(), "scan lines per chunk",
                    fmt::format("{} scan lines of {} texels exceed the 4 GiB a chunk size can state",
                                layout.scanLinesPerChunk, layout.header.width));
  }
  // btflib writes 9 floats per rotation but its BDI reader takes 3: the chunk walk decides.
  const std::uint64_t maskAt = in.Offset();
  try {
    ReadMaskAndChunks(in, layout, 9);
  } catch (const DataError& first) {
    in.SeekTo(maskAt);
    try {
      ReadMaskAndChunks(in, layout, 3);
    } catch (const DataError&) {
      throw first;
    }
  }
  return layout;
}

void WriteBdi(const std::string& path, const CommonHeader& header, std::uint32_t scanLinesPerChunk,
              const std::vector<std::uint8_t>& mask, std::span<const std::uint16_t> abrdfs) {
  const std::uint64_t texels = std::uint64_t{header.width} * header.height;
  const std::uint64_t samples = header.Directions() * header.Channels();
  BTF_CHECK_EQ(mask.size(), texels);
  BTF_CHECK_EQ(abrdfs.size(), texels * samples);
  io::ByteWriter out;
  const char* signature = "!BDIF06R2!";
  out.PutBytes(std::as_bytes(std::span(signature, std::strlen(signature))));
  PutMetaData(out, header.meta);
  PutSamplingAndExtent(out, header);
  out.Put<std::uint32_t>(scanLinesPerChunk);
  out.Put<std::uint8_t>(static_cast<std::uint8_t>(BdiCompression::kSparseUncompressed));
  out.PutBytes(std::as_bytes(std::span(mask)));
  PutRotations(out, header);

  io::AtomicFile file(path);
  file.Write(out.Bytes());
  const std::uint64_t perChunk = std::uint64_t{header.width} * scanLinesPerChunk;
  std::vector<std::uint16_t> chunk;
  const auto flush = [&] {
    if (chunk.empty()) return;
    const auto bytes = static_cast<std::uint32_t>(chunk.size() * 2);
    file.Write(&bytes, 4);
    file.Write(chunk.data(), chunk.size() * 2);
    chunk.clear();
  };
  for (std::uint64_t t = 0; t < texels; ++t) {
    if (mask[t] == 0) continue;
    chunk.insert(chunk.end(), abrdfs.begin() + static_cast<std::ptrdiff_t>(t * samples),
                 abrdfs.begin() + static_cast<std::ptrdiff_t>((t + 1) * samples));
    if (chunk.size() == perChunk * samples) flush();
  }
  flush();
  file.Commit();
}

}  // namespace btf::format::bonn
