// The space in which measured samples and resampling queries are compared: view and light unit
// vectors side by side (6D), each part weighted, so the azimuth seam needs no special case.
#pragma once

#include "btfcut/geometry/coordinates.h"

#include <array>

namespace btf::resample {

inline constexpr int kFeatureDim = 6;  // == BTF_RBF_DIM of data/OpenCL/resampler/rbf_system.h
using Feature = std::array<double, kFeatureDim>;

// Euclidean distance of features = sqrt(wV^2 |v1 - v2|^2 + wL^2 |l1 - l2|^2), chord lengths of unit
// vectors: continuous across azimuth 0 = 2 pi and at the pole, where azimuths are meaningless.
struct SampleSpace {
  double viewWeight = 1.0;
  double lightWeight = 1.0;
};

Feature Embed(const SampleSpace& space, const geometry::Spherical& view, const geometry::Spherical& light);

}  // namespace btf::resample
