// The Evaluator's master template (thesis 6.4.1.1): the code generator puts every node's
// declarations, globals and functions at the markers below and adds the codebook parameters.
//
// The generator's prelude defines BTF_INTERPOLATION (BTF_INTERP_*), BTF_CHANNELS, BTF_WIDTH,
// BTF_HEIGHT, BTF_COUNT_0..3, BTF_INVERSE_STEP_0..3 and BTF_ROOT (the root's Evaluate_ function); it puts the axis
// tables kBtfAxis0..3 first among the globals. Contraction stays off so that the C++ path (cpu_decoder.cpp), which
// performs the same operations in the same order, agrees to rounding of the built-in functions.
#pragma OPENCL FP_CONTRACT OFF

#include "../common/azimuth_symmetry.h"
#include "../common/color_transforms.h"
#include "../common/onion_slices.h"
#include "evaluator_common.h"

/* The taps of one query in the six dimensions: what every node's function indexes with. */
typedef struct BtfCoords {
  BtfTaps x;
  BtfTaps y;
  BtfTaps d[4]; /* thetaV, phiV, alpha, beta */
} BtfCoords;

typedef struct BtfGlobals BtfGlobals;

/* Every node function is inlined into the kernel: PoCL only vectorises across work-items (and
   keeps the private result arrays in registers) when no call is left; measured 2-3x. */
#define BTF_NODE_FUNCTION static inline __attribute__((always_inline))

//@DECLARATIONS

//@GLOBALS

//@FUNCTIONS

/* Which Onion-Slices conversion the kernels use: the fast straight-line polynomials by default
   (max errors in common/onion_slices.h, far inside the interpolation tolerance), the built-in
   trigonometry with -DBTF_EVAL_PRECISE_MATH (the benchmark's side-by-side reference). */
#ifdef BTF_EVAL_PRECISE_MATH
#define BTF_SPHERICAL_TO_SLICES BtfSphericalToOnionSlicesF
#define BTF_LIGHT_TO_SLICES BtfLightToOnionSlicesF
#define BTF_VIEW_AZIMUTH BtfVectorAzimuth
#define BTF_VIEW_ELEVATION BtfVectorElevation
#else
#define BTF_SPHERICAL_TO_SLICES BtfSphericalToOnionSlicesFastF
#define BTF_LIGHT_TO_SLICES BtfLightToOnionSlicesFastF
#define BTF_VIEW_AZIMUTH BtfVectorAzimuthFast
#define BTF_VIEW_ELEVATION BtfVectorElevationFast
#endif

/* The entry point: one BTF value (BTF_CHANNELS floats) at texture coordinates (x, y), view
   (azimuth, elevation) and a light given in Onion-Slices coordinates. BTF_INVERSE_STEP_k > 0 marks
   a uniform axis (closed-form taps); every step is straight-line code, so that PoCL can run the
   kernel across work-items in vector lanes. */
BTF_NODE_FUNCTION void EvaluateBTF(const BtfGlobals* g, float x, float y, float viewAzimuth, float viewElevation,
                                   BtfOnionSlicesF light, int wrap, float* result) {
  const int nearest = BTF_INTERPOLATION == BTF_INTERP_NEAREST;
  BtfCoords c;
  c.x = BtfTexelTapsFlat(x, BTF_WIDTH, wrap, BTF_INTERPOLATION == BTF_INTERP_FULL);
  c.y = BtfTexelTapsFlat(y, BTF_HEIGHT, wrap, BTF_INTERPOLATION == BTF_INTERP_FULL);
  c.d[0] = BtfAxisTapsFlat(kBtfAxis0, BTF_COUNT_0, viewAzimuth, 1, nearest, BTF_INVERSE_STEP_0);
  c.d[1] = BtfAxisTapsFlat(kBtfAxis1, BTF_COUNT_1, viewElevation, 0, nearest, BTF_INVERSE_STEP_1);
  c.d[2] = BtfAxisTapsFlat(kBtfAxis2, BTF_COUNT_2, light.alpha, 0, nearest, BTF_INVERSE_STEP_2);
  c.d[3] = BtfAxisTapsFlat(kBtfAxis3, BTF_COUNT_3, light.beta, 0, nearest, BTF_INVERSE_STEP_3);
  /* Unrolled here and by the generator: PoCL does not unroll at program build, and an array
     indexed in a loop stays in memory (no vectorisation). */
  _Pragma("unroll") for (int k = 0; k < BTF_CHANNELS; ++k) result[k] = 0.0f;
  BTF_ROOT(&c, g, (__global const uint*)0, result);
}

/* Buffer kernels, one per input form (a runtime branch between them kept PoCL from vectorising).
   The global size is rounded up: the work-items past `count` evaluate the last query again (no
   branch around the body) and only the store is guarded. out: BTF_CHANNELS planes of `count`
   floats (channel-major: one work-item's channels side by side are merged into a <2 x float>
   store by PoCL before its work-item loop is built, and a vector-typed store stops the loop
   vectoriser; the host interleaves). No
   `restrict`: inlined into PoCL's work-item loop it leaves llvm.experimental.noalias.scope.decl
   calls there, which void the loop's parallel annotation and with it the vectorisation. */

/* queries: `count` records of 6 floats (x, y, viewAzimuth, viewElevation, lightAzimuth,
   lightElevation). */
__kernel void EvaluateBuffer(/*@KERNEL_PARAMS@*/ __global const float* queries, uint count, int wrap,
                             __global float* out) {
  const uint id = (uint)get_global_id(0);
  const uint gid = id < count ? id : count - 1u;
  BtfGlobals g;
  //@GLOBALS_INIT
  float result[BTF_CHANNELS];
  __global const float* q = queries + (size_t)gid * 6u;
  EvaluateBTF(&g, q[0], q[1], q[2], q[3], BTF_SPHERICAL_TO_SLICES(q[2], q[5], q[4]), wrap, result);
  if (id < count) {
    _Pragma("unroll") for (int k = 0; k < BTF_CHANNELS; ++k) out[(size_t)k * count + gid] = result[k];
  }
}

/* queries: `count` records of 8 floats (x, y, view xyz, light xyz). */
__kernel void EvaluateBufferCartesian(/*@KERNEL_PARAMS@*/ __global const float* queries, uint count, int wrap,
                                      __global float* out) {
  const uint id = (uint)get_global_id(0);
  const uint gid = id < count ? id : count - 1u;
  BtfGlobals g;
  //@GLOBALS_INIT
  float result[BTF_CHANNELS];
  __global const float* q = queries + (size_t)gid * 8u;
  const float viewAzimuth = BTF_VIEW_AZIMUTH(q[2], q[3]);
  const float viewElevation = BTF_VIEW_ELEVATION(q[2], q[3], q[4]);
  BtfDirectionF light;
  light.x = q[5];
  light.y = q[6];
  light.z = q[7];
  EvaluateBTF(&g, q[0], q[1], viewAzimuth, viewElevation, BTF_LIGHT_TO_SLICES(viewAzimuth, light), wrap, result);
  if (id < count) {
    _Pragma("unroll") for (int k = 0; k < BTF_CHANNELS; ++k) out[(size_t)k * count + gid] = result[k];
  }
}

/* Image variant (for sharing with graphics APIs): coordsA texels (x, y, viewAzimuth,
   viewElevation), coordsB (lightAzimuth, lightElevation, -, -); out gets up to four channels. */
__kernel void EvaluateImage(/*@KERNEL_PARAMS@*/ __read_only image2d_t coordsA, __read_only image2d_t coordsB,
                            __write_only image2d_t out, int wrap) {
  const int2 pixel = (int2)((int)get_global_id(0), (int)get_global_id(1));
  if (pixel.x >= get_image_width(out) || pixel.y >= get_image_height(out)) return;
  const sampler_t s = CLK_NORMALIZED_COORDS_FALSE | CLK_ADDRESS_CLAMP_TO_EDGE | CLK_FILTER_NEAREST;
  const float4 a = read_imagef(coordsA, s, pixel);
  const float4 b = read_imagef(coordsB, s, pixel);
  BtfGlobals g;
  //@GLOBALS_INIT
  float result[BTF_CHANNELS];
  EvaluateBTF(&g, a.x, a.y, a.z, a.w, BTF_SPHERICAL_TO_SLICES(a.z, b.y, b.x), wrap, result);
  float4 v = (float4)(0.0f, 0.0f, 0.0f, 1.0f);
  v.x = result[0];
  if (BTF_CHANNELS > 1) v.y = result[BTF_CHANNELS > 1 ? 1 : 0];
  if (BTF_CHANNELS > 2) v.z = result[BTF_CHANNELS > 2 ? 2 : 0];
  if (BTF_CHANNELS > 3) v.w = result[BTF_CHANNELS > 3 ? 3 : 0];
  write_imagef(out, pixel, v);
}
