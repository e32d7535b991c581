// Reading a codeBTF's factor-coded payload (factor_section.h): the header fields, then the zlib
// streams, each checked and inflated into exactly the codes its entry promises.
#include "btfcut/formats/factor_section.h"

#include "btfcut/errors.h"
#include "btfcut/io/checksum.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace btf::format {
namespace {

// Deflate expands at most ~1032:1 (RFC 1951's longest match per 258 bytes, zlib's technical
// notes); a header promising more codes than its stream can hold is refused before allocating.
constexpr std::uint64_t kMaxDeflateRatio = 1032;
constexpr std::uint64_t kDeflateSlack = 64;
// No decoded value may exceed this in magnitude: 16 corners blended and the signed square of the
// square-root domain (1e36) stay well inside float's 3.4e38, so no query ever yields Inf or NaN.
constexpr double kMaxDecodedMagnitude = 1e18;
// The decoder's layout (a float or int16 row per sample and a float row per texel, each channel's
// columns padded to 8) may exceed the file by far (zero codes deflate 1000:1), but not without a
// bound: at most 256 times the streams' bytes plus 64 MiB. Real files stay near 20x (the 64 x 64
// stone at step 0.1: 3.8 MB for 220 KB); a crafted header could otherwise ask for gigabytes (a code
// without components has no stream over the texels at all, only its row of weights per texel).
constexpr std::uint64_t kMaxLayoutPerStreamByte = 256;
constexpr std::uint64_t kLayoutSlack = 64ull << 20;

std::string StreamName(std::size_t channel, std::size_t index, std::uint32_t components) {
  if (index == 0) return fmt::format("channel {} mean", channel);
  const bool basis = index <= components;
  return fmt::format("channel {} {} {}", channel, basis ? "basis" : "coefficients",
                     basis ? index - 1 : index - 1 - components);
}

FactorStreamEntry GetStream(io::ByteReader& in, const std::string& path, const std::string& field, std::uint64_t codes,
                            bool mean, std::uint64_t& available) {
  FactorStreamEntry e;
  e.codes = codes;
  e.width = in.Get<std::uint8_t>("factor stream width");
  if (mean ? e.width != 1 : (e.width != 1 && e.width != 2 && e.width != 4)) {
    throw DataError(path, field, fmt::format("code width {} bytes: expected {}", e.width, mean ? "1" : "1, 2 or 4"));
  }
  e.bytes = in.Get<std::uint64_t>("factor stream bytes");
  e.crc = in.Get<std::uint32_t>("factor stream crc32");
  if (e.bytes > available) throw DataError(path, field, fmt::format("{} bytes run past the end of the file", e.bytes));
  if (codes * e.width > e.bytes * kMaxDeflateRatio + kDeflateSlack) {
    throw DataError(path, field,
                    fmt::format("{} bytes cannot inflate to {} codes of {} bytes", e.bytes, codes, e.width));
  }
  available -= e.bytes;
  return e;
}

// Inflates `stream` into exactly `out.size()` bytes, the whole stream consumed.
void Inflate(const std::string& path, const std::string& field, const std::vector<std::byte>& stream,
             std::span<std::byte> out) {
  // One spare byte tells "exactly" from "more than expected".
  std::vector<Bytef> buffer(out.size() + 1);
  uLongf produced = static_cast<uLongf>(buffer.size());
  uLong consumed = static_cast<uLong>(stream.size());
  const int status = uncompress2(buffer.data(), &produced, reinterpret_cast<const Bytef*>(stream.data()), &consumed);
  if (status != Z_OK) {
    throw DataError(path, field,
                    status == Z_BUF_ERROR && produced == buffer.size()
                        ? fmt::format("inflates to more than {} bytes", out.size())
                        : fmt::format("is not a whole zlib stream (zlib status {})", status));
  }
  if (produced != out.size() || consumed != stream.size()) {
    throw DataError(path, field,
                    fmt::format("inflates to {} bytes from {} of its {}: expected {} from all", produced, consumed,
                                stream.size(), out.size()));
  }
  std::memcpy(out.data(), buffer.data(), out.size());
}

std::vector<std::int32_t> ToCodes(std::span<const std::byte> raw, std::uint8_t width) {
  std::vector<std::int32_t> codes(raw.size() / width);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const std::byte* p = raw.data() + i * width;
    if (width == 1) {
      codes[i] = static_cast<std::int8_t>(p[0]);
    } else if (width == 2) {
      std::int16_t v;
      std::memcpy(&v, p, 2);  // little-endian, as every btfcut field
      codes[i] = v;
    } else {
      std::memcpy(&codes[i], p, 4);
    }
  }
  return codes;
}

double MaxMagnitude(std::span<const std::int32_t> codes) {
  double m = 0;
  for (std::int32_t c : codes) m = std::max(m, std::abs(static_cast<double>(c)));
  return m;
}

}  // namespace

std::vector<FactorStreamEntry> GetFactorHeader(io::ByteReader& in, const std::string& path,
                                               const MaterialInfo& material, std::uint64_t samples,
                                               std::uint64_t available, factor::FactorCode& code) {
  const std::uint8_t domain = in.Get<std::uint8_t>("factor colour domain");
  if (domain > factor::kLastColourDomain) {
    throw DataError(path, "factor colour domain",
                    fmt::format("{}: expected 0 (identity), 1 (YCbCr) or 2 (square-root YCbCr)", domain));
  }
  code.domain = static_cast<factor::ColourDomain>(domain);
  const std::uint32_t channels = in.Get<std::uint32_t>("factor channel count");
  if (channels != material.Channels()) {
    throw DataError(path, "factor channel count",
                    fmt::format("{}: expected the material's {}", channels, material.Channels()));
  }
  if (code.domain != factor::ColourDomain::kIdentity && channels != 3) {
    throw DataError(path, "factor colour domain", fmt::format("a YCbCr domain needs 3 channels, not {}", channels));
  }
  const std::uint64_t texels = material.TexelCount();
  if (samples > std::numeric_limits<std::uint32_t>::max() || texels > std::numeric_limits<std::uint32_t>::max()) {
    throw DataError(path, "factor channel count", "more samples or texels than 32-bit indices reach");
  }
  const std::uint32_t maxComponents =
      static_cast<std::uint32_t>(std::min<std::uint64_t>({kMaxFactorComponents, samples, texels}));
  std::vector<FactorStreamEntry> entries;
  code.channels.assign(channels, {});
  for (std::uint32_t c = 0; c < channels; ++c) {
    factor::CodedChannel& ch = code.channels[c];
    const std::string field = fmt::format("factor channel {}", c);
    ch.texels = static_cast<std::uint32_t>(texels);
    ch.samples = static_cast<std::uint32_t>(samples);
    ch.step = in.Get<double>("factor step");
    if (!(ch.step > 0)) throw DataError(path, field + " step", "must be positive");
    ch.meanMinimum = in.Get<float>("factor mean minimum");
    ch.meanMaximum = in.Get<float>("factor mean maximum");
    if (!(ch.meanMinimum <= ch.meanMaximum) || std::abs(double{ch.meanMinimum}) > kMaxDecodedMagnitude ||
        std::abs(double{ch.meanMaximum}) > kMaxDecodedMagnitude) {
      throw DataError(path, field + " mean range", "must be ordered and within +-1e18");
    }
    const std::uint32_t k = in.Get<std::uint32_t>("factor components");
    if (k > maxComponents) {
      throw DataError(path, field + " components",
                      fmt::format("{}: at most {} (samples, texels and the format's limit)", k, maxComponents));
    }
    if (std::uint64_t{k} * 8 > in.Remaining()) throw DataError(path, field + " components", "run past the header");
    for (std::uint32_t j = 0; j < k; ++j) {
      ch.scales.push_back(in.Get<float>("factor scale"));
      ch.singularValues.push_back(in.Get<float>("factor singular value"));
      if (!(ch.singularValues.back() >= 0)) throw DataError(path, field + " singular value", "must not be negative");
    }
    entries.push_back(GetStream(in, path, StreamName(c, 0, k), samples, true, available));
    for (std::uint32_t j = 0; j < 2 * k; ++j) {
      entries.push_back(GetStream(in, path, StreamName(c, 1 + j, k), j < k ? samples : texels, false, available));
    }
  }
  std::uint64_t columns = 0, streamBytes = 0;
  for (const factor::CodedChannel& ch : code.channels) columns += (std::uint64_t{ch.Components()} + 1 + 7) / 8 * 8;
  for (const FactorStreamEntry& e : entries) streamBytes += e.bytes;
  const std::uint64_t layout = (samples + texels) * columns * sizeof(float);
  if (layout > kMaxLayoutPerStreamByte * streamBytes + kLayoutSlack) {
    throw DataError(path, "factor components",
                    fmt::format("the decoder's layout would take {} bytes for {} bytes of codes: at most {} times "
                                "those plus 64 MiB",
                                layout, streamBytes, kMaxLayoutPerStreamByte));
  }
  return entries;
}

factor::FactorAxes FactorAxesOf(const MaterialInfo& material, const OnionDiscretization& d) {
  factor::FactorAxes axes;
  axes.width = material.width;
  axes.height = material.height;
  const std::vector<double>* lists[4] = {&d.viewAzimuths, &d.viewElevations, &d.alphas, &d.betas};
  for (int j = 0; j < 4; ++j) axes.axes[j].assign(lists[j]->begin(), lists[j]->end());
  return axes;
}

void ReadFactorStreams(CheckedFile& file, const std::string& path, const std::vector<FactorStreamEntry>& entries,
                       factor::FactorCode& code) {
  std::size_t next = 0;
  for (std::size_t c = 0; c < code.channels.size(); ++c) {
    factor::CodedChannel& ch = code.channels[c];
    const std::uint32_t k = ch.Components();
    ch.basisCodes.assign(std::size_t{k} * ch.samples, 0);
    ch.coefficientCodes.assign(std::size_t{k} * ch.texels, 0);
    double bound = std::max(std::abs(double{ch.meanMinimum}), std::abs(double{ch.meanMaximum}));
    std::vector<double> largest(2 * std::size_t{k});
    for (std::size_t index = 0; index <= 2 * std::size_t{k}; ++index, ++next) {
      const FactorStreamEntry& e = entries.at(next);
      const std::string field = StreamName(c, index, k);
      std::vector<std::byte> stream(e.bytes);
      file.Read(stream, field);
      if (io::ChecksumMismatch(io::Crc32(stream), e.crc)) {
        throw DataError(path, field, "checksum mismatch: the stream is corrupt");
      }
      std::vector<std::byte> raw(e.codes * e.width);
      Inflate(path, field, stream, raw);
      if (index == 0) {
        ch.meanCodes.resize(raw.size());
        std::memcpy(ch.meanCodes.data(), raw.data(), raw.size());
        continue;
      }
      const std::vector<std::int32_t> codes = ToCodes(raw, e.width);
      largest[index - 1] = MaxMagnitude(codes);
      auto& target = index <= k ? ch.basisCodes : ch.coefficientCodes;
      std::copy(codes.begin(), codes.end(), target.begin() + std::ptrdiff_t((index - 1) % k * codes.size()));
    }
    for (std::uint32_t j = 0; j < k; ++j) bound += std::abs(double{ch.scales[j]}) * largest[j] * largest[k + j];
    if (!(bound <= kMaxDecodedMagnitude)) {
      throw DataError(path, fmt::format("factor channel {}", c),
                      fmt::format("decoded values could reach {:.3g}: at most 1e18 keeps every decode finite", bound));
    }
  }
}

}  // namespace btf::format
