// The Evaluator's master template (thesis 6.4.1.1): the code generator puts every node's
// declarations, globals and functions at the markers below and adds the codebook parameters.
//
// The generator's prelude defines BTF_INTERPOLATION (BTF_INTERP_*), BTF_CHANNELS, BTF_WIDTH,
// BTF_HEIGHT, BTF_COUNT_0..3, BTF_INVERSE_STEP_0..3, BTF_ROOT (the root's Evaluate_ function),
// BTF_QUERIES (queries per work-item) and BTF_SLOT (the channels of a value array, each a row of
// BTF_QUERIES floats); it puts the axis
// tables kBtfAxis0..3 first among the globals. Contraction stays off so that the C++ path (cpu_decoder.cpp), which
// performs the same operations in the same order, agrees to rounding of the built-in functions.
#pragma OPENCL FP_CONTRACT OFF

#include "../common/azimuth_symmetry.h"
#include "../common/color_transforms.h"
#include "../common/onion_slices.h"
#include "evaluator_common.h"

/* The taps of a work-item's queries in the six dimensions, structure of arrays (element q of
   each array is query q's): what every node's function indexes with. */
typedef struct BtfTapsBatch {
  uint i0[BTF_QUERIES];
  uint i1[BTF_QUERIES];
  float w[BTF_QUERIES]; /* weight of i1; i0 gets 1 - w */
} BtfTapsBatch;

typedef struct BtfCoordsBatch {
  BtfTapsBatch x;
  BtfTapsBatch y;
  BtfTapsBatch d[4]; /* thetaV, phiV, alpha, beta */
} BtfCoordsBatch;

#define BTF_STORE_TAPS(batch, q, taps) \
  (batch).i0[q] = (taps).i0;           \
  (batch).i1[q] = (taps).i1;           \
  (batch).w[q] = (taps).w;

typedef struct BtfGlobals BtfGlobals;

/* One query per work-item: every node function is inlined into the kernel: PoCL only vectorises
   across work-items (and keeps the private result arrays in registers) when no call is left;
   measured 2-3x. Several: each node function is compiled once and called (inlined, the 6D tree's
   64 leaf visits would be 64 copies of the loops: 13.6 s to compile instead of 1.4 s). */
#if BTF_QUERIES > 1
#define BTF_NODE_FUNCTION static __attribute__((noinline))
#else
#define BTF_NODE_FUNCTION static inline __attribute__((always_inline))
#endif

/* The loops over a work-item's queries stay loops: unrolled, the code (and its compile time) would
   grow with BTF_QUERIES, and the core overlaps the iterations' misses either way. The vectoriser
   takes the contiguous ones (forbidding it cost 1.15-1.2x even before the taps, values and
   coordinates were structure of arrays; docs/evaluator.md, session 12). */
#ifdef __clang__
#define BTF_QUERY_LOOP _Pragma("clang loop unroll(disable)")
#else
#define BTF_QUERY_LOOP
#endif

/* The buffer kernels' stores: query first + q's channels, for the queries below `count`. */
#define BTF_STORE_RESULTS(result)                                                                               \
  BTF_QUERY_LOOP for (uint q = 0u; q < BTF_QUERIES && first + q < count; ++q) {                                 \
    _Pragma("unroll") for (int k = 0; k < BTF_CHANNELS; ++k) out[(size_t)k * count + first + q] = result[k][q]; \
  }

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

/* A work-item's queries as texture coordinates (x, y), view (azimuth, elevation) and the light in
   Onion-Slices coordinates (alpha, beta), structure of arrays. */
typedef struct BtfAnglesBatch {
  float x[BTF_QUERIES];
  float y[BTF_QUERIES];
  float viewAzimuth[BTF_QUERIES];
  float viewElevation[BTF_QUERIES];
  float alpha[BTF_QUERIES];
  float beta[BTF_QUERIES];
} BtfAnglesBatch;

#define BTF_STORE_ANGLES(a, q, px, py, azimuth, elevation, light) \
  (a).x[q] = (px);                                                \
  (a).y[q] = (py);                                                \
  (a).viewAzimuth[q] = (azimuth);                                 \
  (a).viewElevation[q] = (elevation);                             \
  (a).alpha[q] = (light).alpha;                                   \
  (a).beta[q] = (light).beta;

/* Their taps, one loop per dimension (each a loop the vectoriser may take on its own).
   BTF_INVERSE_STEP_k > 0 marks a uniform axis (closed-form taps); every step is straight-line code,
   so that PoCL can run the kernel across work-items in vector lanes. */
#define BTF_TAPS_LOOP(field, expression)                   \
  BTF_QUERY_LOOP for (uint q = 0u; q < BTF_QUERIES; ++q) { \
    const BtfTaps t = (expression);                        \
    BTF_STORE_TAPS(c->field, q, t);                        \
  }
BTF_NODE_FUNCTION void BtfBatchCoords(const BtfAnglesBatch* a, int wrap, BtfCoordsBatch* c) {
  const int nearest = BTF_INTERPOLATION == BTF_INTERP_NEAREST;
  BTF_TAPS_LOOP(x, BtfTexelTapsFlat(a->x[q], BTF_WIDTH, wrap, BTF_INTERPOLATION == BTF_INTERP_FULL))
  BTF_TAPS_LOOP(y, BtfTexelTapsFlat(a->y[q], BTF_HEIGHT, wrap, BTF_INTERPOLATION == BTF_INTERP_FULL))
  BTF_TAPS_LOOP(d[0], BtfAxisTapsFlat(kBtfAxis0, BTF_COUNT_0, a->viewAzimuth[q], 1, nearest, BTF_INVERSE_STEP_0))
  BTF_TAPS_LOOP(d[1], BtfAxisTapsFlat(kBtfAxis1, BTF_COUNT_1, a->viewElevation[q], 0, nearest, BTF_INVERSE_STEP_1))
  BTF_TAPS_LOOP(d[2], BtfAxisTapsFlat(kBtfAxis2, BTF_COUNT_2, a->alpha[q], 0, nearest, BTF_INVERSE_STEP_2))
  BTF_TAPS_LOOP(d[3], BtfAxisTapsFlat(kBtfAxis3, BTF_COUNT_3, a->beta[q], 0, nearest, BTF_INVERSE_STEP_3))
}

/* The entry point: the BTF values (BTF_CHANNELS floats each, in result[q]) of the work-item's
   BTF_QUERIES queries, evaluated side by side (see the generator). */
BTF_NODE_FUNCTION void EvaluateBTF(const BtfGlobals* g, const BtfCoordsBatch* c, float (*result)[BTF_QUERIES]) {
  BTF_QUERY_LOOP for (uint q = 0u; q < BTF_QUERIES; ++q) {
    /* Unrolled here and by the generator: PoCL does not unroll at program build, and an array
       indexed in a loop stays in memory (no vectorisation where one query per work-item). */
    _Pragma("unroll") for (int k = 0; k < BTF_CHANNELS; ++k) result[k][q] = 0.0f;
  }
  BTF_ROOT(c, g, (__global const uint* const*)0, result);
}

/* Buffer kernels, one per input form (a runtime branch between them kept PoCL from vectorising).
   A work-item evaluates the queries first .. first + BTF_QUERIES - 1; those past `count` evaluate
   the last query again (no branch around the body) and only the store is guarded. out: BTF_CHANNELS
   planes of `count` floats (channel-major: one work-item's channels side by side are merged into a
   <2 x float> store by PoCL before its work-item loop is built, and a vector-typed store stops the
   loop vectoriser; the host interleaves). No `restrict`: inlined into PoCL's work-item loop it
   leaves llvm.experimental.noalias.scope.decl calls there, which void the loop's parallel
   annotation and with it the vectorisation. */

/* queries: `count` records of 6 floats (x, y, viewAzimuth, viewElevation, lightAzimuth,
   lightElevation). */
__kernel void EvaluateBuffer(/*@KERNEL_PARAMS@*/ __global const float* queries, uint count, int wrap,
                             __global float* out) {
  const uint first = (uint)get_global_id(0) * BTF_QUERIES;
  BtfGlobals g;
  //@GLOBALS_INIT
  BtfAnglesBatch a;
  BTF_QUERY_LOOP for (uint q = 0u; q < BTF_QUERIES; ++q) {
    __global const float* r = queries + (size_t)min(first + q, count - 1u) * 6u;
    const BtfOnionSlicesF light = BTF_SPHERICAL_TO_SLICES(r[2], r[5], r[4]);
    BTF_STORE_ANGLES(a, q, r[0], r[1], r[2], r[3], light);
  }
  BtfCoordsBatch c;
  BtfBatchCoords(&a, wrap, &c);
  float result[BTF_SLOT][BTF_QUERIES];
  EvaluateBTF(&g, &c, result);
  BTF_STORE_RESULTS(result);
}

/* queries: `count` records of 8 floats (x, y, view xyz, light xyz). */
__kernel void EvaluateBufferCartesian(/*@KERNEL_PARAMS@*/ __global const float* queries, uint count, int wrap,
                                      __global float* out) {
  const uint first = (uint)get_global_id(0) * BTF_QUERIES;
  BtfGlobals g;
  //@GLOBALS_INIT
  BtfAnglesBatch a;
  BTF_QUERY_LOOP for (uint q = 0u; q < BTF_QUERIES; ++q) {
    __global const float* r = queries + (size_t)min(first + q, count - 1u) * 8u;
    const float viewAzimuth = BTF_VIEW_AZIMUTH(r[2], r[3]);
    const float viewElevation = BTF_VIEW_ELEVATION(r[2], r[3], r[4]);
    BtfDirectionF light;
    light.x = r[5];
    light.y = r[6];
    light.z = r[7];
    const BtfOnionSlicesF slices = BTF_LIGHT_TO_SLICES(viewAzimuth, light);
    BTF_STORE_ANGLES(a, q, r[0], r[1], viewAzimuth, viewElevation, slices);
  }
  BtfCoordsBatch c;
  BtfBatchCoords(&a, wrap, &c);
  float result[BTF_SLOT][BTF_QUERIES];
  EvaluateBTF(&g, &c, result);
  BTF_STORE_RESULTS(result);
}

/* Image variant (for sharing with graphics APIs): coordsA texels (x, y, viewAzimuth,
   viewElevation), coordsB (lightAzimuth, lightElevation, -, -); out gets up to four channels. A
   work-item evaluates the pixels (x * BTF_QUERIES + q, y) of one row; those past its end repeat
   the row's last pixel and are not written. */
__kernel void EvaluateImage(/*@KERNEL_PARAMS@*/ __read_only image2d_t coordsA, __read_only image2d_t coordsB,
                            __write_only image2d_t out, int wrap) {
  const int width = get_image_width(out);
  const int first = (int)get_global_id(0) * (int)BTF_QUERIES;
  const int row = (int)get_global_id(1);
  if (first >= width || row >= get_image_height(out)) return;
  const sampler_t s = CLK_NORMALIZED_COORDS_FALSE | CLK_ADDRESS_CLAMP_TO_EDGE | CLK_FILTER_NEAREST;
  BtfGlobals g;
  //@GLOBALS_INIT
  BtfAnglesBatch angles;
  BTF_QUERY_LOOP for (int q = 0; q < (int)BTF_QUERIES; ++q) {
    const int2 at = (int2)(min(first + q, width - 1), row);
    const float4 a = read_imagef(coordsA, s, at);
    const float4 b = read_imagef(coordsB, s, at);
    const BtfOnionSlicesF light = BTF_SPHERICAL_TO_SLICES(a.z, b.y, b.x);
    BTF_STORE_ANGLES(angles, q, a.x, a.y, a.z, a.w, light);
  }
  BtfCoordsBatch c;
  BtfBatchCoords(&angles, wrap, &c);
  float result[BTF_SLOT][BTF_QUERIES];
  EvaluateBTF(&g, &c, result);
  BTF_QUERY_LOOP for (int q = 0; q < (int)BTF_QUERIES && first + q < width; ++q) {
    float4 v = (float4)(0.0f, 0.0f, 0.0f, 1.0f);
    v.x = result[0][q];
    if (BTF_CHANNELS > 1) v.y = result[BTF_CHANNELS > 1 ? 1 : 0][q];
    if (BTF_CHANNELS > 2) v.z = result[BTF_CHANNELS > 2 ? 2 : 0][q];
    if (BTF_CHANNELS > 3) v.w = result[BTF_CHANNELS > 3 ? 3 : 0][q];
    write_imagef(out, (int2)(first + q, row), v);
  }
}
