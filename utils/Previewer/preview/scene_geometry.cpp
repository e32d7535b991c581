// Analytic ray casting: closed-form intersections, so silhouettes and frames are exact and the
// tests can check them against geometry rather than against another rasterizer.
#include "preview/scene_geometry.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace btf::preview {
namespace {

constexpr double kEpsilon = 1e-9;

// u, v and frame on a z-axis surface of revolution at azimuth phi; v from `vCoordinate`.
void AroundZ(SurfaceHit& hit, double phi) {
  hit.u = phi / geometry::kTwoPi;
  hit.tangent = {-std::sin(phi), std::cos(phi), 0.0};
  hit.bitangent = glm::cross(hit.normal, hit.tangent);
}

std::optional<SurfaceHit> Plane(const Object& object, const Ray& ray) {
  const double tilt = object.tiltDeg * geometry::kPi / 180.0;
  SurfaceHit hit;
  hit.tangent = {1, 0, 0};
  hit.normal = {0, -std::sin(tilt), std::cos(tilt)};
  hit.bitangent = glm::cross(hit.normal, hit.tangent);
  const double facing = glm::dot(ray.direction, hit.normal);
  if (facing > -kEpsilon) return std::nullopt;  // parallel, or the back side
  const double t = -glm::dot(ray.origin, hit.normal) / facing;
  if (t <= kEpsilon) return std::nullopt;
  hit.position = ray.origin + t * ray.direction;
  hit.u = glm::dot(hit.position, hit.tangent) / object.size + 0.5;
  hit.v = glm::dot(hit.position, hit.bitangent) / object.size + 0.5;
  if (hit.u < 0 || hit.u > 1 || hit.v < 0 || hit.v > 1) return std::nullopt;
  return hit;
}

std::optional<SurfaceHit> Sphere(const Object& object, const Ray& ray) {
  const double b = glm::dot(ray.origin, ray.direction);
  const double c = glm::dot(ray.origin, ray.origin) - object.radius * object.radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double t = -b - s;  // the near side; a camera inside the sphere sees nothing
  if (t <= kEpsilon) return std::nullopt;
  SurfaceHit hit;
  hit.position = ray.origin + t * ray.direction;
  hit.normal = hit.position / object.radius;
  const double rho = std::hypot(hit.normal.x, hit.normal.y);
  const double phi = rho > 1e-12 ? geometry::WrapAzimuth(std::atan2(hit.normal.y, hit.normal.x)) : 0.0;
  AroundZ(hit, phi);
  // v from the south pole upwards, so that (tangent, bitangent, normal) stays right-handed.
  hit.v = 1.0 - std::atan2(rho, hit.normal.z) / geometry::kPi;
  return hit;
}

std::optional<SurfaceHit> Cylinder(const Object& object, const Ray& ray) {
  const double a = ray.direction.x * ray.direction.x + ray.direction.y * ray.direction.y;
  if (a < kEpsilon) return std::nullopt;  // along the axis: only the (absent) caps
  const double b = ray.origin.x * ray.direction.x + ray.origin.y * ray.direction.y;
  const double c = ray.origin.x * ray.origin.x + ray.origin.y * ray.origin.y - object.radius * object.radius;
  const double disc = b * b - a * c;
  if (disc < 0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / a;
  if (t <= kEpsilon) return std::nullopt;
  SurfaceHit hit;
  hit.position = ray.origin + t * ray.direction;
  // Beyond the ends the ray would go on to the inner side, which has no BTF frame facing out.
  if (std::abs(hit.position.z) > 0.5 * object.height) return std::nullopt;
  hit.normal = {hit.position.x / object.radius, hit.position.y / object.radius, 0.0};
  AroundZ(hit, geometry::WrapAzimuth(std::atan2(hit.normal.y, hit.normal.x)));
  hit.v = hit.position.z / object.height + 0.5;
  return hit;
}

}  // namespace

Ray CameraRay(const Camera& camera, int width, int height, int column, int row) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.position);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const double halfHeight = std::tan(0.5 * camera.fovDeg * geometry::kPi / 180.0);
  const double halfWidth = halfHeight * width / height;
  const double sx = ((column + 0.5) / width * 2.0 - 1.0) * halfWidth;
  const double sy = (1.0 - (row + 0.5) / height * 2.0) * halfHeight;
  return {camera.position, glm::normalize(forward + sx * right + sy * up)};
}

std::optional<SurfaceHit> Intersect(const Object& object, const Ray& ray) {
  switch (object.type) {
    case ObjectType::kPlane:
      return Plane(object, ray);
    case ObjectType::kSphere:
      return Sphere(object, ray);
    case ObjectType::kCylinder:
      return Cylinder(object, ray);
    case ObjectType::kMesh:
      return std::nullopt;  // meshes go through the OpenGL rasterizer only
  }
  return std::nullopt;
}

glm::dvec3 ToLocal(const SurfaceHit& hit, const glm::dvec3& world) {
  return {glm::dot(world, hit.tangent), glm::dot(world, hit.bitangent), glm::dot(world, hit.normal)};
}

}  // namespace btf::preview
