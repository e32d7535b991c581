// The taps of the C++ paths' queries, from the records the API takes (6 floats: x, y, view
// azimuth and elevation, light azimuth and elevation; or 8: x, y, view xyz, light xyz). Both C++
// paths and the generated OpenCL kernels use the same straight-line conversions (the fast
// Onion-Slices functions of common/onion_slices.h, whose error against the exact float forms is
// 3e-7 rad, and taps equal to the flat ones), so the C++ and the OpenCL path index with the same taps and
// weights, bit for bit. The batch form runs each step as a loop over arrays, which GCC vectorises
// (the angular taps written as vector code: axis_taps_batch.h).
#pragma once

#include "model.h"

#include <cstddef>

namespace btf::eval {

// Floats per query record: x, y, then view and light as two angles each, or as two vectors.
constexpr std::size_t RecordFloats(bool cartesian) { return cartesian ? 8 : 6; }

// One query (the decode reference's path, Options::cpuReferencePath).
Coords QueryCoords(const Model& m, const float* record, bool cartesian, int interpolation, int wrap);

// n <= kQueryBatch queries of records, in order, into out[0..n): the same taps as QueryCoords.
inline constexpr std::size_t kQueryBatch = 64;
void QueryCoordsBatch(const Model& m, const float* records, std::size_t n, bool cartesian, int interpolation, int wrap,
                      Coords* out);

}  // namespace btf::eval
