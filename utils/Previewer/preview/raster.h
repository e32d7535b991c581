// The BTF coordinate raster that rasterizers produce and samplers consume (thesis 6.5.2): per pixel
// the texture position, view and light in the surface's local frame, and whether anything is there.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace btf::preview {

// One BTF query. Directions follow geometry/coordinates.h: unit vectors in the local frame of the
// surface (z = normal, x = texture columns, y = texture rows), pointing away from the surface.
struct BtfCoordinate {
  float x = 0.0f;  // texture position in texels (continuous; texel i covers [i, i+1))
  float y = 0.0f;
  glm::vec3 view{0, 0, 1};    // towards the camera
  glm::vec3 light{0, 0, 1};   // towards the light
  glm::vec3 normal{0, 0, 1};  // world-space normal: not a BTF coordinate, kept for the Debug sampler
};

// A width x height grid of coordinates; pixels with valid[i] == 0 show nothing (background).
struct CoordinateRaster {
  int width = 0;
  int height = 0;
  std::vector<BtfCoordinate> coords;
  std::vector<std::uint8_t> valid;

  std::size_t PixelCount() const { return static_cast<std::size_t>(width) * height; }
  void Resize(int w, int h) {
    width = w;
    height = h;
    coords.assign(PixelCount(), BtfCoordinate{});
    valid.assign(PixelCount(), 0);
  }
};

// One light's share of a sub-image: the image adds radiance[c] * BTF(coordinates) per pixel.
// A directional light of irradiance E (at normal incidence) has radiance = E; an environment's
// virtual light has radiance = L(direction) * solid angle it stands for.
struct LightPass {
  CoordinateRaster raster;
  std::array<float, 3> radiance{1.0f, 1.0f, 1.0f};  // RGB; applied per channel to 3-channel BTFs
  std::string label;                                // "directional 0", "environment 17", "pattern"
};

// What a rasterizer needs to know about the texture it maps (from the sampler's data).
struct TextureInfo {
  int width = 256;  // texels
  int height = 256;
};

}  // namespace btf::preview
