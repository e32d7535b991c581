// Example (C++ API): shades a small raster of a BTF-mapped plane lit by one directional light and
// prints the mean colour, plus one importance-sampled light direction.
#include <btfcut/evaluator.h>

#include <cmath>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: shade_plane FILE.codeBTF\n");
    return 2;
  }
  try {
    btf::eval::Options options;
    options.backend = btf::eval::Backend::kCpu;  // the example must run without a GPU
    btf::eval::Material material = btf::eval::Material::Load(argv[1], options);
    const int side = 32;
    std::vector<btf::eval::Query> queries;
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        queries.push_back({(x + 0.5f) / side, (y + 0.5f) / side, 0.3f, 0.6f, 2.0f, 0.4f});
      }
    }
    std::vector<float> rgb(queries.size() * material.Channels());
    material.Evaluate(queries, rgb);
    double mean = 0;
    for (float v : rgb) mean += v;
    mean /= static_cast<double>(rgb.size());
    const auto light = material.LightDistributionAt(0.5f, 0.5f, 0.3f, 0.6f).Sample(0.5f, 0.5f);
    std::printf("channels %u mean %.6f light %.4f %.4f %.4f pdf %.4f\n", material.Channels(), mean, light.direction[0],
                light.direction[1], light.direction[2], light.pdf);
    return 0;
  } catch (const btf::eval::Error& e) {
    std::fprintf(stderr, "shade_plane: %s\n", e.what());
    return 1;
  }
}
