// Environment maps and their virtual lights. Uniform sphere points with equal solid angle keep
// the estimator unbiased for any normal: sum_i L_i * 4 pi / N * f(l_i) -> integral of L f.
#include "preview/environment.h"

#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace btf::preview {

double Halton(std::uint64_t index, int base) {
  double result = 0.0, f = 1.0 / base;
  while (index > 0) {
    result += f * static_cast<double>(index % static_cast<std::uint64_t>(base));
    index /= static_cast<std::uint64_t>(base);
    f /= base;
  }
  return result;
}

glm::dvec3 EnvironmentMap::Radiance(const glm::dvec3& direction) const {
  const geometry::Spherical s = geometry::CartesianToSpherical(direction);
  const double fx = s.azimuth / geometry::kTwoPi * width - 0.5;
  const double fy = std::clamp(s.elevation / geometry::kPi * height - 0.5, 0.0, height - 1.0);
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const double tx = fx - x0, ty = fy - y0;
  glm::dvec3 sum{0.0};
  for (int k = 0; k < 4; ++k) {
    const double w = (k % 2 ? tx : 1 - tx) * (k / 2 ? ty : 1 - ty);
    if (w == 0.0) continue;
    long ix = (static_cast<long>(x0) + k % 2) % width;
    if (ix < 0) ix += width;
    const long iy = std::min<long>(static_cast<long>(y0) + k / 2, height - 1);
    const float* p = rgb.data() + (static_cast<std::size_t>(iy) * width + static_cast<std::size_t>(ix)) * 3;
    sum += w * glm::dvec3(p[0], p[1], p[2]);
  }
  return sum;
}

EnvironmentMap GenerateEnvironment(const std::string& name, int width, int height, double scale) {
  if (width < 2 || height < 1 || width > 8192 || height > 4096)
    throw Error(fmt::format("a {}x{} environment map is outside 2x1 .. 8192x4096", width, height));
  EnvironmentMap map{width, height, std::vector<float>(static_cast<std::size_t>(width) * height * 3)};
  const glm::dvec3 sun =
      geometry::SphericalToCartesian({geometry::kHalfPi - 40.0 * geometry::kPi / 180.0, 30.0 * geometry::kPi / 180.0});
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const geometry::Spherical s{(j + 0.5) / height * geometry::kPi, (i + 0.5) / width * geometry::kTwoPi};
      glm::dvec3 value{1.0};
      if (name == "sky") {
        const glm::dvec3 d = geometry::SphericalToCartesian(s);
        if (d.z >= 0) {
          const double t = std::pow(1.0 - d.z, 3.0);  // 0 at the zenith, 1 at the horizon
          value = glm::mix(glm::dvec3(0.25, 0.45, 0.9), glm::dvec3(1.0, 0.95, 0.9), t);
          // A sun of about 5 deg radius: strong enough to cast a visible highlight.
          if (glm::dot(d, sun) > std::cos(5.0 * geometry::kPi / 180.0)) value = glm::dvec3(40.0, 36.0, 30.0);
        } else {
          value = glm::dvec3(0.12, 0.1, 0.08);
        }
      } else if (name != "constant") {
        throw Error(fmt::format("unknown procedural environment '{}' (constant, sky)", name));
      }
      float* p = map.rgb.data() + (static_cast<std::size_t>(j) * width + i) * 3;
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(value[c] * scale);
    }
  }
  return map;
}

EnvironmentMap LoadEnvironment(const EnvironmentLight& light) {
  if (light.file.empty())
    return GenerateEnvironment(light.generate, light.generateWidth, light.generateHeight, light.scale);
  image::FloatImage image = image::ReadFloat(light.file);
  const int w = image.spec.width, h = image.spec.height, ch = image.spec.channels;
  if (w < 2 || h < 1 || ch < 1) throw DataError(light.file, "", "an environment map needs at least 2x1 pixels");
  EnvironmentMap map{w, h, std::vector<float>(static_cast<std::size_t>(w) * h * 3)};
  for (std::size_t p = 0; p < static_cast<std::size_t>(w) * h; ++p) {
    for (int c = 0; c < 3; ++c) {
      const float v = image.pixels[p * ch + (ch >= 3 ? c : 0)];
      if (!std::isfinite(v) || v < 0)
        throw DataError(light.file, "pixels", fmt::format("pixel {} has radiance {} (must be finite and >= 0)", p, v));
      map.rgb[p * 3 + c] = static_cast<float>(static_cast<double>(v) * light.scale);
    }
  }
  return map;
}

std::vector<VirtualLight> HaltonLights(const EnvironmentMap& map, int count, double rotationDeg) {
  std::vector<VirtualLight> lights;
  lights.reserve(static_cast<std::size_t>(count));
  const double share = 4.0 * geometry::kPi / count;
  const double rotation = rotationDeg * geometry::kPi / 180.0;
  for (int i = 1; i <= count; ++i) {
    const double z = 1.0 - 2.0 * Halton(static_cast<std::uint64_t>(i), 2);
    const double phi = geometry::kTwoPi * Halton(static_cast<std::uint64_t>(i), 3);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const glm::dvec3 mapDirection{r * std::cos(phi), r * std::sin(phi), z};
    // The map is rotated, not the light: the light sits at mapDirection turned by +rotation.
    const glm::dvec3 world{mapDirection.x * std::cos(rotation) - mapDirection.y * std::sin(rotation),
                           mapDirection.x * std::sin(rotation) + mapDirection.y * std::cos(rotation), z};
    const glm::dvec3 radiance = map.Radiance(mapDirection) * share;
    lights.push_back(
        {world, {static_cast<float>(radiance.x), static_cast<float>(radiance.y), static_cast<float>(radiance.z)}});
  }
  return lights;
}

}  // namespace btf::preview
