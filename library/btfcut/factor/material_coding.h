// A whole material through the factor stage: its channels taken to the colour domain, each coded
// by transform_coding.h at one step (Y's; Cb and Cr at steps that give each the same RGB error per
// unit of step). What the Compressor's factor mode and the benchmarks call; decoders never do.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/factor/coded_channel.h"
#include "btfcut/factor/transform_coding.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::factor {

// YCbCr for LDR RGB, YCbCr of square roots for HDR RGB, identity for anything else.
ColourDomain DefaultColourDomain(const MaterialInfo& material);
// "auto" (DefaultColourDomain), "identity", "ycbcr", "sqrt-ycbcr"; UsageError otherwise.
ColourDomain ParseColourDomain(const std::string& name, const MaterialInfo& material);

// Each coded channel's step relative to the first's: 1 for identity; for YCbCr the ratio of Y's
// to each channel's column norm of the inverse matrix (derived from BtfYCbCrToRgb), so that one unit of step
// costs the same squared RGB error in every channel (the prototype's step_scale).
std::vector<double> StepScales(ColourDomain domain, std::uint32_t channels);

// values: texels x samples x channels (the onionBTF's linear values, texel-major). `options.step`
// is the first channel's step. Throws btf::Error (UsageError) for a size that does not match or a
// value that is not finite.
FactorCode EncodeMaterial(std::span<const float> values, std::uint32_t texels, std::uint32_t samples,
                          std::uint32_t channels, ColourDomain domain, const TransformCodingOptions& options);

}  // namespace btf::factor
