// Gaussian-RBF resampling kernels (thesis 6.2.2): one work-item per query builds and solves its
// system (rbf_system.h, shared with the C++ reference); RbfWeights once, RbfResamplePerTexel per texel.
// The host prelude defines BTF_RBF_REAL (double with cl_khr_fp64, else float) and BTF_RBF_MAX_K (= k).
#include "rbf_system.h"

// Solves query `query`'s system into `weights` (k values); returns its BTF_RBF_* status.
static int SolveQuery(__global const BTF_RBF_REAL* references, __global const BTF_RBF_REAL* queries,
                      __global const uint* neighbours, const uint query, const uint k, const BTF_RBF_REAL epsilon,
                      const int adaptive, const BTF_RBF_REAL lambda0, const int normalize, BTF_RBF_REAL* weights) {
  BTF_RBF_REAL centers[BTF_RBF_MAX_K * BTF_RBF_DIM];
  BTF_RBF_REAL point[BTF_RBF_DIM];
  BTF_RBF_REAL scratch[2 * BTF_RBF_MAX_K * BTF_RBF_MAX_K];
  for (uint i = 0; i < k; ++i) {
    const uint reference = neighbours[(size_t)query * k + i];
    for (int d = 0; d < BTF_RBF_DIM; ++d)
      centers[i * BTF_RBF_DIM + d] = references[(size_t)reference * BTF_RBF_DIM + d];
  }
  for (int d = 0; d < BTF_RBF_DIM; ++d) point[d] = queries[(size_t)query * BTF_RBF_DIM + d];
  return BtfRbfWeights(centers, point, (int)k, epsilon, adaptive, lambda0, normalize, scratch, weights);
}

// weights: queryCount x k floats; status: queryCount BTF_RBF_* values (-1 for zeroed queries).
__kernel void RbfWeights(__global const BTF_RBF_REAL* references, __global const BTF_RBF_REAL* queries,
                         __global const uint* neighbours, __global const uchar* zero, const uint queryCount,
                         const uint k, const BTF_RBF_REAL epsilon, const int adaptive, const BTF_RBF_REAL lambda0,
                         const int normalize, __global float* weights, __global int* status) {
  const size_t query = get_global_id(0);
  if (query >= queryCount) return;  // the global size is rounded up to the work-group size
  if (zero[query]) {
    for (uint i = 0; i < k; ++i) weights[query * k + i] = 0.0f;
    status[query] = -1;
    return;
  }
  BTF_RBF_REAL w[BTF_RBF_MAX_K];
  status[query] = SolveQuery(references, queries, neighbours, (uint)query, k, epsilon, adaptive, lambda0, normalize, w);
  for (uint i = 0; i < k; ++i) weights[query * k + i] = (float)w[i];
}

// The thesis' scheme: work-item (texel, query) solves the query's system and evaluates it for the
// texel. texels: texelCount x referenceCount x channels; out: texelCount x queryCount x channels.
__kernel void RbfResamplePerTexel(__global const BTF_RBF_REAL* references, __global const BTF_RBF_REAL* queries,
                                  __global const uint* neighbours, __global const uchar* zero, const uint queryCount,
                                  const uint k, const BTF_RBF_REAL epsilon, const int adaptive,
                                  const BTF_RBF_REAL lambda0, const int normalize, __global const float* texels,
                                  const uint texelCount, const uint referenceCount, const uint channels,
                                  const int clampNegative, __global float* out) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)texelCount * queryCount) return;
  const size_t texel = gid / queryCount;
  const uint query = (uint)(gid % queryCount);
  __global float* result = out + gid * channels;
  for (uint c = 0; c < channels; ++c) result[c] = 0.0f;
  if (zero[query]) return;
  BTF_RBF_REAL w[BTF_RBF_MAX_K];
  SolveQuery(references, queries, neighbours, query, k, epsilon, adaptive, lambda0, normalize, w);
  __global const float* samples = texels + texel * referenceCount * channels;
  for (uint i = 0; i < k; ++i) {
    const float weight = (float)w[i];
    if (weight == 0.0f) continue;  // as the host's sparse product, which drops zero weights
    __global const float* sample = samples + (size_t)neighbours[(size_t)query * k + i] * channels;
    for (uint c = 0; c < channels; ++c) result[c] += weight * sample[c];
  }
  if (clampNegative) {
    for (uint c = 0; c < channels; ++c) result[c] = fmax(result[c], 0.0f);
  }
}
