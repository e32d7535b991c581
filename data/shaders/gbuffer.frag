// G-buffer pass: per pixel the BTF coordinates of the visible surface point: texture (u, v), the
// view direction in the local frame (z = normal, x = along u, y = along v) and the frame itself.
#version 330 core

in vec3 worldPosition;
in vec3 worldNormal;
in vec4 worldTangent;
in vec2 uv;

uniform vec3 uCameraPosition;

layout(location = 0) out vec4 outUv;      // u, v, 1 = covered, 0
layout(location = 1) out vec4 outView;    // local view direction, 0
layout(location = 2) out vec4 outNormal;  // world normal (local z), 0
layout(location = 3) out vec4 outTangent; // world tangent (local x), handedness

void main() {
  // Interpolation shortens the vectors and lets T drift off the normal plane: rebuild an
  // orthonormal frame per pixel (Gram-Schmidt), as the analytic rasterizer's frames are.
  vec3 n = normalize(worldNormal);
  vec3 t = worldTangent.xyz - n * dot(n, worldTangent.xyz);
  float tl = length(t);
  // A degenerate tangent (pole of a sphere mesh): any perpendicular keeps the frame valid.
  t = tl > 1e-6 ? t / tl : normalize(abs(n.x) < 0.9 ? cross(n, vec3(1, 0, 0)) : cross(n, vec3(0, 1, 0)));
  float handedness = worldTangent.w < 0.0 ? -1.0 : 1.0;
  vec3 b = cross(n, t) * handedness;
  vec3 v = normalize(uCameraPosition - worldPosition);
  outUv = vec4(uv, 1.0, 0.0);
  outView = vec4(dot(v, t), dot(v, b), dot(v, n), 0.0);
  outNormal = vec4(n, 0.0);
  outTangent = vec4(t, handedness);
}
