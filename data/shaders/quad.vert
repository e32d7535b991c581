// Full-screen quad of the interactive previewer: one triangle covering the viewport, no vertex
// buffer (positions from gl_VertexID), texture coordinates with row 0 at the top of the image.
#version 330 core

out vec2 texCoord;

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  // The evaluated image is stored top row first; flip so that it shows upright.
  texCoord = vec2(p.x, 1.0 - p.y);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
