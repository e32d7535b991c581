// Scene rasterizer: casts each camera once into texture coordinates, local view directions and
// frames, then emits one pass per light by turning that light into every pixel's frame.
#include "preview/scene_rasterizer.h"

#include "btfcut/errors.h"
#include "preview/scene_geometry.h"
#include "preview/scene_lights.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace btf::preview {
namespace {

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SceneRasterizer::SceneRasterizer(Scene scene, TextureInfo texture)
    : scene_(std::move(scene)), texture_(texture), lights_(scene_.lightings.size()) {
  if (scene_.cameras.empty() || scene_.lightings.empty())
    throw Error("a scene needs at least one camera and one lighting");
  if (scene_.object.type == ObjectType::kMesh) throw Error("a mesh object needs <Rasterizer type=\"opengl\">");
  effects_.geometry = GeometryName(scene_.object.type);
  for (const Lighting& l : scene_.lightings) {
    effects_.directionalLights += static_cast<int>(l.directional.size());
    if (l.environment) {
      effects_.environmentMap = true;
      effects_.environmentLights += l.environment->lights;
    }
    if (l.directional.empty() && !l.environment) throw Error(fmt::format("lighting '{}' has no light", l.label));
  }
}

int SceneRasterizer::SubImageCount() const { return SceneSubImageCount(scene_); }

std::vector<std::string> SceneRasterizer::SubImageLabels() const { return SceneSubImageLabels(scene_); }

int SceneRasterizer::PassCount(int subImage) const { return ScenePassCount(scene_, subImage); }

const std::vector<SceneLight>& SceneRasterizer::LightsOf(int lighting) {
  auto& slot = lights_[static_cast<std::size_t>(lighting)];
  if (!slot) slot = BuildSceneLights(scene_.lightings[static_cast<std::size_t>(lighting)], environmentSeconds_);
  return *slot;
}

void SceneRasterizer::CastCamera(int camera) {
  if (castCamera_ == camera) return;
  const auto start = std::chrono::steady_clock::now();
  const Camera& cam = scene_.cameras[static_cast<std::size_t>(camera)];
  const Mapping& m = scene_.mapping;
  surface_.Resize(scene_.width, scene_.height);
  frames_.assign(surface_.PixelCount(), SurfaceFrame{});
  for (int row = 0; row < scene_.height; ++row) {
    for (int column = 0; column < scene_.width; ++column) {
      const std::size_t p = static_cast<std::size_t>(row) * scene_.width + column;
      const Ray ray = CameraRay(cam, scene_.width, scene_.height, column, row);
      auto hit = Intersect(scene_.object, ray);
      if (!hit) continue;
      if (m.orientation == TextureOrientation::kImage) {
        // Rows run against v: the local y axis of the BTF follows them (scene.h, TextureOrientation).
        hit->v = 1.0 - hit->v;
        hit->bitangent = -hit->bitangent;
      }
      double tu = hit->u * m.tilesU + m.offsetU, tv = hit->v * m.tilesV + m.offsetV;
      if (m.tiling == Tiling::kOnce && (tu < 0 || tu >= 1 || tv < 0 || tv >= 1)) continue;
      if (m.tiling == Tiling::kClamp) {
        // Inside the last texel, so that the sampler's repetition never reaches the opposite edge.
        tu = std::clamp(tu, 0.5 / texture_.width, 1.0 - 0.5 / texture_.width);
        tv = std::clamp(tv, 0.5 / texture_.height, 1.0 - 0.5 / texture_.height);
      }
      BtfCoordinate& c = surface_.coords[p];
      c.x = static_cast<float>(tu * texture_.width);
      c.y = static_cast<float>(tv * texture_.height);
      c.view = glm::vec3(glm::normalize(ToLocal(*hit, -ray.direction)));
      c.normal = glm::vec3(hit->normal);
      frames_[p] = {glm::vec3(hit->tangent), glm::vec3(hit->bitangent), glm::vec3(hit->normal)};
      surface_.valid[p] = 1;
    }
  }
  castCamera_ = camera;
  castSeconds_ += Seconds(start);
}

LightPass SceneRasterizer::Pass(int subImage, int pass) {
  const int lighting = subImage % static_cast<int>(scene_.lightings.size());
  CastCamera(subImage / static_cast<int>(scene_.lightings.size()));
  const SceneLight& light = LightsOf(lighting)[static_cast<std::size_t>(pass)];
  LightPass out;
  out.label = light.label;
  out.radiance = light.radiance;
  out.raster = surface_;
  const glm::vec3 l(light.direction);
  for (std::size_t p = 0; p < out.raster.PixelCount(); ++p) {
    if (!out.raster.valid[p]) continue;
    const SurfaceFrame& f = frames_[p];
    out.raster.coords[p].light =
        glm::normalize(glm::vec3(glm::dot(l, f.tangent), glm::dot(l, f.bitangent), glm::dot(l, f.normal)));
  }
  return out;
}

}  // namespace btf::preview
