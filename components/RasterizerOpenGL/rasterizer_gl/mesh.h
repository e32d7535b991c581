// Triangle meshes for the OpenGL rasterizer: procedural plane, sphere and cylinder with the exact
// (u, v) and frames of the analytic objects (scene_geometry.cpp), and a strict Wavefront OBJ reader.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace btf::gl {

// One vertex: world position, outward unit normal, texture (u, v) in [0, 1] per tile, and the
// tangent along increasing u with w = +1 when bitangent = normal x tangent (along increasing v).
struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
};

// Triangles wound counter-clockwise seen from outside (the side the normal points to): the
// rasterizer culls back faces, as the analytic rasterizer shows only front-facing hits.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle
  std::size_t TriangleCount() const { return indices.size() / 3; }
  // Radius about the origin that contains every vertex (for the camera's depth range).
  float BoundingRadius() const;
};

// size x size square through the origin, normal +z tilted by tiltDeg about +x.
Mesh MakePlane(double size, double tiltDeg);
// u = azimuth / 2 pi from +x, v from the south pole (0) to the north pole (1); `segments` around
// z, segments / 2 rings.
Mesh MakeSphere(double radius, int segments);
// Side only, height along z centred on the origin; u as for the sphere, v = z / height + 0.5.
Mesh MakeCylinder(double radius, double height, int segments);

// Wavefront OBJ: `v x y z`, `vt u v`, `vn x y z`, `f` with v/vt/vn on every corner (polygons are
// fanned into triangles; negative indices count back); `o g s usemtl mtllib` and comments are
// ignored; anything else, a missing part or an index out of range is a btf::DataError naming
// file:line. Tangents come from the (u, v) of the triangles around each vertex.
Mesh ReadObj(const std::string& path);
Mesh ParseObj(const std::string& text, const std::string& fileName);
// For tests and for saving procedural meshes: positions, uvs, normals, faces v/vt/vn.
std::string FormatObj(const Mesh& mesh);

// Per-vertex tangents from the triangles' (u, v) derivatives, orthogonalised against the normals.
void ComputeTangents(Mesh& mesh);

}  // namespace btf::gl
