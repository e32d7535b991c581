// Onion-Slices (alpha, beta) conversion in float, compiled both as OpenCL C 1.2 (kernels) and as
// C++ (host, tests): one definition. Double reference and contract: btfcut/geometry/onion_slices.h.
//
// Conventions of docs/coordinates.md: z = normal, elevation from the normal, azimuth +x to +y.
// beta = atan2(x', hypot(y', z')) and alpha = atan2(y', z') in the frame whose x' follows the view
// azimuth; alpha = 0 where y' = z' = 0 (beta = +-90 deg). Signed and division-free, unlike thesis
// Eq. 3.1 (acos loses alpha's sign, cos(beta) -> 0 divides by zero). No asin/acos: never NaN.
// Include guards, not #pragma once: the OpenCL source loader inlines this file into kernel text.
#ifndef BTF_COMMON_ONION_SLICES_H
#define BTF_COMMON_ONION_SLICES_H

#ifdef __OPENCL_C_VERSION__
// OpenCL C: C99 inline semantics leave an undefined symbol where the compiler does not inline.
#define BTF_SHARED_FUNCTION static inline
/* The fast variants must be inlined: a call returns its struct as <2 x float>, which stops PoCL's
   work-item loop from being vectorised. */
#define BTF_SHARED_FAST_FUNCTION static inline __attribute__((always_inline))
#define BTF_SIGN_BIT(v) (as_int(v) < 0)
#define BTF_SHARED_BEGIN
#define BTF_SHARED_END
#else
#include <cmath>
#define BTF_SHARED_FUNCTION inline
#define BTF_SHARED_FAST_FUNCTION inline
#define BTF_SIGN_BIT(v) std::signbit(v)
// std:: float overloads of sin, atan2, ... are found unqualified, like OpenCL C's built-ins.
#define BTF_SHARED_BEGIN  \
  namespace btf::shared { \
  using std::atan2;       \
  using std::cos;         \
  using std::floor;       \
  using std::hypot;       \
  using std::sin;         \
  using std::sqrt;
#define BTF_SHARED_END }
#endif

#define BTF_PI_F 3.14159265358979323846f

BTF_SHARED_BEGIN

/* fmax and fmin of floats. OpenCL C: the built-ins. C++: the selects of glibc's generic fmaxf and
   fminf (x where it is at least y or y is NaN, else y), so the values are the library's bit for
   bit (tests/components/evaluator/fast_math_test.cpp), but inline: loops over them vectorise (GCC
   keeps IEEE fmax a call). Other C libraries may give the other zero for fmax(+0, -0): no caller
   here depends on the sign of a zero. */
#ifdef __OPENCL_C_VERSION__
BTF_SHARED_FAST_FUNCTION float BtfMaxF(float x, float y) { return fmax(x, y); }
BTF_SHARED_FAST_FUNCTION float BtfMinF(float x, float y) { return fmin(x, y); }
#else
BTF_SHARED_FAST_FUNCTION float BtfMaxF(float x, float y) { return (x >= y || y != y) ? x : y; }
BTF_SHARED_FAST_FUNCTION float BtfMinF(float x, float y) { return (x <= y || y != y) ? x : y; }
#endif

typedef struct BtfOnionSlicesF {
  float alpha; /* radians, (-pi, pi]; [-pi/2, pi/2] above the horizon */
  float beta;  /* radians, [-pi/2, pi/2] */
} BtfOnionSlicesF;

typedef struct BtfDirectionF {
  float x;
  float y;
  float z;
} BtfDirectionF;

/* (alpha, beta) of a light (x', y', z') given in the view-azimuth frame, any length. */
BTF_SHARED_FUNCTION BtfOnionSlicesF BtfOnionSlicesFromViewFrameF(float x, float y, float z) {
  BtfOnionSlicesF slices;
  slices.beta = atan2(x, hypot(y, z));
  slices.alpha = (y == 0.0f && z == 0.0f) ? 0.0f : atan2(y, z);
  if (slices.alpha == -BTF_PI_F) slices.alpha = BTF_PI_F;
  return slices;
}

/* (alpha, beta) of a light (elevation, azimuth) for a view with azimuth viewAzimuth. */
BTF_SHARED_FUNCTION BtfOnionSlicesF BtfSphericalToOnionSlicesF(float viewAzimuth, float lightElevation,
                                                               float lightAzimuth) {
  /* The azimuth difference directly: fewer roundings than rotating absolute Cartesian ones. */
  const float relativeAzimuth = lightAzimuth - viewAzimuth;
  const float sinElevation = sin(lightElevation);
  return BtfOnionSlicesFromViewFrameF(cos(relativeAzimuth) * sinElevation, sin(relativeAzimuth) * sinElevation,
                                      cos(lightElevation));
}

/* (alpha, beta) of a light direction in surface coordinates, any length. */
BTF_SHARED_FUNCTION BtfOnionSlicesF BtfLightToOnionSlicesF(float viewAzimuth, BtfDirectionF light) {
  const float c = cos(viewAzimuth);
  const float s = sin(viewAzimuth);
  return BtfOnionSlicesFromViewFrameF(c * light.x + s * light.y, -s * light.x + c * light.y, light.z);
}

/* Unit light direction (surface coordinates) of (alpha, beta) for a view azimuth viewAzimuth. */
BTF_SHARED_FUNCTION BtfDirectionF BtfOnionSlicesToLightF(float viewAzimuth, BtfOnionSlicesF slices) {
  const float cosBeta = cos(slices.beta);
  const float x = sin(slices.beta);
  const float y = sin(slices.alpha) * cosBeta;
  const float c = cos(viewAzimuth);
  const float s = sin(viewAzimuth);
  BtfDirectionF light;
  light.x = c * x - s * y;
  light.y = s * x + c * y;
  light.z = cos(slices.alpha) * cosBeta;
  return light;
}

/* ---- Fast variants (the Evaluator's vectorised kernels): straight-line polynomials, no calls, no
   loops, no branches, so that PoCL's work-group vectoriser can run them 8 or 16 work-items wide.
   Only +, -, *, /, sqrt, floor, compares and selects, each exact or correctly rounded in OpenCL C
   and C++ alike, so both languages give the same bits (with FP_CONTRACT off). No fabs or copysign:
   PoCL implements them as integer masks, and its pre-vectoriser SLP pass packs two of those into a
   <2 x i32>, after which the work-item loop is no longer vectorised. Max errors against the
   double reference (tests/components/evaluator/fast_math_test.cpp, 1e6 arguments each):
     BtfFastSinCosF, |x| <= 64 pi: 1.2e-7 absolute; the error grows with |x| (the reduction
       subtracts q * pi / 2 in three parts), still 1e-6 at |x| = 1e5. Non-finite x gives NaN.
     BtfFastAtan2F: 3.0e-7 rad absolute (1.2 ulp of pi at the far end); the C99 special values
       for signed zeros (+-0 or +-pi); NaN gives NaN, infinities are not handled.
     The Onion-Slices conversions below: within 3e-7 rad of the exact float forms above (alpha's
       error times cos(beta): alpha is ill-conditioned towards beta = +-90 deg in both forms),
       which themselves are 4e-6 from the double reference at worst: float inputs limit either.
   Far below what interpolation needs: samples here are 0.26 rad or more apart, so 3e-7 rad moves
   an interpolation weight by about 1e-6. Names differ from the exact
   functions above on purpose: those keep the behaviour tests/library/geometry relies on. */

typedef struct BtfSinCosF {
  float s;
  float c;
} BtfSinCosF;

/* sin and cos of x: x = q pi/2 + r with |r| <= pi/4 (Cody-Waite: pi/2 in three parts whose
   products with an integral q < 2^12 are exact), then Taylor polynomials of degree 9 and 10 on r
   (truncation below 2e-9), then the quadrant q mod 4 swaps and negates. */
BTF_SHARED_FAST_FUNCTION BtfSinCosF BtfFastSinCosF(float x) {
  const float q = floor(x * 0.636619772f + 0.5f);
  /* 1.5703125 has 8 significant bits, 4.83751297e-4 12, 7.54979013e-8 is the float rest. */
  float r = x - q * 1.5703125f;
  r = r - q * 4.83751297e-4f;
  r = r - q * 7.54979013e-8f;
  const float u = r * r;
  float ps = 2.75573192e-6f;
  ps = ps * u - 1.98412698e-4f;
  ps = ps * u + 8.33333333e-3f;
  ps = ps * u - 1.66666667e-1f;
  const float sinR = r + r * (u * ps);
  float pc = -2.75573192e-7f;
  pc = pc * u + 2.48015873e-5f;
  pc = pc * u - 1.38888889e-3f;
  pc = pc * u + 4.16666667e-2f;
  pc = pc * u - 0.5f;
  const float cosR = 1.0f + u * pc;
  /* q mod 4 in float: exact for |q| < 2^24, NaN stays NaN through the selects' arithmetic. */
  const float quadrant = q - 4.0f * floor(q * 0.25f);
  const int swap = quadrant == 1.0f || quadrant == 3.0f;
  const float s = swap ? cosR : sinR;
  const float c = swap ? sinR : cosR;
  BtfSinCosF result;
  result.s = (quadrant == 2.0f || quadrant == 3.0f) ? -s : s;
  result.c = (quadrant == 1.0f || quadrant == 2.0f) ? -c : c;
  return result;
}

/* |x| by a compare (fabs would be an integer mask, see above); -0 stays -0, which no caller minds. */
BTF_SHARED_FAST_FUNCTION float BtfFastAbsF(float x) { return x < 0.0f ? -x : x; }

/* atan2(y, x): t = min / max of |x|, |y| in [0, 1]; above tan(pi/8) the argument becomes
   (t - 1) / (t + 1) and pi/4 is added, so the odd Taylor polynomial of degree 15 runs on
   |t| <= 0.4143 (truncation 1.8e-8); one division either way. */
BTF_SHARED_FAST_FUNCTION float BtfFastAtan2F(float y, float x) {
  const float ay = BtfFastAbsF(y);
  /* |x| by a subtraction, not BtfFastAbsF's negation (the same value: x < 0 here): two identical
     compare-negate-selects side by side were packed into one <2 x float> by the SLP pass that
     runs before PoCL builds its work-item loop (LLVM 15, target haswell), and a vector-typed
     instruction in that loop makes the loop vectoriser give up ("instruction return type cannot
     be vectorized"). docs/evaluator.md, "Performance". */
  const float ax = x < 0.0f ? 0.0f - x : x;
  const int steep = ay > ax;
  const float lo = steep ? ax : ay;
  const float hi = steep ? ay : ax;
  const int upper = lo > 0.414213562f * hi;
  const float num = upper ? lo - hi : lo;
  const float den = upper ? lo + hi : hi;
  /* Both zero: atan2(+-0, +-0) is +-0 or +-pi, which t = 0 and the quadrant steps below give. */
  const float t = den == 0.0f ? 0.0f : num / den;
  const float u = t * t;
  float p = -1.0f / 15.0f;
  p = p * u + 1.0f / 13.0f;
  p = p * u - 1.0f / 11.0f;
  p = p * u + 1.0f / 9.0f;
  p = p * u - 1.0f / 7.0f;
  p = p * u + 1.0f / 5.0f;
  p = p * u - 1.0f / 3.0f;
  float a = t + t * (u * p);
  a = upper ? a + 0.785398163f : a;
  /* pi/2 and pi in two parts each: the subtraction keeps the small result's precision. */
  a = steep ? (1.57079625f - a) + 7.54978995e-8f : a;
  a = (x < 0.0f || (x == 0.0f && BTF_SIGN_BIT(x))) ? (3.14159250f - a) + 1.50995799e-7f : a;
  return BTF_SIGN_BIT(y) ? -a : a;
}

/* BtfOnionSlicesFromViewFrameF with the fast arctangent; (x, y, z) of moderate length (their
   squares must not overflow): callers pass unit vectors or normalise first. */
BTF_SHARED_FAST_FUNCTION BtfOnionSlicesF BtfOnionSlicesFromViewFrameFastF(float x, float y, float z) {
  BtfOnionSlicesF slices;
  slices.beta = BtfFastAtan2F(x, sqrt(y * y + z * z));
  const float alpha = BtfFastAtan2F(y, z);
  slices.alpha = (y == 0.0f && z == 0.0f) ? 0.0f : (alpha == -BTF_PI_F ? BTF_PI_F : alpha);
  return slices;
}

/* BtfSphericalToOnionSlicesF with the fast functions (the same frame: unit length). */
BTF_SHARED_FAST_FUNCTION BtfOnionSlicesF BtfSphericalToOnionSlicesFastF(float viewAzimuth, float lightElevation,
                                                                        float lightAzimuth) {
  const BtfSinCosF relative = BtfFastSinCosF(lightAzimuth - viewAzimuth);
  const BtfSinCosF elevation = BtfFastSinCosF(lightElevation);
  return BtfOnionSlicesFromViewFrameFastF(relative.c * elevation.s, relative.s * elevation.s, elevation.c);
}

/* BtfLightToOnionSlicesF with the fast functions; the light, of any finite length, is divided by
   its largest component first (atan2 does not care about scale, the squares then cannot overflow). */
BTF_SHARED_FAST_FUNCTION BtfOnionSlicesF BtfLightToOnionSlicesFastF(float viewAzimuth, BtfDirectionF light) {
  const BtfSinCosF view = BtfFastSinCosF(viewAzimuth);
  const float m = BtfMaxF(BtfMaxF(BtfFastAbsF(light.x), BtfFastAbsF(light.y)), BtfFastAbsF(light.z));
  const float inv = m > 0.0f ? 1.0f / m : 1.0f;
  const float lx = light.x * inv, ly = light.y * inv;
  return BtfOnionSlicesFromViewFrameFastF(view.c * lx + view.s * ly, -view.s * lx + view.c * ly, light.z * inv);
}

BTF_SHARED_END

#endif /* BTF_COMMON_ONION_SLICES_H */
