// Each step is BtfAxisTapsFlatWith's, in its order, on eight lanes: the same IEEE operations give
// the same bits (no FMA in either build of the clones), the selects are its selects, and floor is
// exact (below). The binary search skips the steps wider than the axis, which never move the index.
#include "axis_taps_batch.h"

#include "btfcut/util/target_clones.h"
#include "evaluator/evaluator_common.h"

// The helpers below take and return 32-byte vectors; all are inlined into the clones, so no
// call ever passes one (GCC warns that the default clone's ABI for them would differ from AVX's).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace btf::eval {

namespace {

using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
using U8 = std::uint32_t __attribute__((vector_size(32)));
static_assert(sizeof(F8) / sizeof(float) == kAxisTapLanes);

#define BTFCUT_INLINE inline __attribute__((always_inline))

BTFCUT_INLINE F8 Splat(float x) { return F8{} + x; }
BTFCUT_INLINE U8 Splat(std::uint32_t x) { return U8{} + x; }

// BtfMaxF / BtfMinF: the selects of fmaxf / fminf.
BTFCUT_INLINE F8 Max(F8 x, F8 y) { return ((x >= y) | (y != y)) ? x : y; }
BTFCUT_INLINE F8 Min(F8 x, F8 y) { return ((x <= y) | (y != y)) ? x : y; }

// floor, exactly: below 2^23 in magnitude by truncation and a correction; from there on (and for
// zeros, infinities and NaN) every float is its own floor.
BTFCUT_INLINE F8 Floor(F8 x) {
  const F8 magnitude = x < 0.0f ? -x : x;
  const F8 truncated = __builtin_convertvector(__builtin_convertvector(x, I8), F8);
  const F8 down = truncated > x ? truncated - 1.0f : truncated;
  return ((magnitude < 8388608.0f) & (x != 0.0f)) ? down : x;
}

BTFCUT_INLINE F8 Gather(const float* s, U8 i) {
  F8 v;
  for (std::size_t k = 0; k < kAxisTapLanes; ++k) v[k] = s[i[k]];
  return v;
}

// BtfAxisIndex.
BTFCUT_INLINE U8 Index(const float* s, std::uint32_t n, F8 c, bool uniform, float inverseStep) {
  const std::uint32_t lastStart = n - 2u;
  if (uniform) {
    const F8 guess = Min(Max((c - s[0]) * inverseStep, Splat(0.0f)), Splat(static_cast<float>(lastStart)));
    U8 i = __builtin_convertvector(__builtin_convertvector(guess, I8), U8);  // guess is in [0, n - 2]
    i = ((i > 0u) & (Gather(s, i) > c)) ? i - 1u : i;
    i = ((i + 1u <= lastStart) & (Gather(s, i + 1u) <= c)) ? i + 1u : i;
    return i;
  }
  U8 i = Splat(0u);
  for (int bit = 15; bit >= 0; --bit) {
    const std::uint32_t step = 1u << bit;
    if (step > lastStart) continue;  // next = i + step > n - 2 for every lane: i stays
    const U8 next = i + step;
    const I8 inRange = next <= lastStart;
    const U8 at = inRange ? next : Splat(lastStart);
    i = (inRange & (Gather(s, at) <= c)) ? next : i;
  }
  return i;
}

// One call's arguments (AxisTapsBatch's).
struct TapJob {
  const float* s;
  std::uint32_t n;
  const float* in;
  std::size_t count;
  float inverseStep;
  std::uint32_t* i0Out;
  std::uint32_t* i1Out;
  float* wOut;
};

template <bool periodic, bool nearest, bool uniform>
BTFCUT_INLINE void Taps(const TapJob& job) {
  const auto [s, n, in, count, inverseStep, i0Out, i1Out, wOut] = job;
  const float first = s[0];
  const float last = s[n - 1u];
  const float twoPi = BTF_TWO_PI_F;
  const float span = first + twoPi - last;
  for (std::size_t at = 0; at < count; at += kAxisTapLanes) {
    F8 c;
    __builtin_memcpy(&c, in + at, sizeof c);
    I8 wrapped = I8{} + 0;
    F8 wrapWeight = Splat(0.0f);
    if constexpr (periodic) {
      F8 r = c - first;
      r = r - twoPi * Floor(r / twoPi);
      r = ((r >= 0.0f) & (r < twoPi)) ? r : Splat(0.0f);
      c = first + r;
      wrapped = c >= last;
      if (span > 0.0f) wrapWeight = Min(Max((c - last) / span, Splat(0.0f)), Splat(1.0f));
    }
    const I8 below = ~(c > first); /* or NaN */
    const I8 above = c >= last;
    const F8 inside = (below | above) ? Splat(first) : c;
    const U8 i = Index(s, n, inside, uniform, inverseStep);
    const F8 lower = Gather(s, i);
    const F8 w = Min(Max((inside - lower) / (Gather(s, i + 1u) - lower), Splat(0.0f)), Splat(1.0f));
    const U8 zero = Splat(0u), lastIndex = Splat(n - 1u);
    U8 i0 = below ? zero : i;
    U8 i1 = below ? zero : i + 1u;
    F8 weight = below ? Splat(0.0f) : w;
    i0 = above ? lastIndex : i0;
    i1 = above ? lastIndex : i1;
    weight = above ? Splat(0.0f) : weight;
    i0 = wrapped ? lastIndex : i0;
    i1 = wrapped ? zero : i1;
    weight = wrapped ? wrapWeight : weight;
    if constexpr (nearest) {
      const U8 closer = weight >= 0.5f ? i1 : i0;
      i0 = closer;
      i1 = closer;
      weight = Splat(0.0f);
    }
    __builtin_memcpy(i0Out + at, &i0, sizeof i0);
    __builtin_memcpy(i1Out + at, &i1, sizeof i1);
    __builtin_memcpy(wOut + at, &weight, sizeof weight);
  }
}

template <bool periodic, bool nearest>
BTFCUT_INLINE void WithUniform(const TapJob& job) {
  job.inverseStep > 0.0f ? Taps<periodic, nearest, true>(job) : Taps<periodic, nearest, false>(job);
}

template <bool periodic>
BTFCUT_INLINE void WithNearest(const TapJob& job, int nearest) {
  nearest ? WithUniform<periodic, true>(job) : WithUniform<periodic, false>(job);
}

}  // namespace

BTFCUT_AVX2_CLONES void AxisTapsBatch(const float* axis, std::uint32_t count, const float* c, std::size_t n,
                                      int periodic, int nearest, float inverseStep, std::uint32_t* i0,
                                      std::uint32_t* i1, float* w) {
  if (count < 2) {
    for (std::size_t q = 0; q < n; ++q) {
      i0[q] = i1[q] = 0;
      w[q] = 0.0f;
    }
    return;
  }
  // Every flag combination its own straight-line loop (the flags become template arguments).
  const TapJob job{axis, count, c, n, inverseStep, i0, i1, w};
  periodic ? WithNearest<true>(job, nearest) : WithNearest<false>(job, nearest);
}

}  // namespace btf::eval
