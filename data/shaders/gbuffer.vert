// G-buffer pass of the OpenGL rasterizer (components/RasterizerOpenGL): carries world position,
// texture (u, v) and the tangent frame of each vertex to the fragment shader.
#version 330 core

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;  // xyz: along increasing u; w: +1/-1, sign of B = N x T

uniform mat4 uViewProjection;

out vec3 worldPosition;
out vec3 worldNormal;
out vec4 worldTangent;
out vec2 uv;

void main() {
  // Meshes are given in world space (the scene has one object and no model transform).
  worldPosition = inPosition;
  worldNormal = inNormal;
  worldTangent = inTangent;
  uv = inUv;
  gl_Position = uViewProjection * vec4(inPosition, 1.0);
}
