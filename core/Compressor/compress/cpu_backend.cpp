// C++ references of the Compressor's kernels: the same shared functions, and for the window SSIM,
// gathers and transforms the same order of floating-point operations per work-item, so kernel and
// reference agree to rounding. The block SSIM here is the CPU path of the default search (one pass
// in double on the process's threads); the kernel keeps two float passes, agreeing to rounding.
#include "compress/backend.h"

#include "compress/vector_types.h"

#include "btfcut/errors.h"
#include "btfcut/util/thread_pool.h"
#include "common/color_transforms.h"
#include "common/mlvq_ssim.h"
#include "compressor/block_ssim.h"

#include <algorithm>
#include <vector>

namespace btf::compress {
namespace {

// The per-channel sums of y, y^2 and x y over `elements` values (channel fastest, k channels) in
// double, into sums[0..3k). With kChannels known, each channel's sums run in four partial sums
// (element i into lane i mod 4k, kChannels vectors of four), folded in lane order: independent
// chains in vector registers, where one sum per channel waited on each add's latency (a third of
// the search's time). The order is fixed, so the result depends on neither threads nor target
// (built for AVX2 too: vector_types.h).
template <std::uint32_t kChannels>
BTFCUT_AVX2_CLONES void ChannelMoments(const float* y, const float* x, std::uint32_t elements, std::uint32_t channels,
                                       double* sums) {
  const std::uint32_t k = kChannels ? kChannels : channels;
  double* sy = sums;
  double* syy = sums + k;
  double* sxy = sums + 2 * k;
  std::fill_n(sums, 3 * k, 0.0);
  if constexpr (kChannels == 0) {
    for (std::uint32_t i = 0; i < elements; i += k) {
      for (std::uint32_t c = 0; c < k; ++c) {
        const double v = y[i + c];
        sy[c] += v;
        syy[c] += v * v;
        sxy[c] += static_cast<double>(x[i + c]) * v;
      }
    }
  } else {
    constexpr std::uint32_t kPeriod = 4 * kChannels;
    Double4 ay[kChannels] = {}, ayy[kChannels] = {}, axy[kChannels] = {};
    const std::uint32_t whole = elements - elements % kPeriod;
    for (std::uint32_t i = 0; i < whole; i += kPeriod) {
      for (std::uint32_t q = 0; q < kChannels; ++q) {
        const Double4 v = LoadDouble4(y + i + 4 * q);
        ay[q] += v;
        ayy[q] += v * v;
        axy[q] += LoadDouble4(x + i + 4 * q) * v;
      }
    }
    double lane[3][kPeriod];
    for (std::uint32_t q = 0; q < kChannels; ++q) {
      for (std::uint32_t j = 0; j < 4; ++j) {
        lane[0][4 * q + j] = ay[q][j];
        lane[1][4 * q + j] = ayy[q][j];
        lane[2][4 * q + j] = axy[q][j];
      }
    }
    for (std::uint32_t i = whole, j = 0; i < elements; ++i, ++j) {  // the last samples (whole ones)
      const double v = y[i];
      lane[0][j] += v;
      lane[1][j] += v * v;
      lane[2][j] += static_cast<double>(x[i]) * v;
    }
    for (std::uint32_t j = 0; j < kPeriod; ++j) {
      sy[j % kChannels] += lane[0][j];
      syy[j % kChannels] += lane[1][j];
      sxy[j % kChannels] += lane[2][j];
    }
  }
}

// Block SSIM of one pair (task, candidate m) in one pass over the candidate: per channel the sums
// of y, y^2 and x_c y in double (the kernel's float needs two passes: one-pass float moments
// cancel on bright, flat blocks; double does not at these block sizes, <= 10^6 values of <= 10^6).
// sigma_xy = f (sum x_c y) / n - mu_y mean(x_c): x_c is centred, so the second term is rounding.
// Agrees with BlockSsimCompare (ssim_compare.cl) to float rounding
// (Kernels.BlockSsimCompareMatchesTheReference). Which of the two runs a call is decided by the
// call's size (minWork), so one config gives the same bytes on every run and thread count.
// `sums`: 3 x channels doubles of scratch (kChannels 0: any channel count, e.g. spectral data);
// `sx`: the task's sum of x_c per channel (CentreSums).
template <std::uint32_t kChannels>
void ComparePair(const CompareInput& in, std::uint32_t task, std::uint32_t m, std::uint32_t channels, double* sums,
                 const double* sx, float& similarity, float& scale) {
  const std::uint32_t k = kChannels ? kChannels : channels;
  const std::uint32_t e = in.elements, samples = e / k;
  const float* xc = in.centre.data() + std::uint64_t{task} * e;
  const float* bs = in.blockStats.data() + std::uint64_t{task} * k * 2;
  ChannelMoments<kChannels>(in.Candidate(m), xc, e, k, sums);
  const double* sy = sums;
  const double* syy = sums + k;
  const double* sxy = sums + 2 * k;
  float f = 1.0f;
  if (in.scaling) {
    double all = 0;
    for (std::uint32_t c = 0; c < k; ++c) all += sy[c];
    f = shared::BtfScalingCoefficient(in.inputMean[task], static_cast<float>(all / e));
  }
  const double n = samples, fd = f;
  float total = 0.0f;
  for (std::uint32_t c = 0; c < k; ++c) {
    const double mean = sy[c] / n;
    const double muY = fd * mean;
    const double varY = std::max(0.0, fd * fd * (syy[c] / n - mean * mean));
    const double covXY = fd * sxy[c] / n - muY * (sx[c] / n);
    total += shared::BtfBlockSsimFromMoments(bs[2 * c], bs[2 * c + 1], static_cast<float>(muY),
                                             static_cast<float>(varY), static_cast<float>(covXY), in.c1, in.c2);
  }
  similarity = total / static_cast<float>(k);
  scale = f;
}

// Per task and channel the sum of the centred input x_c (rounding away from 0): the same for
// every candidate, so once per task.
std::vector<double> CentreSums(const CompareInput& in) {
  const std::uint32_t k = in.channels, samples = in.elements / k;
  std::vector<double> sums(std::size_t{in.tasks} * k, 0.0);
  for (std::uint32_t task = 0; task < in.tasks; ++task) {
    const float* xc = in.centre.data() + std::uint64_t{task} * in.elements;
    double* sx = &sums[std::size_t{task} * k];
    for (std::uint32_t s = 0; s < samples; ++s) {
      for (std::uint32_t c = 0; c < k; ++c) sx[c] += static_cast<double>(xc[s * k + c]);
    }
  }
  return sums;
}

// Every pair on its own (so the result does not depend on how the pairs are shared out), on the
// process's threads when there is enough work to pay for waking them.
void CompareBlocks(const CompareInput& in, std::span<float> similarity, std::span<float> scale) {
  const std::uint32_t k = in.channels;
  if (k == 0 || in.elements % k != 0) throw InternalError("Compare: blocks of whole samples expected");
  const std::uint64_t pairs = std::uint64_t{in.tasks} * in.candidateCount;
  const std::vector<double> centreSums = CentreSums(in);
  const auto run = [&](std::size_t begin, std::size_t end) {
    std::vector<double> sums(3 * std::size_t{k});
    for (std::size_t pair = begin; pair < end; ++pair) {
      const auto task = static_cast<std::uint32_t>(pair / in.candidateCount);
      const auto m = static_cast<std::uint32_t>(pair % in.candidateCount);
      if (!in.skip.empty() && in.skip[pair]) {
        similarity[pair] = -2.0f;
        scale[pair] = 1.0f;
        continue;
      }
      switch (k) {
        case 1:
          ComparePair<1>(in, task, m, k, sums.data(), &centreSums[std::size_t{task} * k], similarity[pair],
                         scale[pair]);
          break;
        case 2:
          ComparePair<2>(in, task, m, k, sums.data(), &centreSums[std::size_t{task} * k], similarity[pair],
                         scale[pair]);
          break;
        case 3:
          ComparePair<3>(in, task, m, k, sums.data(), &centreSums[std::size_t{task} * k], similarity[pair],
                         scale[pair]);
          break;
        default:
          ComparePair<0>(in, task, m, k, sums.data(), &centreSums[std::size_t{task} * k], similarity[pair],
                         scale[pair]);
          break;
      }
    }
  };
  constexpr std::uint64_t kValuesPerThread = 1u << 15;  // below this, waking a worker costs more than it saves
  if (pairs > 1 && pairs * in.elements >= 2 * kValuesPerThread) {
    util::ParallelFor(pairs, run);
  } else {
    run(0, pairs);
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
      const float* y = in.Candidate(m);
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
    const auto v =
        shared::BtfApplyTransform(in.kind, in.inverse ? 1 : 0, shared::BtfMakeColor3(src[0], src[1], src[2]));
    dst[0] = v.c0;
    dst[1] = v.c1;
    dst[2] = v.c2;
  }
}

}  // namespace btf::compress
