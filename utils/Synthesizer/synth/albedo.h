// Spatially varying diffuse albedo of a material: one value per texel and channel, baked once.
// Patterns: constant, value noise, weave, tiles, or an image file (tiled over the material).
#pragma once

#include "synth/material.h"

#include <vector>

namespace btf::synth {

// width*height*channels linear albedos, interleaved, row-major. Reads the image file for
// Pattern::kImage (btf::image::ReadFloat); its channel count must be 1 or the material's.
std::vector<float> BakeAlbedo(const Material& material);

}  // namespace btf::synth
