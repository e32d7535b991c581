// A preview scene as typed values: camera(s), one analytic object with its BTF mapping, and one or
// more lighting setups. Sub-images are every camera under every lighting (cameras outer).
// Read from XML by ParseScene (previewer_config.cpp); world frame: z up, right-handed.
#pragma once

#include "btfcut/geometry/coordinates.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace btf::preview {

struct Camera {
  std::string label;
  glm::dvec3 position{0, -3, 3};
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 0, 1};
  double fovDeg = 40.0;  // vertical field of view of the pinhole
};

enum class ObjectType { kPlane, kSphere, kCylinder, kMesh };

// The name the scene XML and the effects report use for it.
inline const char* GeometryName(ObjectType type) {
  switch (type) {
    case ObjectType::kPlane:
      return "plane";
    case ObjectType::kSphere:
      return "sphere";
    case ObjectType::kCylinder:
      return "cylinder";
    case ObjectType::kMesh:
      return "mesh";
  }
  return "?";
}

// plane: a size x size square through the origin, normal +z tilted by tiltDeg about +x;
// sphere: radius about the origin; cylinder: radius, height along z centred on the origin, the
// side only (no caps; the inner side seen through the openings is masked out).
// mesh (type="opengl" only): a Wavefront OBJ in world coordinates, its (u, v) as the object's.
// segments: how finely the OpenGL rasterizer tessellates a sphere or cylinder around z.
struct Object {
  ObjectType type = ObjectType::kPlane;
  double size = 2.0;
  double tiltDeg = 0.0;
  double radius = 1.0;
  double height = 2.0;
  std::string file;    // mesh
  int segments = 256;  // sphere, cylinder under the OpenGL rasterizer
};

enum class Tiling { kRepeat, kClamp, kOnce };

// How texture rows run on the object. The BTF frame is right-handed with x along columns, y along
// rows and z out of the surface (docs/coordinates.md), so a front view that keeps that frame shows
// row 0 at the bottom: the data sets' images upside down. kImage (default) maps row 0 to v = 1, the
// top of a plane seen with its +y up and the north pole of a sphere, and hands the sampler the
// local y axis along increasing rows (minus the surface's v direction), so lighting stays consistent
// with the texture as the data sets show it. kFrame keeps rows along v (the earlier behaviour).
enum class TextureOrientation { kImage, kFrame };

// The object's (u, v) in [0, 1]^2 become texture positions (u * tilesU + offsetU) * width,
// (v' * tilesV + offsetV) * height with v' = 1 - v (kImage) or v (kFrame). repeat: the texture tiles; clamp: one tile,
// edges stretched; once: one tile, the rest masked out.
struct Mapping {
  double tilesU = 1.0, tilesV = 1.0;
  double offsetU = 0.0, offsetV = 0.0;
  Tiling tiling = Tiling::kRepeat;
  TextureOrientation orientation = TextureOrientation::kImage;
};

struct DirectionalLight {
  geometry::Spherical direction;  // world, towards the light: elevation from +z, azimuth from +x
  double irradiance = 1.0;        // at normal incidence, in the units the BTF was measured with
  glm::dvec3 color{1, 1, 1};
};

// A lat-long (equirectangular) radiance map: column = azimuth / 2 pi from +x towards +y, row =
// elevation from +z (top row = zenith), approximated by `lights` virtual directional lights on a
// Halton (2, 3) sequence over the sphere (thesis 6.5.1), each carrying L(direction) * 4 pi / lights.
struct EnvironmentLight {
  std::string file;      // EXR / HDR; or, when empty, the procedural map `generate`
  std::string generate;  // "constant" (radiance = scale everywhere) | "sky" (sky, sun, ground)
  int generateWidth = 64, generateHeight = 32;
  int lights = 256;
  double scale = 1.0;        // multiplies the map's radiance
  double rotationDeg = 0.0;  // about +z
};

struct Lighting {
  std::string label;
  std::vector<DirectionalLight> directional;
  std::optional<EnvironmentLight> environment;
};

struct Scene {
  int width = 256, height = 256;
  std::vector<Camera> cameras;
  Object object;
  Mapping mapping;
  std::vector<Lighting> lightings;
};

}  // namespace btf::preview
