// Random-access decoding of a pcaBTF on OpenCL: per work-item one (texel, sample) lookup or one
// continuous query, through pca_decode.h (the C++ decoder runs the same functions).
// The host defines BTF_PCA_CHANNELS (the material's channels) in the prelude: private arrays.
#include "pca/pca_decode.h"

#ifndef BTF_PCA_CHANNELS
#error "BTF_PCA_CHANNELS must be defined by the host"
#endif

BtfPcaView PcaView(__global const float* mean, __global const float* basis, __global const float* coefficients,
                   __global const uint* prefix, __global const float* limits, uint samples, uint texels,
                   uint transform) {
  BtfPcaView m;
  m.mean = mean;
  m.basis = basis;
  m.coefficients = coefficients;
  m.prefix = prefix;
  m.limits = limits;
  m.samples = samples;
  m.texels = texels;
  m.channels = BTF_PCA_CHANNELS;
  m.transform = transform;
  return m;
}

// out: count x channels, channel fastest. Indices were checked by the host.
__kernel void PcaDecodeSamples(__global const float* mean, __global const float* basis,
                               __global const float* coefficients, __global const uint* prefix,
                               __global const float* limits, const uint samples, const uint texels,
                               const uint transform, __global const uint* texelIndex, __global const uint* sampleIndex,
                               const uint count, __global float* out) {
  const size_t gid = get_global_id(0);
  if (gid >= count) return;  // the global size is rounded up to a multiple of the work-group size
  const BtfPcaView m = PcaView(mean, basis, coefficients, prefix, limits, samples, texels, transform);
  unsigned int sample = sampleIndex[gid];
  float weight = 1.0f;
  float values[BTF_PCA_CHANNELS];
  BtfPcaTexelValues(m, texelIndex[gid], &sample, &weight, 1u, values);
  for (uint c = 0; c < BTF_PCA_CHANNELS; ++c) out[gid * BTF_PCA_CHANNELS + c] = values[c];
}

// queries: count x 6 floats (BtfPcaEvaluate's q); axes: the four sample lists, counts (of
// thetaV, phiV, alpha, beta) in axisCounts; out: count x channels.
__kernel void PcaEvaluate(__global const float* mean, __global const float* basis, __global const float* coefficients,
                          __global const uint* prefix, __global const float* limits, const uint samples,
                          const uint texels, const uint transform, __constant float* axes, const uint4 axisCounts,
                          const uint width, const uint height, __global const float* queries, const uint count,
                          const int interpolation, const int wrap, __global float* out) {
  const size_t gid = get_global_id(0);
  if (gid >= count) return;
  const BtfPcaView m = PcaView(mean, basis, coefficients, prefix, limits, samples, texels, transform);
  const unsigned int counts[4] = {axisCounts.x, axisCounts.y, axisCounts.z, axisCounts.w};
  float q[6];
  for (uint i = 0; i < 6u; ++i) q[i] = queries[gid * 6u + i];
  float values[BTF_PCA_CHANNELS];
  float scratch[3 * BTF_PCA_CHANNELS];
  BtfPcaEvaluate(m, axes, counts, width, height, q, interpolation, wrap, values, scratch);
  for (uint c = 0; c < BTF_PCA_CHANNELS; ++c) out[gid * BTF_PCA_CHANNELS + c] = values[c];
}
