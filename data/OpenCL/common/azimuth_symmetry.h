// The rotating and mirroring modifiers of MLVQ codebook entries (docs/compressor.md, "Modifiers"):
// which grid sample of a stored block stands for each sample of the block a token replaces.
// Compiled as OpenCL C 1.2 (generated Evaluator kernels) and as C++ (Compressor, decoders).
//
// A token with rotation r and mirror m (0 or 1) stands for the stored block read at
//   view azimuth index  BtfAzimuthSource(i) = ((m ? n - i : i) + r) mod n   (n view azimuths)
//   alpha index         BtfAlphaSource(j)   = m ? n - 1 - j : j            (n alphas)
// with view elevation and beta unchanged. On the Resampler's grid (view azimuths k 2 pi / n, alphas
// symmetric about 0) these are exact symmetries: shifting the view azimuth with (alpha, beta) fixed
// turns view and light together about the normal (alpha and beta are relative to the view
// azimuth), and (azimuth, alpha) -> (-azimuth, -alpha) is the reflection y -> -y of both. Below the
// view-azimuth split only the alpha map applies: the reflection across the view's own plane.
// Both maps are bijections of the sample indices and map the two taps of a linear interpolation
// onto the two taps of the reflected/rotated coordinate with the same weight.
// Include guards, not #pragma once: the OpenCL source loader inlines this file into kernel text.
#ifndef BTF_COMMON_AZIMUTH_SYMMETRY_H
#define BTF_COMMON_AZIMUTH_SYMMETRY_H

#ifdef __OPENCL_C_VERSION__
#define BTF_SYMMETRY_FUNCTION static inline __attribute__((always_inline))
#define BTF_SYMMETRY_BEGIN
#define BTF_SYMMETRY_END
#else
#define BTF_SYMMETRY_FUNCTION inline
#define BTF_SYMMETRY_BEGIN namespace btf::shared {
#define BTF_SYMMETRY_END }
#endif

BTF_SYMMETRY_BEGIN

/* i < n; rotation < n. */
BTF_SYMMETRY_FUNCTION unsigned int BtfAzimuthSource(unsigned int i, unsigned int n, unsigned int rotation,
                                                    unsigned int mirror) {
  const unsigned int j = mirror ? n - i : i; /* n - i in 1..n: the sum below stays below 2n */
  return (j + rotation) % n;
}

/* j < n. */
BTF_SYMMETRY_FUNCTION unsigned int BtfAlphaSource(unsigned int j, unsigned int n, unsigned int mirror) {
  return mirror ? n - 1u - j : j;
}

BTF_SYMMETRY_END

#endif /* BTF_COMMON_AZIMUTH_SYMMETRY_H */
