// The similar-entry search of a compare unit (thesis 4.1, 6.3.4.5): N input blocks x M candidate
// reconstructions, one work-item per pair. Reference: btf::compress::CpuBackend::Compare.
#include "block_ssim.h"
#include "common/mlvq_ssim.h"

// stats, centre: N x elements (elements = samples x channels of the block, channel fastest).
// inputMean: N block means of the centre texel (scaling). cutoff: N; a pair whose similarity can
// no longer reach it stops early and reports its upper bound (< cutoff) instead (early
// termination, 6.3.4.5). candidates: M x elements. similarity, scale: N x M.
__kernel void SsimCompare(__global const float4* stats, __global const float* centre, __global const float* inputMean,
                          __global const float* cutoff, __global const float* candidates, __global float* similarity,
                          __global float* scale, const uint taskCount, const uint candidateCount, const uint elements,
                          const float centreWeight, const float c1, const float c2, const uint useScaling) {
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

// The block compare unit (common/mlvq_ssim.h, BtfBlockSsimFromMoments): SSIM per channel over the
// block's own samples, averaged over channels. centre: N x elements of x - mu_x; blockStats:
// N x channels x 2 (mu_x, sigma_x^2). Reference: CompareBlocks in cpu_backend.cpp.
// skip: N x M, non-zero for pairs pruned by the compare unit's bound (useSkip 0: none).
__kernel void BlockSsimCompare(__global const float* centre, __global const float* blockStats,
                               __global const float* inputMean, __global const float* candidates,
                               __global float* similarity, __global float* scale, const uint taskCount,
                               const uint candidateCount, const uint elements, const uint channels, const float c1,
                               const float c2, const uint useScaling, __global const uchar* skip, const uint useSkip) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)taskCount * candidateCount) return;
  if (useSkip && skip[gid]) {
    similarity[gid] = -2.0f;
    scale[gid] = 1.0f;
    return;
  }
  const uint task = (uint)(gid / candidateCount);
  const uint candidate = (uint)(gid % candidateCount);
  __global const float* y = candidates + (size_t)candidate * elements;
  __global const float* xc = centre + (size_t)task * elements;
  __global const float* bs = blockStats + (size_t)task * channels * 2;
  const uint samples = elements / channels;
  float f = 1.0f;
  if (useScaling) {
    float sum = 0.0f;
    for (uint i = 0; i < elements; ++i) sum += y[i];
    f = BtfScalingCoefficient(inputMean[task], sum / (float)elements);
  }
  float total = 0.0f;
  for (uint c = 0; c < channels; ++c) {
    float sumY = 0.0f;
    for (uint s = 0; s < samples; ++s) sumY += f * y[s * channels + c];
    const float muY = sumY / (float)samples;
    float syy = 0.0f, sxy = 0.0f;
    for (uint s = 0; s < samples; ++s) {
      const float d = f * y[s * channels + c] - muY;
      syy += d * d;
      sxy += xc[s * channels + c] * d;
    }
    total += BtfBlockSsimFromMoments(bs[2 * c], bs[2 * c + 1], muY, syy / (float)samples, sxy / (float)samples, c1, c2);
  }
  similarity[gid] = total / (float)channels;
  scale[gid] = f;
}
