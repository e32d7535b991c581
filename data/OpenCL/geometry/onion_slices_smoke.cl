// Smoke kernel of common/onion_slices.h: (view, light) spherical directions -> (alpha, beta).
// Checked against btf::geometry's double reference on PoCL by tests/library/geometry.
#include "common/onion_slices.h"

// view, light: (elevation, azimuth) per direction; alphaBeta: (alpha, beta); all radians.
__kernel void OnionSlicesSmoke(__global const float2* view, __global const float2* light, __global float2* alphaBeta,
                               const uint count) {
  const size_t gid = get_global_id(0);
  if (gid >= count) return;  // the global size is rounded up to a multiple of the work-group size
  const BtfOnionSlicesF slices = BtfSphericalToOnionSlicesF(view[gid].y, light[gid].x, light[gid].y);
  alphaBeta[gid] = (float2)(slices.alpha, slices.beta);
}
