// Ray casting of the analytic objects: per pixel the hit, its local BTF frame and texture (u, v).
// The frame is right-handed with z = outward normal and x, y along increasing u, v (the texture's
// columns and rows), as geometry/coordinates.h requires of the BTF's local frame.
#pragma once

#include "preview/scene.h"

#include <glm/vec3.hpp>

#include <optional>

namespace btf::preview {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};

// Pinhole ray through the centre of pixel (column, row); row 0 is the top of the image.
Ray CameraRay(const Camera& camera, int width, int height, int column, int row);

struct SurfaceHit {
  glm::dvec3 position;
  glm::dvec3 tangent;    // local x: along increasing u
  glm::dvec3 bitangent;  // local y: along increasing v
  glm::dvec3 normal;     // local z: outward
  double u = 0.0, v = 0.0;
};

// The first front-facing hit of the object, or nothing (background, back side, inner side).
std::optional<SurfaceHit> Intersect(const Object& object, const Ray& ray);

// World vector in the hit's local frame.
glm::dvec3 ToLocal(const SurfaceHit& hit, const glm::dvec3& world);

}  // namespace btf::preview
