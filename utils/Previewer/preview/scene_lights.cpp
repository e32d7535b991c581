// Light passes of a lighting and the cameras x lightings sub-image layout, shared by the analytic
// and the OpenGL rasterizer so that both render the same passes in the same order.
#include "preview/scene_lights.h"

#include "btfcut/geometry/coordinates.h"
#include "preview/environment.h"

#include <fmt/format.h>

#include <chrono>

namespace btf::preview {

std::vector<SceneLight> BuildSceneLights(const Lighting& l, double& environmentSeconds) {
  std::vector<SceneLight> lights;
  for (std::size_t i = 0; i < l.directional.size(); ++i) {
    const DirectionalLight& d = l.directional[i];
    const glm::dvec3 e = d.color * d.irradiance;
    lights.push_back({geometry::SphericalToCartesian(d.direction),
                      {static_cast<float>(e.x), static_cast<float>(e.y), static_cast<float>(e.z)},
                      fmt::format("directional {}", i)});
  }
  if (l.environment) {
    const auto start = std::chrono::steady_clock::now();
    const EnvironmentMap map = LoadEnvironment(*l.environment);
    int i = 0;
    for (const VirtualLight& v : HaltonLights(map, l.environment->lights, l.environment->rotationDeg))
      lights.push_back({v.direction, v.radiance, fmt::format("environment {}", i++)});
    environmentSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return lights;
}

int SceneSubImageCount(const Scene& scene) { return static_cast<int>(scene.cameras.size() * scene.lightings.size()); }

std::vector<std::string> SceneSubImageLabels(const Scene& scene) {
  std::vector<std::string> labels;
  for (const Camera& c : scene.cameras)
    for (const Lighting& l : scene.lightings) labels.push_back(c.label + " / " + l.label);
  return labels;
}

int ScenePassCount(const Scene& scene, int subImage) {
  const Lighting& l = scene.lightings[static_cast<std::size_t>(subImage) % scene.lightings.size()];
  return static_cast<int>(l.directional.size()) + (l.environment ? l.environment->lights : 0);
}

}  // namespace btf::preview
