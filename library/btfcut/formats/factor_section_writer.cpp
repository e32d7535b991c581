// Deflating a factor code and writing its header fields (factor_section_writer.h).
#include "btfcut/formats/factor_section_writer.h"

#include "btfcut/errors.h"
#include "btfcut/io/checksum.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <span>

namespace btf::format {
namespace {

std::uint8_t NarrowestWidth(std::span<const std::int32_t> codes) {
  std::int32_t lo = 0, hi = 0;
  for (std::int32_t c : codes) lo = std::min(lo, c), hi = std::max(hi, c);
  if (lo >= -128 && hi <= 127) return 1;
  if (lo >= -32768 && hi <= 32767) return 2;
  return 4;
}

std::vector<std::byte> Deflate(std::span<const std::byte> raw) {
  uLongf bytes = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::byte> out(bytes);
  const int status = compress2(reinterpret_cast<Bytef*>(out.data()), &bytes, reinterpret_cast<const Bytef*>(raw.data()),
                               static_cast<uLong>(raw.size()), 9);
  if (status != Z_OK) throw InternalError(fmt::format("zlib compress2 failed with status {}", status));
  out.resize(bytes);
  return out;
}

void AddStream(FactorStreams& streams, std::span<const std::byte> raw, std::uint8_t width, std::uint64_t codes) {
  FactorStreamEntry e;
  e.width = width;
  e.codes = codes;
  streams.data.push_back(Deflate(raw));
  e.bytes = streams.data.back().size();
  e.crc = io::Crc32(streams.data.back());
  streams.entries.push_back(e);
}

void AddCodes(FactorStreams& streams, std::span<const std::int32_t> codes) {
  const std::uint8_t width = NarrowestWidth(codes);
  std::vector<std::byte> raw(codes.size() * width);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const std::int32_t c = codes[i];
    if (width == 1) {
      raw[i] = static_cast<std::byte>(static_cast<std::int8_t>(c));
    } else if (width == 2) {
      const std::int16_t v = static_cast<std::int16_t>(c);
      std::memcpy(raw.data() + 2 * i, &v, 2);
    } else {
      std::memcpy(raw.data() + 4 * i, &c, 4);
    }
  }
  AddStream(streams, raw, width, codes.size());
}

}  // namespace

FactorStreams DeflateFactorStreams(const factor::FactorCode& code) {
  if (code.channels.empty()) throw InternalError("a factor code needs at least one channel");
  if (code.domain != factor::ColourDomain::kIdentity && code.channels.size() != 3) {
    throw InternalError("a YCbCr factor domain needs 3 channels");
  }
  FactorStreams streams;
  for (const factor::CodedChannel& ch : code.channels) {
    const std::size_t k = ch.Components();
    if (ch.meanCodes.size() != ch.samples || ch.singularValues.size() != k || ch.basisCodes.size() != k * ch.samples ||
        ch.coefficientCodes.size() != k * ch.texels || ch.texels != code.channels[0].texels ||
        ch.samples != code.channels[0].samples) {
      throw InternalError("factor code: a channel's vectors do not match its sizes");
    }
    AddStream(streams, std::as_bytes(std::span(ch.meanCodes)), 1, ch.samples);
    for (std::size_t j = 0; j < k; ++j) AddCodes(streams, std::span(ch.basisCodes).subspan(j * ch.samples, ch.samples));
    for (std::size_t j = 0; j < k; ++j) {
      AddCodes(streams, std::span(ch.coefficientCodes).subspan(j * ch.texels, ch.texels));
    }
  }
  return streams;
}

void PutFactorHeader(io::ByteWriter& out, const factor::FactorCode& code, const FactorStreams& streams) {
  out.Put<std::uint8_t>(static_cast<std::uint8_t>(code.domain));
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(code.channels.size()));
  std::size_t next = 0;
  for (const factor::CodedChannel& ch : code.channels) {
    out.Put<double>(ch.step);
    out.Put<float>(ch.meanMinimum);
    out.Put<float>(ch.meanMaximum);
    out.Put<std::uint32_t>(ch.Components());
    for (std::uint32_t j = 0; j < ch.Components(); ++j) {
      out.Put<float>(ch.scales[j]);
      out.Put<float>(ch.singularValues[j]);
    }
    for (std::uint32_t j = 0; j < 1 + 2 * ch.Components(); ++j, ++next) {
      const FactorStreamEntry& e = streams.entries.at(next);
      out.Put<std::uint8_t>(e.width);
      out.Put<std::uint64_t>(e.bytes);
      out.Put<std::uint32_t>(e.crc);
    }
  }
}

}  // namespace btf::format
