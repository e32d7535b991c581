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
#define BTF_SHARED_BEGIN
#define BTF_SHARED_END
#else
#include <cmath>
#define BTF_SHARED_FUNCTION inline
// std:: float overloads of sin, atan2, ... are found unqualified, like OpenCL C's built-ins.
#define BTF_SHARED_BEGIN \
  namespace btf::shared { \
  using std::atan2;       \
  using std::cos;         \
  using std::hypot;       \
  using std::sin;
#define BTF_SHARED_END }
#endif

#define BTF_PI_F 3.14159265358979323846f

BTF_SHARED_BEGIN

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
BTF_SHARED_FUNCTION BtfOnionSlicesF BtfSphericalToOnionSlicesF(float viewAzimuth,
                                                               float lightElevation,
                                                               float lightAzimuth) {
  /* The azimuth difference directly: fewer roundings than rotating absolute Cartesian ones. */
  const float relativeAzimuth = lightAzimuth - viewAzimuth;
  const float sinElevation = sin(lightElevation);
  return BtfOnionSlicesFromViewFrameF(cos(relativeAzimuth) * sinElevation,
                                      sin(relativeAzimuth) * sinElevation, cos(lightElevation));
}

/* (alpha, beta) of a light direction in surface coordinates, any length. */
BTF_SHARED_FUNCTION BtfOnionSlicesF BtfLightToOnionSlicesF(float viewAzimuth,
                                                           BtfDirectionF light) {
  const float c = cos(viewAzimuth);
  const float s = sin(viewAzimuth);
  return BtfOnionSlicesFromViewFrameF(c * light.x + s * light.y, -s * light.x + c * light.y,
                                      light.z);
}

/* Unit light direction (surface coordinates) of (alpha, beta) for a view azimuth viewAzimuth. */
BTF_SHARED_FUNCTION BtfDirectionF BtfOnionSlicesToLightF(float viewAzimuth,
                                                         BtfOnionSlicesF slices) {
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

BTF_SHARED_END

#endif /* BTF_COMMON_ONION_SLICES_H */
