// Colour transforms of the MLVQ pipeline (thesis 3.5): YCbCr for LDR, LogLuv for HDR, compiled as
// OpenCL C 1.2 (Transform kernel) and as C++ (compressor reference, decoder): one definition.
//
// Corrections to the thesis (tests/core/compressor/transforms_test.cpp checks each):
//  * Eq. 3.4/3.5 are BT.601 for 8-bit R' in 0..255. We apply them to normalised values (input
//    0..1, output divided by 255), which leaves the matrix unchanged and divides the offsets by 255.
//    The inverse is the exact inverse of Eq. 3.4 (Eq. 3.5 rounds it to 3 decimals; ours agrees
//    within 2e-3 but round-trips to 1e-6 instead of 1e-3).
//  * Eq. 3.9 is not the inverse of Eq. 3.6: its 3-decimal entries are off by up to 2e-3, so
//    A * B deviates from I by 9e-4. We use the exact inverse of Eq. 3.6. (The text also says "using
//    Equation 3.6" where 3.9 is meant.)
//  * Eq. 3.8 stops at chromaticity (x, y); X = Y x / y and Z = Y (1 - x - y) / y complete it.
//  * Eq. 3.7 floors Le to a 16-bit integer and Eq. 3.8 adds 0.5 to undo it. The pipeline keeps Le
//    continuous (postprocessing quantizes), so the +0.5 is dropped, else every round trip would be
//    biased by 2^(0.5/256). Le is stored normalised: L = Le / 65536 = (log2 Y + 64) / 256.
//  * Eq. 3.7 is undefined for Y <= 0 (log2 0) and for X + Y + Z = 0: Y is clamped to 2^-64 (L = 0,
//    reconstructs to 5e-20) and black takes the chromaticity of white (u', v') = (4/19, 9/19).
// Include guards, not #pragma once: the OpenCL source loader inlines this file into kernel text.
#ifndef BTF_COMMON_COLOR_TRANSFORMS_H
#define BTF_COMMON_COLOR_TRANSFORMS_H

#ifdef __OPENCL_C_VERSION__
#define BTF_COLOR_FUNCTION static inline
#define BTF_COLOR_BEGIN
#define BTF_COLOR_END
#else
#include <cmath>
#define BTF_COLOR_FUNCTION inline
#define BTF_COLOR_BEGIN   \
  namespace btf::shared { \
  using std::exp2;        \
  using std::log2;        \
  using std::fmax;
#define BTF_COLOR_END }
#endif

/* Transform kinds; the numbers are stored in codeBTF files (docs/formats.md): never renumber. */
#define BTF_TRANSFORM_IDENTITY 0u
#define BTF_TRANSFORM_YCBCR 1u
#define BTF_TRANSFORM_LOGLUV 2u

BTF_COLOR_BEGIN

typedef struct BtfColor3 {
  float c0, c1, c2;
} BtfColor3;

BTF_COLOR_FUNCTION BtfColor3 BtfMakeColor3(float c0, float c1, float c2) {
  BtfColor3 result;
  result.c0 = c0;
  result.c1 = c1;
  result.c2 = c2;
  return result;
}

/* Eq. 3.4 with R', G', B' = 255 * input and every output divided by 255. */
BTF_COLOR_FUNCTION BtfColor3 BtfRgbToYCbCr(BtfColor3 rgb) {
  return BtfMakeColor3(16.0f / 255.0f + (65.738f * rgb.c0 + 129.057f * rgb.c1 + 25.064f * rgb.c2) / 256.0f,
                       128.0f / 255.0f + (-37.945f * rgb.c0 - 74.494f * rgb.c1 + 112.439f * rgb.c2) / 256.0f,
                       128.0f / 255.0f + (112.439f * rgb.c0 - 94.154f * rgb.c1 - 18.285f * rgb.c2) / 256.0f);
}

/* The exact inverse of Eq. 3.4 (Eq. 3.5 to 9 digits, with its two dropped 1e-6 terms kept). */
BTF_COLOR_FUNCTION BtfColor3 BtfYCbCrToRgb(BtfColor3 ycc) {
  const float y = ycc.c0 - 16.0f / 255.0f;
  const float cb = ycc.c1 - 128.0f / 255.0f;
  const float cr = ycc.c2 - 128.0f / 255.0f;
  return BtfMakeColor3(1.164382627f * y - 0.000006686f * cb + 1.596025944f * cr,
                       1.164382627f * y - 0.391761293f * cb - 0.812970299f * cr,
                       1.164382627f * y + 2.017234950f * cb - 0.000001823f * cr);
}

/* Eq. 3.6 then Eq. 3.7 (continuous Le, normalised; see the header comment). */
BTF_COLOR_FUNCTION BtfColor3 BtfRgbToLogLuv(BtfColor3 rgb) {
  const float x = 0.497f * rgb.c0 + 0.339f * rgb.c1 + 0.164f * rgb.c2;
  const float y = 0.256f * rgb.c0 + 0.678f * rgb.c1 + 0.066f * rgb.c2;
  const float z = 0.023f * rgb.c0 + 0.113f * rgb.c1 + 0.864f * rgb.c2;
  const float luminance = fmax(y, 5.421010862e-20f); /* 2^-64 */
  const float l = (log2(luminance) + 64.0f) / 256.0f;
  /* u' = 4x / (-2x + 12y + 3) is 4X / (X + 15Y + 3Z) with x, y the chromaticities. */
  const float d = x + 15.0f * y + 3.0f * z;
  if (!(d > 1e-30f) || !(y > 0.0f)) return BtfMakeColor3(l, 4.0f / 19.0f, 9.0f / 19.0f);
  return BtfMakeColor3(l, 4.0f * x / d, 9.0f * y / d);
}

/* Eq. 3.8 (without +0.5), completed to XYZ, then the exact inverse of Eq. 3.6. */
BTF_COLOR_FUNCTION BtfColor3 BtfLogLuvToRgb(BtfColor3 luv) {
  const float luminance = exp2(luv.c0 * 256.0f - 64.0f);
  float u = luv.c1;
  float v = luv.c2;
  if (!(v > 1e-12f)) {
    u = 4.0f / 19.0f;
    v = 9.0f / 19.0f;
  }
  /* x / y = 9u' / 4v' and (1 - x - y) / y = (12 - 3u' - 20v') / 4v'. */
  const float x = luminance * 9.0f * u / (4.0f * v);
  const float z = luminance * (12.0f - 3.0f * u - 20.0f * v) / (4.0f * v);
  const float y = luminance;
  return BtfMakeColor3(2.688025210f * x - 1.275210084f * y - 0.412815126f * z,
                       -1.020980516f * x + 1.978303711f * y + 0.042676805f * z,
                       0.061974790f * x - 0.224789916f * y + 1.162815126f * z);
}

/* kind: BTF_TRANSFORM_*; inverse: 0 forward (compression), 1 backward (reconstruction). */
BTF_COLOR_FUNCTION BtfColor3 BtfApplyTransform(unsigned int kind, int inverse, BtfColor3 value) {
  if (kind == BTF_TRANSFORM_YCBCR) return inverse ? BtfYCbCrToRgb(value) : BtfRgbToYCbCr(value);
  if (kind == BTF_TRANSFORM_LOGLUV) return inverse ? BtfLogLuvToRgb(value) : BtfRgbToLogLuv(value);
  return value;
}

BTF_COLOR_END

#endif  // BTF_COMMON_COLOR_TRANSFORMS_H
