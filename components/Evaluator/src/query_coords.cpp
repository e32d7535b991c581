// Both forms convert with the same shared functions in the same order, so they give the same
// angles bit for bit (GCC contracts nothing into FMA: the clones target AVX2 only); the one-query
// form then takes MakeCoords's branchy taps, which equal the batch's flat ones bit for bit
// (fast_math_test.cpp). The batch form pads its arrays with
// the last query so that every loop runs the whole fixed batch (no remainder loop to vectorise).
#include "query_coords.h"

#include "axis_taps_batch.h"

#include "btfcut/errors.h"
#include "btfcut/util/target_clones.h"
#include "common/onion_slices.h"

#include <algorithm>
#include <cstdint>

namespace btf::eval {

static_assert(kQueryBatch % kAxisTapLanes == 0, "the batch is a whole number of vectors of taps");

namespace {

struct Angles {
  float viewAzimuth, viewElevation, alpha, beta;
};

// The kernels' conversions (evaluate_btf.cl: BTF_SPHERICAL_TO_SLICES, BTF_VIEW_AZIMUTH, ...).
inline Angles SphericalAngles(float viewAzimuth, float viewElevation, float lightAzimuth, float lightElevation) {
  const shared::BtfOnionSlicesF light =
      shared::BtfSphericalToOnionSlicesFastF(viewAzimuth, lightElevation, lightAzimuth);
  return {viewAzimuth, viewElevation, light.alpha, light.beta};
}

inline Angles CartesianAngles(float viewX, float viewY, float viewZ, float lightX, float lightY, float lightZ) {
  const float viewAzimuth = shared::BtfVectorAzimuthFast(viewX, viewY);
  const float viewElevation = shared::BtfVectorElevationFast(viewX, viewY, viewZ);
  const shared::BtfOnionSlicesF slices =
      shared::BtfLightToOnionSlicesFastF(viewAzimuth, shared::BtfDirectionF{lightX, lightY, lightZ});
  return {viewAzimuth, viewElevation, slices.alpha, slices.beta};
}

// Records to angles, the whole batch: structure of arrays, one loop per step.
struct AngleArrays {
  alignas(64) float x[kQueryBatch], y[kQueryBatch];
  alignas(64) float in[6][kQueryBatch];  // the record's floats after x and y
  alignas(64) float viewAzimuth[kQueryBatch], viewElevation[kQueryBatch], alpha[kQueryBatch], beta[kQueryBatch];
};

BTFCUT_AVX2_CLONES void SphericalBatch(AngleArrays& a) {
  for (std::size_t q = 0; q < kQueryBatch; ++q) {
    const Angles r = SphericalAngles(a.in[0][q], a.in[1][q], a.in[2][q], a.in[3][q]);
    a.viewAzimuth[q] = r.viewAzimuth;
    a.viewElevation[q] = r.viewElevation;
    a.alpha[q] = r.alpha;
    a.beta[q] = r.beta;
  }
}

// Two loops: GCC vectorises each half of CartesianAngles, not the whole in one loop.
BTFCUT_AVX2_CLONES void CartesianBatch(AngleArrays& a) {
  for (std::size_t q = 0; q < kQueryBatch; ++q) {
    a.viewAzimuth[q] = shared::BtfVectorAzimuthFast(a.in[0][q], a.in[1][q]);
    a.viewElevation[q] = shared::BtfVectorElevationFast(a.in[0][q], a.in[1][q], a.in[2][q]);
  }
  for (std::size_t q = 0; q < kQueryBatch; ++q) {
    const shared::BtfOnionSlicesF slices =
        shared::BtfLightToOnionSlicesFastF(a.viewAzimuth[q], shared::BtfDirectionF{a.in[3][q], a.in[4][q], a.in[5][q]});
    a.alpha[q] = slices.alpha;
    a.beta[q] = slices.beta;
  }
}

// The taps of the batch, structure of arrays: x, y, then the four angular dimensions.
struct TapArrays {
  alignas(64) std::uint32_t i0[6][kQueryBatch], i1[6][kQueryBatch];
  alignas(64) float w[6][kQueryBatch];
};

// The flags are tested outside the loops, so that the loops the shared functions inline into
// have no branch left (the same tests inside then fold). Everything here is inlined into the
// clones: a lambda or template left as a call would be built for plain x86-64 only.
#define BTFCUT_INLINE __attribute__((always_inline))

template <typename Tap>
BTFCUT_INLINE inline void EachQuery(TapArrays& t, int at, Tap tap) {
  for (std::size_t q = 0; q < kQueryBatch; ++q) {
    const shared::BtfTaps r = tap(q);
    t.i0[at][q] = r.i0;
    t.i1[at][q] = r.i1;
    t.w[at][q] = r.w;
  }
}

BTFCUT_AVX2_CLONES void TexelTapsBatch(const float* u, std::uint32_t size, int wrap, int bilinear, TapArrays& t,
                                       int at) {
  const auto with = [&](int wrapMode, int interpolate) BTFCUT_INLINE {
    EachQuery(t, at,
              [&](std::size_t q) BTFCUT_INLINE { return shared::BtfTexelTapsFlat(u[q], size, wrapMode, interpolate); });
  };
  if (wrap == BTF_WRAP_TILE) {
    bilinear ? with(BTF_WRAP_TILE, 1) : with(BTF_WRAP_TILE, 0);
  } else {
    bilinear ? with(BTF_WRAP_CLAMP, 1) : with(BTF_WRAP_CLAMP, 0);
  }
}

}  // namespace

Coords QueryCoords(const Model& m, const float* q, bool cartesian, int interpolation, int wrap) {
  const Angles a =
      cartesian ? CartesianAngles(q[2], q[3], q[4], q[5], q[6], q[7]) : SphericalAngles(q[2], q[3], q[4], q[5]);
  return MakeCoords(m, q[0], q[1], a.viewAzimuth, a.viewElevation, a.alpha, a.beta, interpolation, wrap);
}

void QueryCoordsBatch(const Model& m, const float* records, std::size_t n, bool cartesian, int interpolation, int wrap,
                      Coords* out) {
  if (n == 0) return;
  if (n > kQueryBatch) throw InternalError("QueryCoordsBatch: more queries than a batch");
  const std::size_t stride = RecordFloats(cartesian);
  AngleArrays a;
  for (std::size_t q = 0; q < kQueryBatch; ++q) {
    const float* r = records + std::min(q, n - 1) * stride;
    a.x[q] = r[0];
    a.y[q] = r[1];
    for (std::size_t k = 0; k + 2 < stride; ++k) a.in[k][q] = r[k + 2];
  }
  if (cartesian) {
    CartesianBatch(a);
  } else {
    SphericalBatch(a);
  }
  TapArrays t;
  const int nearest = interpolation == BTF_INTERP_NEAREST, bilinear = interpolation == BTF_INTERP_FULL;
  TexelTapsBatch(a.x, m.width, wrap, bilinear, t, 0);
  TexelTapsBatch(a.y, m.height, wrap, bilinear, t, 1);
  const float* values[4] = {a.viewAzimuth, a.viewElevation, a.alpha, a.beta};
  for (int k = 0; k < 4; ++k) {
    AxisTapsBatch(m.axes[k].data(), m.counts[k], values[k], kQueryBatch, k == 0, nearest, m.inverseSteps[k],
                  t.i0[2 + k], t.i1[2 + k], t.w[2 + k]);
  }
  for (std::size_t q = 0; q < n; ++q) {
    Coords& c = out[q];
    c.x = shared::BtfMakeTaps(t.i0[0][q], t.i1[0][q], t.w[0][q]);
    c.y = shared::BtfMakeTaps(t.i0[1][q], t.i1[1][q], t.w[1][q]);
    for (int k = 0; k < 4; ++k) c.d[k] = shared::BtfMakeTaps(t.i0[2 + k][q], t.i1[2 + k][q], t.w[2 + k][q]);
  }
}

}  // namespace btf::eval
