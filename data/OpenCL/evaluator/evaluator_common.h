// Coordinate handling of the Evaluator, compiled as OpenCL C 1.2 (generated kernels) and as C++
// (the C++ decode path, importance sampling): one definition, so both paths pick the same taps.
//
// An axis is a strictly increasing list of sampled coordinates (the codeBTF's discretization).
// BtfAxisTaps returns the two samples around a coordinate and the weight of the second:
//   periodic axes (view azimuth) wrap with period 2 pi, between the last sample and the first;
//   other axes clamp to the first and last sample.
// Nearest keeps the closer sample only (weight 0, both taps equal). Non-finite input gives sample 0,
// never an index outside the axis. Texture coordinates tile or clamp over [0, 1).
// Include guards, not #pragma once: the OpenCL source loader inlines this file into kernel text.
#ifndef BTF_EVALUATOR_COMMON_H
#define BTF_EVALUATOR_COMMON_H

#ifdef __OPENCL_C_VERSION__
/* Inlined always: a call returns BtfTaps as {i64, float}, which stops PoCL's work-item loop from
   being vectorised (and PoCL's inliner leaves the larger helpers as calls). */
#define BTF_EVAL_FUNCTION static inline __attribute__((always_inline))
#define BTF_EVAL_CONSTANT __constant
/* PoCL does not unroll at program build; the fixed-step search must become straight-line code. */
#define BTF_EVAL_UNROLL _Pragma("unroll")
#define BTF_EVAL_BEGIN
#define BTF_EVAL_END
#else
#include <cmath>
#define BTF_EVAL_FUNCTION inline
#define BTF_EVAL_CONSTANT
#define BTF_EVAL_UNROLL
#define BTF_EVAL_BEGIN    \
  namespace btf::shared { \
  using std::floor;       \
  using std::atan2;       \
  using std::sqrt;        \
  using std::hypot;
#define BTF_EVAL_END }
#endif

#include "../common/onion_slices.h"

/* Interpolation modes; the numbers are part of the C API (btfcut_interpolation): never renumber. */
#define BTF_INTERP_NEAREST 0
#define BTF_INTERP_ANGULAR 1 /* 4D: the angular dimensions, 16 leaf values */
#define BTF_INTERP_FULL 2    /* 6D: angular and spatial, 64 leaf values */

#define BTF_WRAP_TILE 0
#define BTF_WRAP_CLAMP 1

#define BTF_TWO_PI_F 6.28318530717958647692f

BTF_EVAL_BEGIN

typedef struct BtfTaps {
  unsigned int i0;
  unsigned int i1;
  float w; /* weight of i1; i0 gets 1 - w */
} BtfTaps;

BTF_EVAL_FUNCTION BtfTaps BtfMakeTaps(unsigned int i0, unsigned int i1, float w) {
  BtfTaps t;
  t.i0 = i0;
  t.i1 = i1;
  t.w = w;
  return t;
}

/* Nearest keeps the tap with the larger weight; a tie (w = 0.5) goes to i1 on every path. */
BTF_EVAL_FUNCTION BtfTaps BtfNearestTaps(BtfTaps t) {
  const unsigned int i = t.w >= 0.5f ? t.i1 : t.i0;
  return BtfMakeTaps(i, i, 0.0f);
}

/* Largest i with s[i] <= c, for s[0] <= c < s[n - 1] (n >= 2): a bounded binary search. */
BTF_EVAL_FUNCTION unsigned int BtfAxisSearch(BTF_EVAL_CONSTANT const float* s, unsigned int n, float c) {
  unsigned int lo = 0u;
  unsigned int hi = n - 1u;
  while (hi - lo > 1u) {
    const unsigned int mid = (lo + hi) / 2u;
    if (s[mid] <= c) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

/* The same index without a data-dependent loop, so that a work-group vectoriser can run it.
   inverseStep > 0 (the model found the axis uniform, every sample within 1 % of a step from
   s[0] + i h, BtfAxisInverseStep): the closed-form guess (c - s[0]) / h is then off by at most one
   and one correction each way makes it exact. inverseStep == 0: a binary search over 16 fixed
   steps (n <= 65536, which the model checks) whose untaken steps are selects. Both give exactly
   BtfAxisSearch's answer, so the golden files do not see which one ran. uniform: inverseStep > 0,
   passed on its own so that a caller that knows it at compile time (the C++ batch loops) gets
   straight-line code; the kernels' inverseStep is a constant already. */
BTF_EVAL_FUNCTION unsigned int BtfAxisIndex(BTF_EVAL_CONSTANT const float* s, unsigned int n, float c, int uniform,
                                            float inverseStep) {
  unsigned int i = 0u;
  if (uniform) {
    const float guess = BtfMinF(BtfMaxF((c - s[0]) * inverseStep, 0.0f), (float)(n - 2u));
    i = (unsigned int)guess;
    i = (i > 0u && s[i] > c) ? i - 1u : i;
    i = (i + 1u <= n - 2u && s[i + 1u] <= c) ? i + 1u : i;
  } else {
    BTF_EVAL_UNROLL for (int bit = 15; bit >= 0; --bit) {
      const unsigned int step = 1u << bit;
      const unsigned int next = i + step;
      const unsigned int at = next <= n - 2u ? next : n - 2u;
      i = (next <= n - 2u && s[at] <= c) ? next : i;
    }
  }
  return i;
}

/* Taps of a coordinate, with BtfAxisIndex (see there for uniform and inverseStep). Every case is
   computed and one chosen field by field: a branch, or a select of a whole BtfTaps (an aggregate),
   keeps LLVM's loop vectoriser from running the work-item loop PoCL builds around the kernel. */
BTF_EVAL_FUNCTION BtfTaps BtfAxisTapsFlatWith(BTF_EVAL_CONSTANT const float* s, unsigned int n, float c, int periodic,
                                              int nearest, int uniform, float inverseStep) {
  if (n < 2u) return BtfMakeTaps(0u, 0u, 0.0f);
  const float first = s[0];
  const float last = s[n - 1u];
  int wrapped = 0;
  float wrapWeight = 0.0f;
  if (periodic) {
    /* Into [s0, s0 + 2 pi); NaN and infinities fail the range test below and give sample 0. */
    float r = c - first;
    r = r - BTF_TWO_PI_F * floor(r / BTF_TWO_PI_F);
    r = (r >= 0.0f && r < BTF_TWO_PI_F) ? r : 0.0f;
    c = first + r;
    wrapped = c >= last;
    const float span = first + BTF_TWO_PI_F - last;
    wrapWeight = span > 0.0f ? BtfMinF(BtfMaxF((c - last) / span, 0.0f), 1.0f) : 0.0f;
  }
  const int below = !(c > first); /* or NaN */
  const int above = c >= last;
  const float inside = (below || above) ? first : c;
  const unsigned int i = BtfAxisIndex(s, n, inside, uniform, inverseStep);
  const float w = BtfMinF(BtfMaxF((inside - s[i]) / (s[i + 1u] - s[i]), 0.0f), 1.0f);
  unsigned int i0 = below ? 0u : i;
  unsigned int i1 = below ? 0u : i + 1u;
  float weight = below ? 0.0f : w;
  i0 = above ? n - 1u : i0;
  i1 = above ? n - 1u : i1;
  weight = above ? 0.0f : weight;
  i0 = wrapped ? n - 1u : i0;
  i1 = wrapped ? 0u : i1;
  weight = wrapped ? wrapWeight : weight;
  /* BtfNearestTaps, on the fields. */
  const unsigned int closer = weight >= 0.5f ? i1 : i0;
  return BtfMakeTaps(nearest ? closer : i0, nearest ? closer : i1, nearest ? 0.0f : weight);
}

/* BtfAxisTapsFlatWith for an inverseStep known at run time only. */
BTF_EVAL_FUNCTION BtfTaps BtfAxisTapsFlat(BTF_EVAL_CONSTANT const float* s, unsigned int n, float c, int periodic,
                                          int nearest, float inverseStep) {
  return BtfAxisTapsFlatWith(s, n, c, periodic, nearest, inverseStep > 0.0f, inverseStep);
}

/* The reference form (loops and early returns); BtfAxisTapsFlat gives the same taps. */
BTF_EVAL_FUNCTION BtfTaps BtfAxisTaps(BTF_EVAL_CONSTANT const float* s, unsigned int n, float c, int periodic,
                                      int nearest) {
  BtfTaps t = BtfMakeTaps(0u, 0u, 0.0f);
  if (n < 2u) return t;
  if (periodic) {
    /* Into [s0, s0 + 2 pi); NaN and infinities fail the range test below and give sample 0. */
    float r = c - s[0];
    r = r - BTF_TWO_PI_F * floor(r / BTF_TWO_PI_F);
    if (!(r >= 0.0f && r < BTF_TWO_PI_F)) r = 0.0f;
    c = s[0] + r;
    if (c >= s[n - 1u]) {
      const float span = s[0] + BTF_TWO_PI_F - s[n - 1u];
      const float w = span > 0.0f ? BtfMinF(BtfMaxF((c - s[n - 1u]) / span, 0.0f), 1.0f) : 0.0f;
      t = BtfMakeTaps(n - 1u, 0u, w);
      return nearest ? BtfNearestTaps(t) : t;
    }
  }
  if (!(c > s[0])) return t; /* below the first sample, or NaN */
  if (c >= s[n - 1u]) return BtfMakeTaps(n - 1u, n - 1u, 0.0f);
  const unsigned int i = BtfAxisSearch(s, n, c);
  t = BtfMakeTaps(i, i + 1u, BtfMinF(BtfMaxF((c - s[i]) / (s[i + 1u] - s[i]), 0.0f), 1.0f));
  return nearest ? BtfNearestTaps(t) : t;
}

/* Texel coordinate f (texels, not yet wrapped) to a texel index in [0, size). */
BTF_EVAL_FUNCTION unsigned int BtfWrapTexel(float f, unsigned int size, int wrap) {
  const float n = (float)size;
  if (wrap == BTF_WRAP_TILE) {
    f = f - n * floor(f / n);
  } else {
    f = BtfMinF(BtfMaxF(f, 0.0f), n);
  }
  if (!(f >= 0.0f)) f = 0.0f; /* NaN, or infinities through floor */
  const unsigned int i = f >= n ? size - 1u : (unsigned int)f;
  return i < size ? i : size - 1u;
}

/* Texture coordinate u in [0, 1) over `size` texels (texel i covers [i, i + 1) / size). */
BTF_EVAL_FUNCTION BtfTaps BtfTexelTaps(float u, unsigned int size, int wrap, int bilinear) {
  const float f = u * (float)size;
  if (!bilinear) {
    const unsigned int i = BtfWrapTexel(f, size, wrap);
    return BtfMakeTaps(i, i, 0.0f);
  }
  /* Between texel centres: texel i has its centre at (i + 0.5) / size. */
  const float g = f - 0.5f;
  float base = floor(g);
  float w = g - base;
  if (!(w >= 0.0f && w <= 1.0f)) {
    base = 0.0f;
    w = 0.0f;
  }
  if (wrap == BTF_WRAP_CLAMP) {
    if (g <= 0.0f) return BtfMakeTaps(0u, 0u, 0.0f);
    if (g >= (float)size - 1.0f) return BtfMakeTaps(size - 1u, size - 1u, 0.0f);
  }
  const unsigned int i0 = BtfWrapTexel(base, size, wrap);
  const unsigned int i1 = BtfWrapTexel(base + 1.0f, size, wrap);
  return BtfMakeTaps(i0, i1, w);
}

/* BtfTexelTaps without branches on data, field by field (see BtfAxisTapsFlat): the same taps. */
BTF_EVAL_FUNCTION BtfTaps BtfTexelTapsFlat(float u, unsigned int size, int wrap, int bilinear) {
  const float f = u * (float)size;
  if (!bilinear) {
    const unsigned int i = BtfWrapTexel(f, size, wrap);
    return BtfMakeTaps(i, i, 0.0f);
  }
  const float g = f - 0.5f;
  const float floored = floor(g);
  const float fraction = g - floored;
  const int valid = fraction >= 0.0f && fraction <= 1.0f;
  const float base = valid ? floored : 0.0f;
  const float w = valid ? fraction : 0.0f;
  const int low = wrap == BTF_WRAP_CLAMP && g <= 0.0f;
  const int high = wrap == BTF_WRAP_CLAMP && !low && g >= (float)size - 1.0f;
  const unsigned int i0 = BtfWrapTexel(base, size, wrap);
  const unsigned int i1 = BtfWrapTexel(base + 1.0f, size, wrap);
  return BtfMakeTaps(low ? 0u : (high ? size - 1u : i0), low ? 0u : (high ? size - 1u : i1), (low || high) ? 0.0f : w);
}

/* Azimuth (from +x towards +y, 0 where undefined) and elevation (from +z) of a view vector. */
BTF_EVAL_FUNCTION float BtfVectorAzimuth(float x, float y) {
  if (x == 0.0f && y == 0.0f) return 0.0f;
  const float a = atan2(y, x);
  return a < 0.0f ? a + BTF_TWO_PI_F : a;
}

BTF_EVAL_FUNCTION float BtfVectorElevation(float x, float y, float z) { return atan2(hypot(x, y), z); }

/* The same two with the fast arctangent of common/onion_slices.h (the vectorised kernels). */
BTF_EVAL_FUNCTION float BtfVectorAzimuthFast(float x, float y) {
  const float a = BtfFastAtan2F(y, x);
  return (x == 0.0f && y == 0.0f) ? 0.0f : (a < 0.0f ? a + BTF_TWO_PI_F : a);
}

BTF_EVAL_FUNCTION float BtfVectorElevationFast(float x, float y, float z) {
  /* Divided by the largest component first, so that the squares cannot overflow. */
  const float m = BtfMaxF(BtfMaxF(BtfFastAbsF(x), BtfFastAbsF(y)), BtfFastAbsF(z));
  const float inv = m > 0.0f ? 1.0f / m : 1.0f;
  const float sx = x * inv, sy = y * inv;
  return BtfFastAtan2F(sqrt(sx * sx + sy * sy), z * inv);
}

BTF_EVAL_END

#endif /* BTF_EVALUATOR_COMMON_H */
