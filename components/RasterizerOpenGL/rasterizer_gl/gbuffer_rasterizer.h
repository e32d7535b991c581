// The OpenGL rasterizer's core: draws a mesh under a pinhole camera into an offscreen G-buffer and
// reads back, per pixel, texture (u, v), the local view direction and the local frame (world).
#pragma once

#include "rasterizer_gl/mesh.h"
#include "rasterizer_gl/program.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace btf::gl {

// The pinhole of preview::Camera (scene_geometry.cpp's CameraRay): vertical field of view, pixel
// centres at (column + 0.5, row + 0.5), row 0 at the top.
struct PinholeCamera {
  glm::dvec3 position{0, -3, 3};
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 0, 1};
  double fovDeg = 40.0;
};

// Row-major, row 0 at the top (as images and CoordinateRaster are; GL's bottom-up rows are
// flipped on read-back). Vectors are unit; meaningless where valid[p] == 0.
struct GBuffer {
  int width = 0, height = 0;
  std::vector<glm::vec2> uv;         // the mesh's (u, v)
  std::vector<glm::vec3> view;       // towards the camera, local frame (z = normal)
  std::vector<glm::vec3> tangent;    // local x in world space
  std::vector<glm::vec3> bitangent;  // local y in world space
  std::vector<glm::vec3> normal;     // local z in world space
  std::vector<std::uint8_t> valid;   // 1 where a front face was drawn
  std::size_t PixelCount() const { return static_cast<std::size_t>(width) * height; }
};

// Needs a current context (gl::Context) for its whole life. Reuses its framebuffer while the size
// stays, so an interactive loop pays for allocation once.
class GBufferRasterizer {
 public:
  explicit GBufferRasterizer(const Mesh& mesh);
  ~GBufferRasterizer();
  GBufferRasterizer(const GBufferRasterizer&) = delete;
  GBufferRasterizer& operator=(const GBufferRasterizer&) = delete;

  void Rasterize(const PinholeCamera& camera, int width, int height, GBuffer& out);
  GBuffer Rasterize(const PinholeCamera& camera, int width, int height);
  // Seconds of the last Rasterize: drawing plus read-back (glReadPixels waits for the draw).
  double LastSeconds() const { return lastSeconds_; }

 private:
  void Resize(int width, int height);

  Program program_;
  unsigned vertexArray_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0;
  unsigned framebuffer_ = 0, depthBuffer_ = 0;
  unsigned targets_[4] = {0, 0, 0, 0};
  int indexCount_ = 0;
  double boundingRadius_ = 1.0;
  int width_ = 0, height_ = 0;
  std::vector<float> readBack_;
  double lastSeconds_ = 0.0;
};

}  // namespace btf::gl
