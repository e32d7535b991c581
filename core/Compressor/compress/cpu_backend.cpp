// C++ references of the Compressor's kernels: the same shared functions, the same order of
// floating-point operations per work-item, so kernel and reference agree to rounding.
#include "compress/backend.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"
#include "common/mlvq_ssim.h"

namespace btf::compress {

void CpuBackend::Compare(const CompareInput& in, std::span<float> similarity, std::span<float> scale) {
  const std::uint32_t e = in.elements;
  if (similarity.size() != std::uint64_t{in.tasks} * in.candidateCount || scale.size() != similarity.size()) {
    throw InternalError("Compare: output size mismatch");
  }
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
      for (std::uint32_t c = 0; c < in.channels; ++c) {
        target[in.targetOffset[j] + std::uint64_t{s} * in.targetStride + c] =
            in.factor[j] * in.source[in.sourceOffset[j] + std::uint64_t{s} * in.channels + c];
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
