// The similar-entry search of a compare unit (thesis 4.1, 6.3.4.5): N input blocks x M candidate
// reconstructions, one work-item per pair. Reference: btf::compress::CpuBackend::Compare.
#include "common/mlvq_ssim.h"

// stats, centre: N x elements (elements = samples x channels of the block, channel fastest).
// inputMean: N block means of the centre texel (scaling). cutoff: N; a pair whose similarity can
// no longer reach it stops early and reports its upper bound (< cutoff) instead (early
// termination, 6.3.4.5). candidates: M x elements. similarity, scale: N x M.
__kernel void SsimCompare(__global const float4* stats, __global const float* centre,
                          __global const float* inputMean, __global const float* cutoff,
                          __global const float* candidates, __global float* similarity,
                          __global float* scale, const uint taskCount, const uint candidateCount,
                          const uint elements, const float centreWeight, const float c1,
                          const float c2, const uint useScaling) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)taskCount * candidateCount) return;  // global size rounded up
  const uint task = (uint)(gid / candidateCount);
  const uint candidate = (uint)(gid % candidateCount);
  __global const float* y = candidates + (size_t)candidate * elements;
  __global const float4* s = stats + (size_t)task * elements;
  __global const float* e = centre + (size_t)task * elements;

  float k = 1.0f;
  if (useScaling) {
    float sum = 0.0f;
    for (uint i = 0; i < elements; ++i) sum += y[i];
    k = BtfScalingCoefficient(inputMean[task], sum / (float)elements);
  }
  const float limit = cutoff[task] * (float)elements;
  float total = 0.0f;
  uint i = 0;
  for (; i < elements; ++i) {
    const float4 st = s[i];
    BtfSsimStats stat;
    stat.mu = st.x;
    stat.sigma2 = st.y;
    stat.a = st.z;
    stat.b = st.w;
    total += BtfSsimSample(stat, e[i], centreWeight, k * y[i], c1, c2);
    // Every remaining sample contributes at most 1.
    if (total + (float)(elements - 1 - i) < limit) {
      total += (float)(elements - 1 - i);
      break;
    }
  }
  similarity[gid] = total / (float)elements;
  scale[gid] = k;
}
