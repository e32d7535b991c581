// An onionBTF whose texels are rotated and mirrored copies of a few anisotropic angular functions,
// so that the modifiers' tests know which symmetry (compress/modifiers.h) each texel holds.
#pragma once

#include "btfcut/mlvq/symmetry.h"
#include "test_data.h"

#include <string>
#include <vector>

namespace btf::test {

struct RotatedOnion {
  SyntheticOnion onion;
  std::vector<std::uint32_t> kinds;        // per texel: which base function
  std::vector<mlvq::Symmetry> symmetries;  // per texel: the base function read through this
};

// width x height texels, 3 channels; texels 0..kinds-1 hold the base functions as they are (fixed
// seed, values 0.05..0.95, no symmetry of their own), every later texel one of them through a
// rotation and/or mirror. `azimuthJitter` moves view azimuth 1 off the uniform grid (bad inputs).
// With `mirrorPairs` each base function's odd view azimuths are the alpha-mirrors of the even
// ones before them, and within those its odd view elevations of the even ones: sub-blocks that
// match mirrored at depths 1 and 2.
RotatedOnion WriteRotatedOnion(const std::string& path, std::uint32_t width, std::uint32_t height,
                               const std::uint32_t (&counts)[4], std::uint32_t kinds, double azimuthJitter = 0,
                               bool mirrorPairs = false);

}  // namespace btf::test
