// Bonn views and lights from an Onion-Slices grid, and the per-view bilinear taps into a record.
#include "export/onion_to_bonn.h"

#include "btfcut/errors.h"
#include "btfcut/geometry/onion_slices.h"

#include <algorithm>
#include <cmath>

namespace btf::exporter {
namespace {

// A light at alpha = +-pi/2 lies on the horizon; rounding may put it a hair beyond.
constexpr double kHorizonSlack = 1e-9;

void CheckAscending(const std::string& path, const std::vector<double>& values, const char* name) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > values[i - 1])) {
      throw DataError(path, "discretization",
                      fmt::format("{} {} ({}) does not follow {} ({}): the grid must ascend", name, i, values[i], i - 1,
                                  values[i - 1]));
    }
  }
}

// The interval of `grid` holding `value` and the weight of its upper end; clamped at the ends.
struct Bracket {
  std::uint32_t lower = 0, upper = 0;
  double t = 0;
  bool clamped = false;
};
Bracket Locate(const std::vector<double>& grid, double value) {
  // 1e-9 rad: a light placed on a node and rotated back by the same azimuth lands within rounding.
  constexpr double kOnNode = 1e-9;
  const auto last = static_cast<std::uint32_t>(grid.size() - 1);
  if (value <= grid.front()) return {0, 0, 0, value < grid.front() - kOnNode};
  if (value >= grid.back()) return {last, last, 0, value > grid.back() + kOnNode};
  const auto upper = static_cast<std::uint32_t>(std::upper_bound(grid.begin(), grid.end(), value) - grid.begin());
  const double t = (value - grid[upper - 1]) / (grid[upper] - grid[upper - 1]);
  return {upper - 1, upper, t, false};
}

}  // namespace

BonnSampling SampleOnionGrid(const std::string& path, const format::OnionDiscretization& grid) {
  CheckAscending(path, grid.alphas, "alpha");
  CheckAscending(path, grid.betas, "beta");
  BonnSampling s;
  for (double azimuth : grid.viewAzimuths)
    for (double elevation : grid.viewElevations) s.views.push_back({elevation, azimuth});
  std::vector<std::array<std::uint32_t, 2>> lightNodes;
  for (std::uint32_t a = 0; a < grid.alphas.size(); ++a) {
    if (std::abs(grid.alphas[a]) > geometry::kHalfPi + kHorizonSlack) continue;  // below the horizon
    for (std::uint32_t b = 0; b < grid.betas.size(); ++b) {
      geometry::Spherical light = geometry::OnionSlicesToSpherical(0.0, {grid.alphas[a], grid.betas[b]});
      light.elevation = std::min(light.elevation, geometry::kHalfPi);
      s.lights.push_back(light);
      lightNodes.push_back({a, b});
    }
  }
  if (s.lights.empty()) {
    throw DataError(path, "discretization", "has no alpha within [-90, 90] degrees: no light lies above the horizon");
  }
  const std::uint64_t betas = grid.betas.size(), alphas = grid.alphas.size();
  const std::uint64_t perView = alphas * betas;
  s.taps.reserve(s.views.size() * s.lights.size());
  for (std::uint64_t v = 0; v < s.views.size(); ++v) {
    const double viewAzimuth = s.views[v].azimuth;
    for (std::size_t l = 0; l < s.lights.size(); ++l) {
      const geometry::OnionSlices at = geometry::SphericalToOnionSlices(viewAzimuth, s.lights[l]);
      const Bracket a = Locate(grid.alphas, at.alpha), b = Locate(grid.betas, at.beta);
      s.clampedTaps += (a.clamped || b.clamped) ? 1 : 0;
      BonnSampling::Taps taps;
      const std::uint32_t as[2] = {a.lower, a.upper}, bs[2] = {b.lower, b.upper};
      const double aw[2] = {1 - a.t, a.t}, bw[2] = {1 - b.t, b.t};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          taps.sample[static_cast<std::size_t>(i * 2 + j)] =
              static_cast<std::uint32_t>(v * perView + std::uint64_t{as[i]} * betas + bs[j]);
          taps.weight[static_cast<std::size_t>(i * 2 + j)] = static_cast<float>(aw[i] * bw[j]);
        }
      s.taps.push_back(taps);
    }
  }
  return s;
}

void ResampleTexel(const BonnSampling& sampling, std::uint32_t channels, std::span<const float> record,
                   std::span<float> out) {
  BTF_CHECK_EQ(out.size(), sampling.taps.size() * channels);
  for (std::size_t d = 0; d < sampling.taps.size(); ++d) {
    const BonnSampling::Taps& taps = sampling.taps[d];
    for (std::uint32_t c = 0; c < channels; ++c) {
      float value = 0;
      for (std::size_t i = 0; i < 4; ++i)
        value += taps.weight[i] * record[std::uint64_t{taps.sample[i]} * channels + c];
      out[d * channels + c] = value;
    }
  }
}

}  // namespace btf::exporter
