// The lights and sub-image bookkeeping every scene rasterizer shares: sub-images are cameras x
// lightings, each a set of light passes (directional lights, then Halton environment lights).
#pragma once

#include "preview/scene.h"

#include <glm/vec3.hpp>

#include <array>
#include <string>
#include <vector>

namespace btf::preview {

struct SceneLight {
  glm::dvec3 direction;  // unit, towards the light, world frame
  std::array<float, 3> radiance;
  std::string label;
};

// The passes of one lighting. Reads and samples its environment map (the only place one is read)
// and adds the seconds that took to `environmentSeconds`.
std::vector<SceneLight> BuildSceneLights(const Lighting& lighting, double& environmentSeconds);

int SceneSubImageCount(const Scene& scene);
std::vector<std::string> SceneSubImageLabels(const Scene& scene);
int ScenePassCount(const Scene& scene, int subImage);

}  // namespace btf::preview
