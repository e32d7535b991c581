// Random-access decoding of a pcaBTF (PCA baseline), compiled as OpenCL C 1.2 (pca_decode.cl) and
// as C++ (utils/PcaBaseline's decoder, the kernels' reference): one definition of the arithmetic.
//
// A channel's value at texel t and angular sample s is mean[s] + sum_k coefficient[t][k] basis[s][k]
// (dequantized floats). Interpolation follows the Evaluator (evaluator_common.h): the angular taps
// of its FindOrSave leaves (16 corners, weights multiplied in the order thetaV, phiV, alpha, beta)
// in the transformed colour space, then the inverse colour transform per texel, then (6D) the
// bilinear spatial lerp of its Materials node in the material's channels.
// Include guards, not #pragma once: the OpenCL source loader inlines this file into kernel text.
#ifndef BTF_PCA_DECODE_H
#define BTF_PCA_DECODE_H

#include "../common/color_transforms.h"
#include "../evaluator/evaluator_common.h"

#ifdef __OPENCL_C_VERSION__
/* Inlined always: PoCL leaves calls returning structs, which stops its work-item loop vectoriser. */
#define BTF_PCA_FUNCTION static inline __attribute__((always_inline))
#define BTF_PCA_GLOBAL __global
/* Straight-line taps for the work-group vectoriser; the C++ path keeps the branchy reference
   forms, faster one query at a time. Both give the same taps (tests/components/evaluator). */
#define BTF_PCA_TEXEL_TAPS BtfTexelTapsFlat
#define BTF_PCA_AXIS_TAPS(s, n, c, periodic, nearest) BtfAxisTapsFlat(s, n, c, periodic, nearest, 0.0f)
#define BTF_PCA_BEGIN
#define BTF_PCA_END
#else
#define BTF_PCA_TEXEL_TAPS BtfTexelTaps
#define BTF_PCA_AXIS_TAPS BtfAxisTaps
#define BTF_PCA_FUNCTION inline
#define BTF_PCA_GLOBAL
#define BTF_PCA_BEGIN namespace btf::shared {
#define BTF_PCA_END }
#endif

BTF_PCA_BEGIN

/* The dequantized factors. Channel c has prefix[c + 1] - prefix[c] components; its basis is
   [sample][k] at basis + samples * prefix[c], its coefficients [texel][k] at
   coefficients + texels * prefix[c], its mean [sample] at mean + samples * c. */
typedef struct BtfPcaView {
  BTF_PCA_GLOBAL const float* mean;
  BTF_PCA_GLOBAL const float* basis;
  BTF_PCA_GLOBAL const float* coefficients;
  BTF_PCA_GLOBAL const unsigned int* prefix;
  BTF_PCA_GLOBAL const float* limits; /* [channel][min, max] of the input: values are clamped */
  unsigned int samples;
  unsigned int texels;
  unsigned int channels;
  unsigned int transform; /* BTF_TRANSFORM_* */
} BtfPcaView;

/* Channel c at one texel, summed over `corners` angular samples with their weights. */
BTF_PCA_FUNCTION float BtfPcaChannelValue(BtfPcaView m, unsigned int c, unsigned int texel, const unsigned int* samples,
                                          const float* weights, unsigned int corners) {
  const unsigned int first = m.prefix[c];
  const unsigned int count = m.prefix[c + 1u] - first;
  BTF_PCA_GLOBAL const float* mean = m.mean + (unsigned long)m.samples * c;
  BTF_PCA_GLOBAL const float* basis = m.basis + (unsigned long)m.samples * first;
  BTF_PCA_GLOBAL const float* coefficients =
      m.coefficients + (unsigned long)m.texels * first + (unsigned long)texel * count;
  float value = 0.0f;
  for (unsigned int corner = 0u; corner < corners; ++corner) {
    const unsigned int s = samples[corner];
    BTF_PCA_GLOBAL const float* b = basis + (unsigned long)s * count;
    float v = mean[s];
    for (unsigned int k = 0u; k < count; ++k) v = v + coefficients[k] * b[k];
    value = value + weights[corner] * v;
  }
  return value;
}

/* Every channel at one texel (out: m.channels floats), clamped to the input's range, inverse
   colour transform applied. */
BTF_PCA_FUNCTION void BtfPcaTexelValues(BtfPcaView m, unsigned int texel, const unsigned int* samples,
                                        const float* weights, unsigned int corners, float* out) {
  for (unsigned int c = 0u; c < m.channels; ++c) {
    const float v = BtfPcaChannelValue(m, c, texel, samples, weights, corners);
    out[c] = fmin(fmax(v, m.limits[2u * c]), m.limits[2u * c + 1u]);
  }
  if (m.transform != BTF_TRANSFORM_IDENTITY) {
    const BtfColor3 v = BtfApplyTransform(m.transform, 1, BtfMakeColor3(out[0], out[1], out[2]));
    out[0] = v.c0;
    out[1] = v.c1;
    out[2] = v.c2;
  }
}

/* The angular corners of the taps d (thetaV, phiV, alpha, beta) over a discretization with
   `counts` samples per axis: 16 when interpolating, else 1. Returns the number of corners. */
BTF_PCA_FUNCTION unsigned int BtfPcaCorners(const BtfTaps* d, const unsigned int* counts, int interpolate,
                                            unsigned int* samples, float* weights) {
  const unsigned int corners = interpolate ? 16u : 1u;
  for (unsigned int corner = 0u; corner < corners; ++corner) {
    float weight = 1.0f;
    unsigned int s = 0u;
    for (unsigned int j = 0u; j < 4u; ++j) {
      const int upper = (corner >> j) & 1u;
      s = s * counts[j] + (upper ? d[j].i1 : d[j].i0);
      if (interpolate) weight = weight * (upper ? d[j].w : 1.0f - d[j].w);
    }
    samples[corner] = s;
    weights[corner] = weight;
  }
  return corners;
}

/* a += w (b - a) over n channels: the Evaluator's spatial lerp. */
BTF_PCA_FUNCTION void BtfPcaLerp(float* a, const float* b, float w, unsigned int n) {
  for (unsigned int k = 0u; k < n; ++k) a[k] = a[k] + w * (b[k] - a[k]);
}

/* One query q = (x, y, view azimuth, view elevation, light azimuth, light elevation), the
   Evaluator's Query (radians, docs/coordinates.md), into out (m.channels floats). axes: the four
   sample lists one after the other (counts[j] each); interpolation BTF_INTERP_*, wrap BTF_WRAP_*;
   scratch: 3 * m.channels floats (6D only). */
BTF_PCA_FUNCTION void BtfPcaEvaluate(BtfPcaView m, BTF_EVAL_CONSTANT const float* axes, const unsigned int* counts,
                                     unsigned int width, unsigned int height, const float* q, int interpolation,
                                     int wrap, float* out, float* scratch) {
  const int nearest = interpolation == BTF_INTERP_NEAREST;
  const int full = interpolation == BTF_INTERP_FULL;
  /* The fast Onion-Slices conversion of the Evaluator's kernels (straight-line, within the error
     stated in common/onion_slices.h) on both paths, so that they agree. */
  const BtfTaps tx = BTF_PCA_TEXEL_TAPS(q[0], width, wrap, full);
  const BtfTaps ty = BTF_PCA_TEXEL_TAPS(q[1], height, wrap, full);
  const BtfOnionSlicesF light = BtfSphericalToOnionSlicesFastF(q[2], q[5], q[4]);
  const float coordinates[4] = {q[2], q[3], light.alpha, light.beta};
  BtfTaps d[4];
  unsigned int offset = 0u;
  for (unsigned int j = 0u; j < 4u; ++j) {
    d[j] = BTF_PCA_AXIS_TAPS(axes + offset, counts[j], coordinates[j], j == 0u, nearest);
    offset += counts[j];
  }
  unsigned int samples[16];
  float weights[16];
  const unsigned int corners = BtfPcaCorners(d, counts, !nearest, samples, weights);
  BtfPcaTexelValues(m, ty.i0 * width + tx.i0, samples, weights, corners, out);
  if (full) {
    float* b = scratch;
    float* c = scratch + m.channels;
    float* e = scratch + 2u * m.channels;
    BtfPcaTexelValues(m, ty.i0 * width + tx.i1, samples, weights, corners, b);
    BtfPcaTexelValues(m, ty.i1 * width + tx.i0, samples, weights, corners, c);
    BtfPcaTexelValues(m, ty.i1 * width + tx.i1, samples, weights, corners, e);
    BtfPcaLerp(out, b, tx.w, m.channels);
    BtfPcaLerp(c, e, tx.w, m.channels);
    BtfPcaLerp(out, c, ty.w, m.channels);
  }
}

BTF_PCA_END

#endif /* BTF_PCA_DECODE_H */
