// C++ references of the Compressor's kernels: the same shared functions, the same order of
// floating-point operations per work-item, so kernel and reference agree to rounding.
#include "compress/backend.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"
#include "common/mlvq_ssim.h"
#include "compressor/block_ssim.h"

namespace btf::compress {
namespace {

// Block SSIM per pair, in the operation order of BlockSsimCompare (ssim_compare.cl). No early
// termination: one channel's SSIM bounds nothing about the others before all are done, and the
// blocks this mode is used on are small.
void CompareBlocks(const CompareInput& in, std::span<float> similarity, std::span<float> scale) {
  const std::uint32_t e = in.elements, k = in.channels;
  const std::uint32_t samples = e / k;
  for (std::uint32_t task = 0; task < in.tasks; ++task) {
    const float* xc = in.centre.data() + std::uint64_t{task} * e;
    const float* bs = in.blockStats.data() + std::uint64_t{task} * k * 2;
    for (std::uint32_t m = 0; m < in.candidateCount; ++m) {
      const std::uint64_t pair = std::uint64_t{task} * in.candidateCount + m;
      if (!in.skip.empty() && in.skip[pair]) {
        similarity[pair] = -2.0f;
        scale[pair] = 1.0f;
        continue;
      }
      const float* y = in.candidates.data() + std::uint64_t{m} * e;
      float f = 1.0f;
      if (in.scaling) {
        float sum = 0.0f;
        for (std::uint32_t i = 0; i < e; ++i) sum += y[i];
        f = shared::BtfScalingCoefficient(in.inputMean[task], sum / static_cast<float>(e));
      }
      float total = 0.0f;
      for (std::uint32_t c = 0; c < k; ++c) {
        float sumY = 0.0f;
        for (std::uint32_t s = 0; s < samples; ++s) sumY += f * y[s * k + c];
        const float muY = sumY / static_cast<float>(samples);
        float syy = 0.0f, sxy = 0.0f;
        for (std::uint32_t s = 0; s < samples; ++s) {
          const float d = f * y[s * k + c] - muY;
          syy += d * d;
          sxy += xc[s * k + c] * d;
        }
        total += shared::BtfBlockSsimFromMoments(bs[2 * c], bs[2 * c + 1], muY, syy / static_cast<float>(samples),
                                                 sxy / static_cast<float>(samples), in.c1, in.c2);
      }
      similarity[std::uint64_t{task} * in.candidateCount + m] = total / static_cast<float>(k);
      scale[std::uint64_t{task} * in.candidateCount + m] = f;
    }
  }
}

}  // namespace

void CpuBackend::Compare(const CompareInput& in, std::span<float> similarity, std::span<float> scale) {
  const std::uint32_t e = in.elements;
  if (similarity.size() != std::uint64_t{in.tasks} * in.candidateCount || scale.size() != similarity.size()) {
    throw InternalError("Compare: output size mismatch");
  }
  if (in.mode == CompareMode::kBlock) return CompareBlocks(in, similarity, scale);
  for (std::uint32_t task = 0; task < in.tasks; ++task) {
    const float* st = in.stats.data() + std::uint64_t{task} * e * 4;
    const float* centre = in.centre.data() + std::uint64_t{task} * e;
    const float limit = in.cutoff[task] * static_cast<float>(e);
    for (std::uint32_t m = 0; m < in.candidateCount; ++m) {
      const float* y = in.candidates.data() + std::uint64_t{m} * e;
      float k = 1.0f;
      if (in.scaling) {
        float sum = 0.0f;
        for (std::uint32_t i = 0; i < e; ++i) sum += y[i];
        k = shared::BtfScalingCoefficient(in.inputMean[task], sum / static_cast<float>(e));
      }
      float total = 0.0f;
      for (std::uint32_t i = 0; i < e; ++i) {
        const shared::BtfSsimStats s{st[4 * i], st[4 * i + 1], st[4 * i + 2], st[4 * i + 3]};
        total += shared::BtfSsimSample(s, centre[i], in.centreWeight, k * y[i], in.c1, in.c2);
        if (total + static_cast<float>(e - 1 - i) < limit) {
          total += static_cast<float>(e - 1 - i);
          break;
        }
      }
      similarity[std::uint64_t{task} * in.candidateCount + m] = total / static_cast<float>(e);
      scale[std::uint64_t{task} * in.candidateCount + m] = k;
    }
  }
}

void CpuBackend::Gather(const GatherInput& in, std::span<float> target) {
  for (std::size_t j = 0; j < in.sourceOffset.size(); ++j) {
    for (std::uint32_t s = 0; s < in.samples; ++s) {
      const std::uint64_t from = in.variant.empty() ? s : in.sampleMap[std::uint64_t{in.variant[j]} * in.samples + s];
      for (std::uint32_t c = 0; c < in.channels; ++c) {
        target[in.targetOffset[j] + std::uint64_t{s} * in.targetStride + c] =
            in.factor[j] * in.source[in.sourceOffset[j] + from * in.channels + c];
      }
    }
  }
}

void CpuBackend::Transform(const TransformInput& in, std::span<float> target) {
  for (std::uint64_t p = 0; p < in.count; ++p) {
    const float* src = in.source.data() + p * in.sourceStride + in.sourceFirst;
    float* dst = target.data() + p * in.targetStride + in.targetFirst;
    const auto v = shared::BtfApplyTransform(in.kind, in.inverse ? 1 : 0, shared::BtfMakeColor3(src[0], src[1], src[2]));
    dst[0] = v.c0;
    dst[1] = v.c1;
    dst[2] = v.c2;
  }
}

}  // namespace btf::compress
