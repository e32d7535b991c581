// Writes the Preprocessor benchmark's input: a UBO2003-layout set (81 views x 81 lights, 256x256
// RGB JPEGs, gamma 2.2), with textured content so that JPEG decoding costs what photos cost.
#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Direction {
  int elevation;
  int azimuth;
};

// The 81 directions of the Bonn gonioreflectometer, in running-number order.
std::vector<Direction> Ubo81() {
  std::vector<Direction> result;
  for (const auto& [elevation, count] : {std::pair{0, 1}, {15, 6}, {30, 12}, {45, 18}, {60, 20}, {75, 24}}) {
    for (int k = 0; k < count; ++k) result.push_back({elevation, k * 360 / count});
  }
  return result;
}

float Hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffff) / static_cast<float>(0xffffff);
}

// Value noise, a few octaves: photo-like detail at several scales.
float Noise(int x, int y, std::uint32_t seed) {
  float sum = 0.0f, weight = 0.5f;
  for (int scale = 32; scale >= 2; scale /= 2, weight *= 0.6f) {
    const float fx = static_cast<float>(x) / static_cast<float>(scale);
    const float fy = static_cast<float>(y) / static_cast<float>(scale);
    const auto ix = static_cast<std::uint32_t>(fx), iy = static_cast<std::uint32_t>(fy);
    const float tx = fx - static_cast<float>(ix), ty = fy - static_cast<float>(iy);
    const float a = Hash(ix, iy, seed), b = Hash(ix + 1, iy, seed);
    const float c = Hash(ix, iy + 1, seed), d = Hash(ix + 1, iy + 1, seed);
    sum += weight * ((a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty);
  }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_ubo_bench_set OUT_DIR\n");
    return 2;
  }
  const fs::path root(argv[1]);
  if (fs::exists(root / ".complete")) {
    std::printf("%s: already complete\n", root.c_str());
    return 0;
  }
  constexpr int kSize = 256;
  const std::vector<Direction> directions = Ubo81();
  std::vector<float> albedo(kSize * kSize * 3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      for (int c = 0; c < 3; ++c)
        albedo[(y * kSize + x) * 3 + c] = 0.15f + 0.8f * Noise(x, y, 7u + static_cast<std::uint32_t>(c));
    }
  }
  for (const Direction& view : directions) {
    fs::create_directories(root / fmt::format("tv{:03}_pv{:03}", view.elevation, view.azimuth));
  }
  const int total = static_cast<int>(directions.size() * directions.size());
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  const auto work = [&] {
    std::vector<std::uint8_t> pixels(kSize * kSize * 3);
    for (int index = next++; index < total && !failed; index = next++) {
      const Direction& view = directions[static_cast<std::size_t>(index / 81)];
      const Direction& light = directions[static_cast<std::size_t>(index % 81)];
      const float shade = static_cast<float>(std::cos(light.elevation * std::numbers::pi / 180.0));
      const float shift = static_cast<float>((view.azimuth + light.azimuth) % 360) / 360.0f;
      for (std::size_t i = 0; i < pixels.size(); ++i) {
        const float linear = albedo[i] * shade * (0.8f + 0.2f * shift);
        pixels[i] = static_cast<std::uint8_t>(std::lround(255.0f * std::pow(linear, 1.0f / 2.2f)));
      }
      const fs::path file = root / fmt::format("tv{:03}_pv{:03}", view.elevation, view.azimuth) /
                            fmt::format("{:05} tl{:03} pl{:03} tv{:03} pv{:03}.jpg", index, light.elevation,
                                        light.azimuth, view.elevation, view.azimuth);
      try {
        btf::image::Write(file.string(), kSize, kSize, 3, btf::image::PixelType::kU8, std::as_bytes(std::span(pixels)));
      } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        failed = true;
      }
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  if (failed) return 1;
  std::ofstream(root / ".complete") << total << "\n";
  std::printf("%s: wrote %d images of %dx%d\n", root.c_str(), total, kSize, kSize);
  return 0;
}
