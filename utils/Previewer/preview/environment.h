// Environment lighting (thesis 6.5.1): a lat-long radiance map, read from EXR/HDR or generated in
// code, approximated by virtual directional lights placed on a Halton (2, 3) sequence.
#pragma once

#include "preview/scene.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace btf::preview {

// Radical inverse of `index` in `base` (the Halton sequence's coordinate), in [0, 1).
double Halton(std::uint64_t index, int base);

struct EnvironmentMap {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width * height * 3, linear radiance, row 0 = zenith

  // Bilinear in the map (azimuth wraps, elevation clamps); `direction` in the world frame.
  glm::dvec3 Radiance(const glm::dvec3& direction) const;
};

// The map of `light`: its file (1 channel is grey, 3 or more use the first three), or the
// procedural "constant" / "sky"; scaled by light.scale. Throws btf::Error naming the file.
EnvironmentMap LoadEnvironment(const EnvironmentLight& light);
// The procedural maps, also for the bundled scene and the tests. "sky": a blue zenith fading to a
// bright horizon, a small warm sun at 40 deg elevation, azimuth 30 deg, and a dark ground.
EnvironmentMap GenerateEnvironment(const std::string& name, int width, int height, double scale);

struct VirtualLight {
  glm::dvec3 direction;           // world, unit, towards the light
  std::array<float, 3> radiance;  // L(direction) * (4 pi / count): the light's share of the sphere
};

// Halton points 1..count mapped uniformly onto the sphere (z = 1 - 2 h2(i), phi = 2 pi h3(i)),
// rotated by rotationDeg about +z. Uniform over the whole sphere because the object's normals
// cover all of it; the renderer drops each light below the local horizon.
std::vector<VirtualLight> HaltonLights(const EnvironmentMap& map, int count, double rotationDeg);

}  // namespace btf::preview
