// Sample conversions. u8 decoding uses a 256-entry table per encoding; f16 goes through Imath.
#include "btfcut/formats/sample_codec.h"

#include "btfcut/errors.h"

#include <Imath/half.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace btf::format {
namespace {

float ApplyInverseTransfer(const SampleEncoding& encoding, float encoded) {  // encoded in [0,1] -> linear
  switch (encoding.transfer) {
    case Transfer::kLinear:
      return encoded;
    case Transfer::kGamma:
      return std::pow(encoded, encoding.gamma);
    case Transfer::kSrgb:
      return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
  }
  return encoded;
}

float ApplyTransfer(const SampleEncoding& encoding, float linear) {  // linear -> encoded in [0,1]
  linear = std::clamp(linear, 0.0f, 1.0f);
  switch (encoding.transfer) {
    case Transfer::kLinear:
      return linear;
    case Transfer::kGamma:
      return std::pow(linear, 1.0f / encoding.gamma);
    case Transfer::kSrgb:
      return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  }
  return linear;
}

std::array<float, 256> Table(const SampleEncoding& encoding) {
  std::array<float, 256> table{};
  for (unsigned code = 0; code < 256; ++code)
    table[code] = ApplyInverseTransfer(encoding, static_cast<float>(code) / 255.0f);
  return table;
}

}  // namespace

float LinearFromCode(const SampleEncoding& encoding, unsigned code) {
  return ApplyInverseTransfer(encoding, static_cast<float>(code) / 255.0f);
}

void DecodeToLinear(const SampleEncoding& encoding, std::span<const std::byte> in, std::span<float> out) {
  if (in.size() != out.size() * BytesPerSample(encoding.type)) throw InternalError("DecodeToLinear: size mismatch");
  switch (encoding.type) {
    case SampleType::kU8: {
      const std::array<float, 256> table = Table(encoding);
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = table[static_cast<unsigned char>(in[i])];
      break;
    }
    case SampleType::kF16:
      for (std::size_t i = 0; i < out.size(); ++i) {
        Imath::half h;
        std::uint16_t bits;
        std::memcpy(&bits, in.data() + 2 * i, 2);
        h.setBits(bits);
        out[i] = static_cast<float>(h);
      }
      break;
    case SampleType::kF32:
      std::memcpy(out.data(), in.data(), in.size());
      break;
  }
}

void EncodeFromLinear(const SampleEncoding& encoding, std::span<const float> in, std::span<std::byte> out) {
  if (out.size() != in.size() * BytesPerSample(encoding.type)) throw InternalError("EncodeFromLinear: size mismatch");
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!std::isfinite(in[i])) throw Error(fmt::format("sample {} is not a finite number ({})", i, in[i]));
  }
  switch (encoding.type) {
    case SampleType::kU8:
      for (std::size_t i = 0; i < in.size(); ++i) {
        out[i] = static_cast<std::byte>(std::lround(ApplyTransfer(encoding, in[i]) * 255.0f));
      }
      break;
    case SampleType::kF16:
      for (std::size_t i = 0; i < in.size(); ++i) {
        const Imath::half h(std::clamp(in[i], -65504.0f, 65504.0f));
        const std::uint16_t bits = h.bits();
        std::memcpy(out.data() + 2 * i, &bits, 2);
      }
      break;
    case SampleType::kF32:
      std::memcpy(out.data(), in.data(), out.size());
      break;
  }
}

std::optional<std::size_t> FirstNonFinite(std::span<const float> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return i;
  }
  return std::nullopt;
}

}  // namespace btf::format
