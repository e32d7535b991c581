// Fuzz target: the Wavefront OBJ reader of the OpenGL rasterizer.
#include "btfcut/errors.h"
#include "fuzz_input.h"
#include "rasterizer_gl/mesh.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.obj", data, size);
  try {
    const btf::gl::Mesh mesh = btf::gl::ReadObj(path);
    BTF_FUZZ_ASSERT(mesh.indices.size() % 3 == 0);
    for (std::uint32_t i : mesh.indices) BTF_FUZZ_ASSERT(i < mesh.vertices.size());
    for (const auto& v : mesh.vertices) {
      BTF_FUZZ_ASSERT(!std::isnan(v.normal.x) && !std::isnan(v.tangent.x) && !std::isnan(v.uv.x));
    }
  } catch (const btf::Error&) {
  }
  return 0;
}
