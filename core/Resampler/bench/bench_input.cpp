// resampler_bench_input: writes the benchmark's input, a WIDTHxHEIGHT RGB tempBTF of the 81x81
// UBO2003 directions in u8 + gamma 2.2 (what the Preprocessor makes of UBO2003), from a cheap analytic BRDF.
// Usage: resampler_bench_input OUT.tempBTF [WIDTH HEIGHT]
#include "btfcut/formats/temp_btf.h"
#include "btfcut/geometry/coordinates.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: resampler_bench_input OUT.tempBTF [WIDTH HEIGHT]\n";
    return 2;
  }
  try {
    using namespace btf;
    format::TempBtfHeader header;
    header.material.name = "bench";
    header.material.source = "resampler_bench_input";
    header.material.width = argc == 4 ? static_cast<std::uint32_t>(std::stoul(argv[2])) : 256;
    header.material.height = argc == 4 ? static_cast<std::uint32_t>(std::stoul(argv[3])) : 256;
    header.material.channelNames = {"R", "G", "B"};
    header.encoding = SampleEncoding{SampleType::kU8, Transfer::kGamma, 2.2f};
    const int rings[][2] = {{0, 1}, {15, 6}, {30, 12}, {45, 18}, {60, 20}, {75, 24}};
    for (const auto& ring : rings)
      for (int i = 0; i < ring[1]; ++i)
        header.views.push_back({ring[0] * std::numbers::pi / 180.0, 2.0 * std::numbers::pi * i / ring[1]});
    header.lights = header.views;
    // One record per (view, light) pattern; texels differ by a brightness ramp so blocks differ.
    std::vector<double> shading(header.views.size() * header.lights.size());
    for (std::size_t v = 0; v < header.views.size(); ++v)
      for (std::size_t l = 0; l < header.lights.size(); ++l) {
        const glm::dvec3 a = geometry::SphericalToCartesian(header.views[v]);
        const glm::dvec3 b = geometry::SphericalToCartesian(header.lights[l]);
        const glm::dvec3 h = glm::dvec3(a.x + b.x, a.y + b.y, a.z + b.z);
        const double hz = h.z / std::sqrt(h.x * h.x + h.y * h.y + h.z * h.z);
        shading[v * header.lights.size() + l] = 0.3 * b.z + 0.6 * std::pow(hz, 40.0);
      }
    format::TempBtfWriter writer(argv[1], header);
    const std::size_t rowTexels = header.material.width;
    std::vector<std::byte> row(rowTexels * header.TexelBytes());
    for (std::uint32_t y = 0; y < header.material.height; ++y) {
      for (std::size_t x = 0; x < rowTexels; ++x) {
        const double albedo = 0.4 + 0.6 * static_cast<double>((x * 7 + y * 13) % 64) / 64.0;
        std::byte* out = row.data() + x * header.TexelBytes();
        for (std::size_t s = 0; s < shading.size(); ++s)
          for (int c = 0; c < 3; ++c) {
            const double linear = std::min(1.0, albedo * shading[s] * (1.0 - 0.2 * c));
            out[s * 3 + static_cast<std::size_t>(c)] =
                static_cast<std::byte>(std::lround(255.0 * std::pow(linear, 1.0 / 2.2)));
          }
      }
      writer.AppendRaw(row);
    }
    writer.Commit();
  } catch (const std::exception& e) {
    std::cerr << "resampler_bench_input: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
