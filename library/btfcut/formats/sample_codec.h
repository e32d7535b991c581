// Conversion between stored samples (u8 with a transfer function, f16, f32) and linear floats.
// Shared by every format so that each one decodes the same way.
#pragma once

#include "btfcut/btf/material_info.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace btf::format {

// `in` holds out.size() samples in `encoding`.
void DecodeToLinear(const SampleEncoding& encoding, std::span<const std::byte> in, std::span<float> out);
// Readers of stored float samples call this on what they decoded: a NaN or infinity in a file
// (f16 and f32 can hold them; our writers refuse them) becomes a DataError naming the texel and
// sample, so it never reaches a resampler or compressor. The index of the first one, if any.
std::optional<std::size_t> FirstNonFinite(std::span<const float> values);
// Encodes linear values; u8 applies the transfer function, rounds and clamps to [0, 255]; f16
// clamps to the finite half range (±65504). Throws btf::Error on NaN or infinity, naming the index.
void EncodeFromLinear(const SampleEncoding& encoding, std::span<const float> in, std::span<std::byte> out);

// The linear value of an 8-bit code under a transfer function.
float LinearFromCode(const SampleEncoding& encoding, unsigned code);

}  // namespace btf::format
