// The C++ side of the Python package's tests: evaluates binary CartesianQuery records through
// btf::eval::Material::Evaluate, or prints the error Material::Load gives, so that the Python
// results and exception texts can be compared with the C++ API's own.
//
//   evaluate_reference FILE.codeBTF nearest|4d|6d cpu|opencl QUERIES.f32 OUT.f32
//     QUERIES.f32: n x 8 floats (x, y, view xyz, light xyz); OUT.f32: n x channels floats.
//   evaluate_reference FILE.codeBTF --info   prints the metadata (JSON), or the status code and the
//     message Material::Load throws (exit 1)
#include <btfcut/evaluator.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

btf::eval::Interpolation ParseInterpolation(const std::string& s) {
  if (s == "nearest") return btf::eval::Interpolation::kNearest;
  if (s == "6d") return btf::eval::Interpolation::kFull6D;
  return btf::eval::Interpolation::kAngular4D;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[2]) == "--info") {
    try {
      btf::eval::Options options;
      options.backend = btf::eval::Backend::kCpu;
      const auto material = btf::eval::Material::Load(argv[1], options);
      const auto& i = material.Info();
      std::cout << "{\"width\": " << i.width << ", \"height\": " << i.height
                << ", \"channels\": " << material.Channels() << ", \"hdr\": " << (i.hdr ? "true" : "false")
                << ", \"counts\": [" << i.counts[0] << ", " << i.counts[1] << ", " << i.counts[2] << ", " << i.counts[3]
                << "], \"materials\": " << i.materials.size() << "}\n";
      return 0;
    } catch (const btf::eval::Error& e) {
      std::cout << static_cast<int>(e.Code()) << "\n" << e.what();
      return 1;
    }
  }
  if (argc != 6) {
    std::cerr << "usage: evaluate_reference FILE.codeBTF nearest|4d|6d cpu|opencl QUERIES.f32 OUT.f32\n";
    return 2;
  }
  try {
    btf::eval::Options options;
    options.backend = std::string(argv[3]) == "opencl" ? btf::eval::Backend::kOpenCL : btf::eval::Backend::kCpu;
    btf::eval::Material material = btf::eval::Material::Load(argv[1], options);
    std::ifstream in(argv[4], std::ios::binary | std::ios::ate);
    const std::size_t bytes = static_cast<std::size_t>(in.tellg());
    std::vector<btf::eval::CartesianQuery> queries(bytes / sizeof(btf::eval::CartesianQuery));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(queries.data()), static_cast<std::streamsize>(queries.size() * sizeof(queries[0])));
    std::vector<float> out(queries.size() * material.Channels());
    btf::eval::EvalSettings settings;
    settings.interpolation = ParseInterpolation(argv[2]);
    material.Evaluate(queries, out, settings);
    std::ofstream(argv[5], std::ios::binary)
        .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size() * sizeof(float)));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "evaluate_reference: " << e.what() << "\n";
    return 1;
  }
}
