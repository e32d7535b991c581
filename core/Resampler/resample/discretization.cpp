// Coordinate lists of the Onion-Slices grid. End points are included (closed ranges) except the
// view azimuth, which is periodic: sampling 2 pi as well would store the 0 row twice.
#include "resample/discretization.h"

#include "btfcut/errors.h"
#include "btfcut/geometry/coordinates.h"

namespace btf::resample {
namespace {

// n values evenly over [lo, hi]; a single value sits at the middle (0 for the symmetric ranges,
// lo for view elevation where only the normal makes sense).
std::vector<double> Even(unsigned n, double lo, double hi, double single) {
  std::vector<double> values(n);
  if (n == 1) {
    values[0] = single;
    return values;
  }
  for (unsigned i = 0; i < n; ++i) values[i] = lo + (hi - lo) * static_cast<double>(i) / (n - 1);
  values.back() = hi;  // exact end point, whatever the rounding of the division
  return values;
}

void CheckCount(const char* name, unsigned n) {
  if (n == 0 || n > 4096) throw Error(fmt::format("discretization: {} = {} is outside 1..4096", name, n));
}

void CheckAngle(const char* name, double value, double hi) {
  if (!(value > 0.0 && value <= hi + 1e-12))
    throw Error(fmt::format("discretization: {} = {} rad is outside (0, {}]", name, value, hi));
}

}  // namespace

format::OnionDiscretization MakeDiscretization(const DiscretizationParams& params) {
  CheckCount("viewAzimuths", params.viewAzimuths);
  CheckCount("viewElevations", params.viewElevations);
  CheckCount("alphas", params.alphas);
  CheckCount("betas", params.betas);
  CheckAngle("maxViewElevation", params.maxViewElevation, geometry::kHalfPi);
  CheckAngle("maxAlpha", params.maxAlpha, geometry::kHalfPi);
  CheckAngle("maxBeta", params.maxBeta, geometry::kHalfPi);
  format::OnionDiscretization d;
  d.viewAzimuths.resize(params.viewAzimuths);
  for (unsigned i = 0; i < params.viewAzimuths; ++i)
    d.viewAzimuths[i] = geometry::kTwoPi * static_cast<double>(i) / params.viewAzimuths;
  d.viewElevations = Even(params.viewElevations, 0.0, params.maxViewElevation, 0.0);
  d.alphas = Even(params.alphas, -params.maxAlpha, params.maxAlpha, 0.0);
  d.betas = Even(params.betas, -params.maxBeta, params.maxBeta, 0.0);
  return d;
}

}  // namespace btf::resample
