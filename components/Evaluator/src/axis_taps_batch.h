// The flat taps of one angular axis for a batch of coordinates, eight at a time in vector
// registers (GCC vector extensions): the taps of BtfAxisTapsFlatWith (evaluator_common.h), bit for
// bit, which GCC does not vectorise on its own (its axis loads are conditional after PRE and might
// alias the tap stores; docs/evaluator.md, session 11).
#pragma once

#include <cstddef>
#include <cstdint>

namespace btf::eval {

inline constexpr std::size_t kAxisTapLanes = 8;

// n: a multiple of kAxisTapLanes. axis: `count` increasing samples; inverseStep > 0: the axis is
// uniform (BtfAxisInverseStep). Writes the taps of c[q] to i0[q], i1[q], w[q].
void AxisTapsBatch(const float* axis, std::uint32_t count, const float* c, std::size_t n, int periodic, int nearest,
                   float inverseStep, std::uint32_t* i0, std::uint32_t* i1, float* w);

}  // namespace btf::eval
