// Fuzz target: a codeBTF through the Evaluator's public API, as a renderer meets one: Load on the
// C++ path, then evaluations in every interpolation mode at fixed queries (NaN must never escape).
#include "btfcut/evaluator.h"
#include "fuzz_input.h"

#include <cmath>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = btf::fuzz::WriteInput("in.codeBTF", data, size);
  try {
    btf::eval::Options options;
    options.backend = btf::eval::Backend::kCpu;
    options.cpuThreads = 1;  // the campaign's one core
    btf::eval::Material material = btf::eval::Material::Load(path, options);
    const std::vector<btf::eval::Query> queries = {{0.1f, 0.2f, 0.0f, 0.0f, 0.0f, 0.0f},
                                                   {0.5f, 0.5f, 1.0f, 0.6f, 4.0f, 1.2f},
                                                   {0.99f, 0.01f, 6.2f, 1.5f, 3.1f, 0.3f},
                                                   {-0.25f, 1.75f, -1.0f, 1.57f, 7.0f, 1.57f}};
    std::vector<float> out(queries.size() * material.Channels());
    for (auto mode : {btf::eval::Interpolation::kNearest, btf::eval::Interpolation::kAngular4D,
                      btf::eval::Interpolation::kFull6D}) {
      for (auto wrap : {btf::eval::Wrap::kTile, btf::eval::Wrap::kClamp}) {
        material.EvaluateCpu(queries, out, {mode, wrap});
        for (float v : out) BTF_FUZZ_ASSERT(!std::isnan(v));
      }
    }
    const btf::eval::LightDistribution d = material.LightDistributionAt(0.5f, 0.5f, 1.0f, 0.5f);
    const btf::eval::LightSample s = d.Sample(0.3f, 0.7f);
    BTF_FUZZ_ASSERT(!std::isnan(s.pdf) && !std::isnan(s.direction[0]));
  } catch (const btf::eval::Error&) {
  }
  return 0;
}
