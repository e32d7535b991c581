// OpenGL rasterizer: the G-buffer (texture uv, local view, frame) turned into the Previewer's
// coordinate raster with the scene's mapping, then one pass per light as SceneRasterizer emits.
#include "preview/opengl_rasterizer.h"

#include "btfcut/errors.h"
#include "preview/environment.h"
#include "preview/scene_lights.h"

#if BTFCUT_HAVE_OPENGL
#include "rasterizer_gl/gbuffer_rasterizer.h"
#include "rasterizer_gl/gl_context.h"
#include "rasterizer_gl/mesh.h"
#endif

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>

namespace btf::preview {

#if BTFCUT_HAVE_OPENGL
namespace {

gl::Mesh MeshOf(const Object& object) {
  switch (object.type) {
    case ObjectType::kPlane:
      return gl::MakePlane(object.size, object.tiltDeg);
    case ObjectType::kSphere:
      return gl::MakeSphere(object.radius, object.segments);
    case ObjectType::kCylinder:
      return gl::MakeCylinder(object.radius, object.height, object.segments);
    case ObjectType::kMesh:
      return gl::ReadObj(object.file);
  }
  throw InternalError("unknown object type");
}

// The Previewer's mapping is gaining an orientation (image rows against v, the default, or along
// it); follow it when the member exists, so this file builds against either version of scene.h.
// Its first enumerator (value 0) is the image orientation.
bool RowsRunAgainstV(const Mapping& mapping) {
  return [](const auto& m) {
    if constexpr (requires { m.orientation; })
      return m.orientation == decltype(m.orientation){};
    else
      return false;
  }(mapping);
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

OpenGlRasterizer::OpenGlRasterizer(Scene scene, TextureInfo texture, gl::Context* context)
    : scene_(std::move(scene)), texture_(texture), context_(context), lights_(scene_.lightings.size()) {
  if (scene_.cameras.empty() || scene_.lightings.empty())
    throw Error("a scene needs at least one camera and one lighting");
  if (!context_) {
    ownContext_ = std::make_unique<gl::Context>(gl::ContextOptions{});
    context_ = ownContext_.get();
  }
  context_->MakeCurrent();
  const gl::Mesh mesh = MeshOf(scene_.object);
  triangles_ = mesh.TriangleCount();
  gbuffer_ = std::make_unique<gl::GBufferRasterizer>(mesh);
  frame_ = std::make_unique<gl::GBuffer>();
}

OpenGlRasterizer::~OpenGlRasterizer() {
  // GL objects die with the context that made them current.
  if (context_) context_->MakeCurrent();
  gbuffer_.reset();
}

std::string OpenGlRasterizer::DriverDescription() const { return context_->Description(); }

RasterEffects OpenGlRasterizer::Effects() const {
  RasterEffects effects;
  effects.geometry = GeometryName(scene_.object.type);
  for (const Lighting& l : scene_.lightings) {
    effects.directionalLights += static_cast<int>(l.directional.size());
    if (l.environment) {
      effects.environmentMap = true;
      effects.environmentLights += l.environment->lights;
    }
  }
  return effects;
}

int OpenGlRasterizer::SubImageCount() const { return SceneSubImageCount(scene_); }

std::vector<std::string> OpenGlRasterizer::SubImageLabels() const { return SceneSubImageLabels(scene_); }

int OpenGlRasterizer::PassCount(int subImage) const { return ScenePassCount(scene_, subImage); }

void OpenGlRasterizer::SetCamera(int camera, const Camera& value) {
  scene_.cameras.at(static_cast<std::size_t>(camera)) = value;
  if (castCamera_ == camera) castCamera_ = -1;
}

void OpenGlRasterizer::SetLighting(int lighting, const Lighting& value) {
  if (value.directional.empty() && !value.environment)
    throw Error(fmt::format("lighting '{}' has no light", value.label));
  scene_.lightings.at(static_cast<std::size_t>(lighting)) = value;
  lights_[static_cast<std::size_t>(lighting)].reset();
}

const std::vector<SceneLight>& OpenGlRasterizer::LightsOf(int lighting) {
  auto& slot = lights_[static_cast<std::size_t>(lighting)];
  if (!slot) slot = BuildSceneLights(scene_.lightings[static_cast<std::size_t>(lighting)], environmentSeconds_);
  return *slot;
}

void OpenGlRasterizer::CastCamera(int camera) {
  if (castCamera_ == camera) return;
  const auto start = std::chrono::steady_clock::now();
  const Camera& cam = scene_.cameras[static_cast<std::size_t>(camera)];
  context_->MakeCurrent();
  gbuffer_->Rasterize({cam.position, cam.target, cam.up, cam.fovDeg}, scene_.width, scene_.height, *frame_);
  const Mapping& m = scene_.mapping;
  const bool rowsAgainstV = RowsRunAgainstV(m);
  surface_.Resize(scene_.width, scene_.height);
  for (std::size_t p = 0; p < surface_.PixelCount(); ++p) {
    if (!frame_->valid[p]) continue;
    if (rowsAgainstV) {
      // As SceneRasterizer does for TextureOrientation::kImage: rows run against v and the local y
      // axis follows the rows.
      frame_->uv[p].y = 1.0f - frame_->uv[p].y;
      frame_->bitangent[p] = -frame_->bitangent[p];
      frame_->view[p].y = -frame_->view[p].y;
    }
    // The mapping exactly as SceneRasterizer applies it, so both rasterizers agree texel for texel.
    double tu = frame_->uv[p].x * m.tilesU + m.offsetU, tv = frame_->uv[p].y * m.tilesV + m.offsetV;
    if (m.tiling == Tiling::kOnce && (tu < 0 || tu >= 1 || tv < 0 || tv >= 1)) continue;
    if (m.tiling == Tiling::kClamp) {
      tu = std::clamp(tu, 0.5 / texture_.width, 1.0 - 0.5 / texture_.width);
      tv = std::clamp(tv, 0.5 / texture_.height, 1.0 - 0.5 / texture_.height);
    }
    BtfCoordinate& c = surface_.coords[p];
    c.x = static_cast<float>(tu * texture_.width);
    c.y = static_cast<float>(tv * texture_.height);
    c.view = frame_->view[p];
    c.normal = frame_->normal[p];
    c.light = {0, 0, 1};
    surface_.valid[p] = 1;
  }
  castCamera_ = camera;
  lastCastSeconds_ = Seconds(start);
  castSeconds_ += lastCastSeconds_;
}

const CoordinateRaster& OpenGlRasterizer::Surface(int camera) {
  CastCamera(camera);
  return surface_;
}

LightPass OpenGlRasterizer::Pass(int subImage, int pass) {
  const int lighting = subImage % static_cast<int>(scene_.lightings.size());
  CastCamera(subImage / static_cast<int>(scene_.lightings.size()));
  const SceneLight& light = LightsOf(lighting)[static_cast<std::size_t>(pass)];
  LightPass out;
  out.label = light.label;
  out.radiance = light.radiance;
  out.raster = surface_;
  for (std::size_t p = 0; p < out.raster.PixelCount(); ++p) {
    if (!out.raster.valid[p]) continue;
    const glm::vec3 l(light.direction);
    out.raster.coords[p].light = glm::normalize(
        glm::vec3(glm::dot(l, frame_->tangent[p]), glm::dot(l, frame_->bitangent[p]), glm::dot(l, frame_->normal[p])));
  }
  return out;
}

std::unique_ptr<Rasterizer> MakeOpenGlRasterizer(const Scene& scene, TextureInfo texture) {
  return std::make_unique<OpenGlRasterizer>(scene, texture);
}

#else  // built without components/RasterizerOpenGL

OpenGlRasterizer::OpenGlRasterizer(Scene, TextureInfo, gl::Context*) {
  throw Error("this build has no OpenGL rasterizer (GLFW/libepoxy were missing at configure time)");
}
OpenGlRasterizer::~OpenGlRasterizer() = default;
int OpenGlRasterizer::SubImageCount() const { return 0; }
std::vector<std::string> OpenGlRasterizer::SubImageLabels() const { return {}; }
int OpenGlRasterizer::PassCount(int) const { return 0; }
LightPass OpenGlRasterizer::Pass(int, int) { return {}; }
RasterEffects OpenGlRasterizer::Effects() const { return {}; }
void OpenGlRasterizer::SetCamera(int, const Camera&) {}
void OpenGlRasterizer::SetLighting(int, const Lighting&) {}
const CoordinateRaster& OpenGlRasterizer::Surface(int) { return surface_; }
std::string OpenGlRasterizer::DriverDescription() const { return {}; }
std::unique_ptr<Rasterizer> MakeOpenGlRasterizer(const Scene& scene, TextureInfo texture) {
  return std::make_unique<OpenGlRasterizer>(scene, texture);
}

#endif

}  // namespace btf::preview
