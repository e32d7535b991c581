/* The Evaluator's OpenCL path for a factor-coded codeBTF (version 4, codec 1; issue 11): the
   arithmetic of factor::FactorDecoder (library/btfcut/factor/factor_decoder.cpp) per work-item,
   one query each. The host's prelude specialises it to the file:
     BTF_FACTOR_CHANNELS   channels of the material (private arrays)
     BTF_FACTOR_COLUMNS    columns of a basis and of a weights row (every channel's, padded)
     BTF_FACTOR_FIRST      the channels' first columns and the end, comma-separated
     BTF_FACTOR_DOMAIN     0 identity, 1 YCbCr, 2 YCbCr of signed square roots
     BTF_FACTOR_CODE       the basis codes' type: char, short or float
   The corners are blended in the same order as the C++ path (as values in the square-root domain,
   which is not linear; as basis rows otherwise); the weighing sums each channel's
   columns in column order (the C++ path in 8 lanes), so the two agree to float rounding, not bit
   for bit (tests/components/evaluator/factor_material_test.cpp states the tolerance). */
#include "../common/color_transforms.h"
#include "evaluator_common.h"

#ifndef BTF_FACTOR_CHANNELS
#error "BTF_FACTOR_CHANNELS must be defined by the host"
#endif

__constant uint kFactorFirst[BTF_FACTOR_CHANNELS + 1] = {BTF_FACTOR_FIRST};

/* One texel's channels from the blended basis row, back in the material's channels. */
static inline __attribute__((always_inline)) void FactorTexel(const float* blend, __global const float* weights,
                                                              __constant float* offsets, float* out) {
  for (uint c = 0u; c < BTF_FACTOR_CHANNELS; ++c) {
    float v = offsets[c];
    for (uint k = kFactorFirst[c]; k < kFactorFirst[c + 1u]; ++k) v = v + weights[k] * blend[k];
    out[c] = v;
  }
#if BTF_FACTOR_DOMAIN != 0
  const BtfColor3 rgb = BtfYCbCrToRgb(BtfMakeColor3(out[0], out[1], out[2]));
  out[0] = rgb.c0;
  out[1] = rgb.c1;
  out[2] = rgb.c2;
#if BTF_FACTOR_DOMAIN == 2
  for (uint c = 0u; c < 3u; ++c) out[c] = out[c] * fabs(out[c]);
#endif
#endif
}

/* One texel's value blended over the corners as values (the square-root domain, which is not linear:
   each corner decoded to the material's channels first, as factor::FactorDecoder does). */
static inline __attribute__((always_inline)) void FactorTexelOfCorners(__global const BTF_FACTOR_CODE* basis,
                                                                       const uint* samples, const float* w,
                                                                       uint corners, __global const float* weights,
                                                                       __constant float* offsets, float* out) {
  float row[BTF_FACTOR_COLUMNS];
  float value[BTF_FACTOR_CHANNELS];
  for (uint c = 0u; c < BTF_FACTOR_CHANNELS; ++c) out[c] = 0.0f;
  for (uint corner = 0u; corner < corners; ++corner) {
    __global const BTF_FACTOR_CODE* codes = basis + (ulong)samples[corner] * BTF_FACTOR_COLUMNS;
    for (uint k = 0u; k < BTF_FACTOR_COLUMNS; ++k) row[k] = (float)codes[k];
    FactorTexel(row, weights, offsets, value);
    for (uint c = 0u; c < BTF_FACTOR_CHANNELS; ++c) out[c] = out[c] + w[corner] * value[c];
  }
}

/* The query at texture coordinates (x, y), view (azimuth, elevation) and the light's slices. */
static inline __attribute__((always_inline)) void FactorQuery(
    __global const BTF_FACTOR_CODE* basis, __global const float* weights, __constant float* offsets,
    __constant float* axes, uint4 counts, float4 inverseSteps, uint width, uint height, float x, float y,
    float viewAzimuth, float viewElevation, BtfOnionSlicesF light, int interpolation, int wrap, float* out) {
  const int nearest = interpolation == BTF_INTERP_NEAREST;
  const int full = interpolation == BTF_INTERP_FULL;
  const BtfTaps tx = BtfTexelTapsFlat(x, width, wrap, full);
  const BtfTaps ty = BtfTexelTapsFlat(y, height, wrap, full);
  const uint n[4] = {counts.x, counts.y, counts.z, counts.w};
  const float inverse[4] = {inverseSteps.x, inverseSteps.y, inverseSteps.z, inverseSteps.w};
  const float coordinates[4] = {viewAzimuth, viewElevation, light.alpha, light.beta};
  BtfTaps d[4];
  uint offset = 0u;
  for (uint j = 0u; j < 4u; ++j) {
    d[j] = BtfAxisTapsFlat(axes + offset, n[j], coordinates[j], j == 0u, nearest, inverse[j]);
    offset += n[j];
  }
  const uint corners = nearest ? 1u : 16u;
  uint samples[16];
  float w[16];
  for (uint corner = 0u; corner < corners; ++corner) {
    float weight = 1.0f;
    uint s = 0u;
    for (uint j = 0u; j < 4u; ++j) {
      const uint upper = (corner >> j) & 1u;
      s = s * n[j] + (upper ? d[j].i1 : d[j].i0);
      if (!nearest) weight = weight * (upper ? d[j].w : 1.0f - d[j].w);
    }
    samples[corner] = s;
    w[corner] = weight;
  }
  __global const float* w00 = weights + (ulong)(ty.i0 * width + tx.i0) * BTF_FACTOR_COLUMNS;
  __global const float* w01 = weights + (ulong)(ty.i0 * width + tx.i1) * BTF_FACTOR_COLUMNS;
  __global const float* w10 = weights + (ulong)(ty.i1 * width + tx.i0) * BTF_FACTOR_COLUMNS;
  __global const float* w11 = weights + (ulong)(ty.i1 * width + tx.i1) * BTF_FACTOR_COLUMNS;
  float b[BTF_FACTOR_CHANNELS], e[BTF_FACTOR_CHANNELS], f[BTF_FACTOR_CHANNELS];
#if BTF_FACTOR_DOMAIN == 2
  if (!nearest) {
    FactorTexelOfCorners(basis, samples, w, corners, w00, offsets, out);
    if (!full) return;
    FactorTexelOfCorners(basis, samples, w, corners, w01, offsets, b);
    FactorTexelOfCorners(basis, samples, w, corners, w10, offsets, e);
    FactorTexelOfCorners(basis, samples, w, corners, w11, offsets, f);
  } else
#endif
  {
    float blend[BTF_FACTOR_COLUMNS];
    for (uint k = 0u; k < BTF_FACTOR_COLUMNS; ++k) blend[k] = 0.0f;
    for (uint corner = 0u; corner < corners; ++corner) {
      __global const BTF_FACTOR_CODE* row = basis + (ulong)samples[corner] * BTF_FACTOR_COLUMNS;
      for (uint k = 0u; k < BTF_FACTOR_COLUMNS; ++k) blend[k] = blend[k] + w[corner] * (float)row[k];
    }
    FactorTexel(blend, w00, offsets, out);
    if (!full) return;
    FactorTexel(blend, w01, offsets, b);
    FactorTexel(blend, w10, offsets, e);
    FactorTexel(blend, w11, offsets, f);
  }
  for (uint c = 0u; c < BTF_FACTOR_CHANNELS; ++c) {
    const float top = out[c] + tx.w * (b[c] - out[c]);
    const float bottom = e[c] + tx.w * (f[c] - e[c]);
    out[c] = top + ty.w * (bottom - top);
  }
}

/* queries: count x 6 floats (the Evaluator's Query); out: count x channels, channel fastest. */
__kernel void FactorEvaluate(__global const BTF_FACTOR_CODE* basis, __global const float* weights,
                             __constant float* offsets, __constant float* axes, const uint4 counts,
                             const float4 inverseSteps, const uint width, const uint height,
                             __global const float* queries, const uint count, const int interpolation, const int wrap,
                             __global float* out) {
  const size_t gid = get_global_id(0);
  if (gid >= count) return; /* the global size is rounded up to a multiple of the work-group size */
  __global const float* q = queries + gid * 6u;
  const BtfOnionSlicesF light = BtfSphericalToOnionSlicesFastF(q[2], q[5], q[4]);
  float values[BTF_FACTOR_CHANNELS];
  FactorQuery(basis, weights, offsets, axes, counts, inverseSteps, width, height, q[0], q[1], q[2], q[3], light,
              interpolation, wrap, values);
  for (uint c = 0u; c < BTF_FACTOR_CHANNELS; ++c) out[gid * BTF_FACTOR_CHANNELS + c] = values[c];
}

/* queries: count x 8 floats (the Evaluator's CartesianQuery: x, y, view xyz, light xyz). */
__kernel void FactorEvaluateCartesian(__global const BTF_FACTOR_CODE* basis, __global const float* weights,
                                      __constant float* offsets, __constant float* axes, const uint4 counts,
                                      const float4 inverseSteps, const uint width, const uint height,
                                      __global const float* queries, const uint count, const int interpolation,
                                      const int wrap, __global float* out) {
  const size_t gid = get_global_id(0);
  if (gid >= count) return;
  __global const float* r = queries + gid * 8u;
  const float viewAzimuth = BtfVectorAzimuthFast(r[2], r[3]);
  const float viewElevation = BtfVectorElevationFast(r[2], r[3], r[4]);
  BtfDirectionF light;
  light.x = r[5];
  light.y = r[6];
  light.z = r[7];
  const BtfOnionSlicesF slices = BtfLightToOnionSlicesFastF(viewAzimuth, light);
  float values[BTF_FACTOR_CHANNELS];
  FactorQuery(basis, weights, offsets, axes, counts, inverseSteps, width, height, r[0], r[1], viewAzimuth,
              viewElevation, slices, interpolation, wrap, values);
  for (uint c = 0u; c < BTF_FACTOR_CHANNELS; ++c) out[gid * BTF_FACTOR_CHANNELS + c] = values[c];
}
