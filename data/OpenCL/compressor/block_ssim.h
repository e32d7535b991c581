// Block SSIM of the "BlockSSIM" compare units (HFM10's reading of 4.4.4), compiled as OpenCL C 1.2
// (BlockSsimCompare kernel) and as C++ (reference, CPU path): one definition.
//
// Eq. 3.3 between the input block and the candidate block of one channel, the moments taken over
// the block's own angular samples with equal weights (the spatial window does not enter). muX,
// sigmaX2 and the centred input values x - muX are precomputed per input block; the candidate is
// visited twice (mean, then centred moments) because one-pass float moments cancel badly on
// bright, flat blocks.
#ifndef BTF_COMPRESSOR_BLOCK_SSIM_H
#define BTF_COMPRESSOR_BLOCK_SSIM_H

#include "common/mlvq_ssim.h"

BTF_SSIM_BEGIN

BTF_SSIM_FUNCTION float BtfBlockSsimFromMoments(float muX, float sigmaX2, float muY, float sigmaY2, float sigmaXY,
                                                float c1, float c2) {
  const float numerator = (2.0f * muX * muY + c1) * (2.0f * sigmaXY + c2);
  const float denominator = (muX * muX + muY * muY + c1) * (sigmaX2 + sigmaY2 + c2);
  return numerator / denominator;
}

BTF_SSIM_END

#endif  // BTF_COMPRESSOR_BLOCK_SSIM_H
