/* The Evaluator's OpenCL path for a factor-coded codeBTF (version 4, codec 1; issue 11): the
   arithmetic of factor::FactorDecoder (library/btfcut/factor/factor_decoder.cpp) per work-item,
   one query each. The host's prelude specialises it to the file:
     BTF_FACTOR_CHANNELS   channels of the material (private arrays)
     BTF_FACTOR_COLUMNS    columns of a basis and of a weights row (every channel's, padded)
     BTF_FACTOR_FIRST      the channels' first columns and the end, comma-separated
     BTF_FACTOR_DOMAIN     0 identity, 1 YCbCr, 2 YCbCr of signed square roots
     BTF_FACTOR_CODE       the basis codes' type: char, short or float
   The corners are blended in the same order as the C++ path; the weighing sums each channel's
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
  float blend[BTF_FACTOR_COLUMNS];
  for (uint k = 0u; k < BTF_FACTOR_COLUMNS; ++k) blend[k] = 0.0f;
  const uint corners = nearest ? 1u : 16u;
  for (uint corner = 0u; corner < corners; ++corner) {
    float w = 1.0f;
    uint s = 0u;
    for (uint j = 0u; j < 4u; ++j) {
      const uint upper = (corner >> j) & 1u;
      s = s * n[j] + (upper ? d[j].i1 : d[j].i0);
      if (!nearest) w = w * (upper ? d[j].w : 1.0f - d[j].w);
    }
    __global const BTF_FACTOR_CODE* row = basis + (ulong)s * BTF_FACTOR_COLUMNS;
    for (uint k = 0u; k < BTF_FACTOR_COLUMNS; ++k) blend[k] = blend[k] + w * (float)row[k];
  }
  FactorTexel(blend, weights + (ulong)(ty.i0 * width + tx.i0) * BTF_FACTOR_COLUMNS, offsets, out);
  if (!full) return;
  float b[BTF_FACTOR_CHANNELS], e[BTF_FACTOR_CHANNELS], f[BTF_FACTOR_CHANNELS];
  FactorTexel(blend, weights + (ulong)(ty.i0 * width + tx.i1) * BTF_FACTOR_COLUMNS, offsets, b);
  FactorTexel(blend, weights + (ulong)(ty.i1 * width + tx.i0) * BTF_FACTOR_COLUMNS, offsets, e);
  FactorTexel(blend, weights + (ulong)(ty.i1 * width + tx.i1) * BTF_FACTOR_COLUMNS, offsets, f);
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
