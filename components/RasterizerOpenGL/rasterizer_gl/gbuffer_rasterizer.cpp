// G-buffer rendering: four RGBA32F targets (uv + coverage, local view, normal, tangent +
// handedness) and a depth buffer; back faces culled so only front-facing surface is seen.
#include "rasterizer_gl/gbuffer_rasterizer.h"

#include "btfcut/errors.h"
#include "rasterizer_gl/gl_context.h"

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>

namespace btf::gl {

GBufferRasterizer::GBufferRasterizer(const Mesh& mesh) : program_("gbuffer.vert", "gbuffer.frag") {
  if (mesh.indices.empty()) throw Error("the mesh has no triangles");
  for (const std::uint32_t i : mesh.indices)
    if (i >= mesh.vertices.size()) throw Error("mesh index out of range");
  indexCount_ = static_cast<int>(mesh.indices.size());
  boundingRadius_ = std::max(static_cast<double>(mesh.BoundingRadius()), 1e-6);
  glGenVertexArrays(1, &vertexArray_);
  glBindVertexArray(vertexArray_);
  glGenBuffers(1, &vertexBuffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &indexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(Vertex, position));
  attribute(1, 3, offsetof(Vertex, normal));
  attribute(2, 2, offsetof(Vertex, uv));
  attribute(3, 4, offsetof(Vertex, tangent));
  glBindVertexArray(0);
  CheckGl("uploading the mesh");
}

GBufferRasterizer::~GBufferRasterizer() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &depthBuffer_);
  glDeleteTextures(4, targets_);
  glDeleteBuffers(1, &indexBuffer_);
  glDeleteBuffers(1, &vertexBuffer_);
  glDeleteVertexArrays(1, &vertexArray_);
}

void GBufferRasterizer::Resize(int width, int height) {
  if (width == width_ && height == height_) return;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    throw Error(fmt::format("G-buffer size {}x{} outside 1..{} of this OpenGL driver", width, height, maxSize));
  if (!framebuffer_) {
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(1, &depthBuffer_);
    glGenTextures(4, targets_);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  for (int i = 0; i < 4; ++i) {
    // Float targets: u, v and directions need more than 8 bits to match the analytic rasterizer.
    glBindTexture(GL_TEXTURE_2D, targets_[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glFramebufferTexture2D(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, targets_[i],
                           0);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer_);
  const GLenum drawBuffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                                 GL_COLOR_ATTACHMENT3};
  glDrawBuffers(4, drawBuffers);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw Error(fmt::format("G-buffer framebuffer incomplete (0x{:x})", status));
  CheckGl("allocating the G-buffer");
  width_ = width;
  height_ = height;
}

void GBufferRasterizer::Rasterize(const PinholeCamera& camera, int width, int height, GBuffer& out) {
  const auto start = std::chrono::steady_clock::now();
  Resize(width, height);
  // Depth range from the bounding sphere, so that no part of the object is clipped and depth
  // precision is spent where the object is; a camera inside the sphere keeps a small near plane.
  const double distance = glm::length(camera.position);
  const double farPlane = distance + 2.0 * boundingRadius_;
  const double nearPlane = std::max(distance - 1.01 * boundingRadius_, 1e-4 * farPlane);
  const glm::dmat4 projection =
      glm::perspective(glm::radians(camera.fovDeg), static_cast<double>(width) / height, nearPlane, farPlane);
  const glm::dmat4 view = glm::lookAt(camera.position, camera.target, camera.up);
  const glm::mat4 viewProjection(projection * view);

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width, height);
  glDisable(GL_BLEND);
  glDisable(GL_MULTISAMPLE);  // one sample at the pixel centre, as the ray caster takes
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  const float zero[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) glClearBufferfv(GL_COLOR, i, zero);
  glClear(GL_DEPTH_BUFFER_BIT);
  program_.Use();
  glUniformMatrix4fv(program_.Uniform("uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
  const glm::vec3 eye(camera.position);
  glUniform3fv(program_.Uniform("uCameraPosition"), 1, glm::value_ptr(eye));
  glBindVertexArray(vertexArray_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);

  out.width = width;
  out.height = height;
  const std::size_t pixels = out.PixelCount();
  out.uv.resize(pixels);
  out.view.resize(pixels);
  out.tangent.resize(pixels);
  out.bitangent.resize(pixels);
  out.normal.resize(pixels);
  out.valid.assign(pixels, 0);
  readBack_.resize(pixels * 4 * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  for (int i = 0; i < 4; ++i) {
    glReadBuffer(static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i));
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, readBack_.data() + pixels * 4 * i);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  CheckGl("drawing and reading the G-buffer");

  const float* uv = readBack_.data();
  const float* localView = uv + pixels * 4;
  const float* normal = localView + pixels * 4;
  const float* tangent = normal + pixels * 4;
  for (int glRow = 0; glRow < height; ++glRow) {
    const int row = height - 1 - glRow;  // GL's row 0 is the bottom
    for (int column = 0; column < width; ++column) {
      const std::size_t src = (static_cast<std::size_t>(glRow) * width + column) * 4;
      const std::size_t dst = static_cast<std::size_t>(row) * width + column;
      if (uv[src + 2] < 0.5f) continue;
      out.valid[dst] = 1;
      out.uv[dst] = {uv[src], uv[src + 1]};
      out.view[dst] = glm::normalize(glm::vec3(localView[src], localView[src + 1], localView[src + 2]));
      const glm::vec3 n(normal[src], normal[src + 1], normal[src + 2]);
      const glm::vec3 t(tangent[src], tangent[src + 1], tangent[src + 2]);
      out.normal[dst] = n;
      out.tangent[dst] = t;
      out.bitangent[dst] = glm::cross(n, t) * (tangent[src + 3] < 0.0f ? -1.0f : 1.0f);
    }
  }
  lastSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

GBuffer GBufferRasterizer::Rasterize(const PinholeCamera& camera, int width, int height) {
  GBuffer out;
  Rasterize(camera, width, height, out);
  return out;
}

}  // namespace btf::gl
