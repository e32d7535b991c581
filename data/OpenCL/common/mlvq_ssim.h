// SSIM of one angular sample over the spatial window (thesis Eq. 3.3, 6.3.4.2), compiled as
// OpenCL C 1.2 (SsimCompare kernel) and as C++ (reference, CPU path): one definition.
//
// How the window enters the metric (docs/compressor.md states the same):
//   For one angular sample s and channel c, X_t is the input value of window texel t, with
//   Gaussian weights w_t (sigma in texels, clipped at the material border, normalised to sum 1).
//   The candidate window Y equals X except at the centre texel, where the candidate value y
//   replaces X_c. mu, sigma^2 and sigma_xy are the w-weighted moments of X and Y, and
//   SSIM(s, c) is Eq. 3.3 of those. The block similarity is the plain mean of SSIM(s, c) over
//   every sample and channel of the block. A 1x1 window reduces it to the luminance term
//   (2xy + C1) / (x^2 + y^2 + C1).
// Only the centre differs, so the moments of the rest of the window are precomputed once per
// input block, centred on mu_x for accuracy (BtfSsimStats): with d = y - mu_x and
// e = X_c - mu_x,  mu_y = mu_x + a + w_c d,  sigma_y^2 = b + w_c d^2 - (a + w_c d)^2,
// sigma_xy = b + w_c e d - 0 (the mean of X - mu_x is 0), where a = sum_{t!=c} w_t (X_t - mu_x)
// and b = sum_{t!=c} w_t (X_t - mu_x)^2.
#ifndef BTF_COMMON_MLVQ_SSIM_H
#define BTF_COMMON_MLVQ_SSIM_H

#ifdef __OPENCL_C_VERSION__
#define BTF_SSIM_FUNCTION static inline
#define BTF_SSIM_BEGIN
#define BTF_SSIM_END
#else
#define BTF_SSIM_FUNCTION inline
#define BTF_SSIM_BEGIN namespace btf::shared {
#define BTF_SSIM_END }
#endif

BTF_SSIM_BEGIN

/* Precomputed per input sample and channel: mu_x, sigma_x^2, a, b (see above); e = X_c - mu_x is
   stored separately. */
typedef struct BtfSsimStats {
  float mu, sigma2, a, b;
} BtfSsimStats;

BTF_SSIM_FUNCTION float BtfSsimSample(BtfSsimStats s, float e, float centreWeight, float y, float c1, float c2) {
  const float d = y - s.mu;
  const float shift = s.a + centreWeight * d; /* mu_y - mu_x */
  const float muY = s.mu + shift;
  float sigmaY2 = s.b + centreWeight * d * d - shift * shift;
  if (sigmaY2 < 0.0f) sigmaY2 = 0.0f; /* rounding only: a variance is never negative */
  const float sigmaXY = s.b + centreWeight * e * d;
  const float numerator = (2.0f * s.mu * muY + c1) * (2.0f * sigmaXY + c2);
  const float denominator = (s.mu * s.mu + muY * muY + c1) * (s.sigma2 + sigmaY2 + c2);
  return numerator / denominator;
}

/* The scaling modifier (6.3.8): the candidate is multiplied by the ratio of the block means, so
   that both have the same average level. A (near) zero candidate cannot be scaled (1); a negative
   input mean gives 0 rather than a sign flip. */
BTF_SSIM_FUNCTION float BtfScalingCoefficient(float inputMean, float candidateMean) {
  if (!(candidateMean > 1e-12f)) return 1.0f;
  return inputMean > 0.0f ? inputMean / candidateMean : 0.0f;
}

BTF_SSIM_END

#endif  // BTF_COMMON_MLVQ_SSIM_H
