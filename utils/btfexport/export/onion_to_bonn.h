// The Onion-Slices grid of an onionBTF or codeBTF as Bonn sampling: every (view azimuth, view
// elevation) node a view; one light set shared by every view (Bonn files and btflib allow no
// other), the grid's (alpha, beta) nodes placed at view azimuth 0. Views at another azimuth see
// those lights at other (alpha, beta) and are interpolated bilinearly in their slice.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/formats/onion_btf.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace btf::exporter {

struct BonnSampling {
  std::vector<SphericalDirection> views;   // index = azimuth index * elevations + elevation index
  std::vector<SphericalDirection> lights;  // index = alpha index * betas + beta index (above the horizon)
  // Per (view, light), view-major: four samples of the onion record (channel excluded) and their
  // bilinear weights in (alpha, beta).
  struct Taps {
    std::array<std::uint32_t, 4> sample{};
    std::array<float, 4> weight{};
  };
  std::vector<Taps> taps;
  // Lights whose (alpha, beta) at some view fell outside the grid and were clamped to its edge.
  std::uint64_t clampedTaps = 0;
};

// Throws DataError (`path`, field "discretization") for a grid without lights above the horizon
// or with alphas or betas not strictly ascending.
BonnSampling SampleOnionGrid(const std::string& path, const format::OnionDiscretization& grid);

// One texel: `record` in the onion order ([view azimuth][view elevation][alpha][beta][channel])
// to `out` in the Bonn order (view, light, channel).
void ResampleTexel(const BonnSampling& sampling, std::uint32_t channels, std::span<const float> record,
                   std::span<float> out);

}  // namespace btf::exporter
