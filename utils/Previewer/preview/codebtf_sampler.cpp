// CodeBTF sampler: BtfCoordinate batches become Evaluator CartesianQuery batches. Errors of the
// Evaluator (bad file, OpenCL failure) are rethrown as btfcut errors naming the file.
#include "preview/codebtf_sampler.h"

#include "btfcut/errors.h"
#include "btfcut/geometry/coordinates.h"
#include "btfcut/log.h"

#include <chrono>

namespace btf::preview {
namespace {

constexpr double kDefaultFadeDeg = 75.0;  // the last measured light ring of the 81-direction sets

eval::Material Load(const CodeBtfSamplerOptions& o) {
  eval::Options options;
  options.backend = o.backend;
  options.platform = o.platform;
  options.device = o.device;
  options.materialName = o.materialName;
  options.materialIndex = o.materialIndex;
  try {
    return eval::Material::Load(o.file, options);
  } catch (const eval::Error& e) {
    if (e.Code() == eval::ErrorCode::kData) throw DataError(o.file, "codeBTF", e.what());
    throw Error(fmt::format("{}: the Evaluator failed to load it: {}", o.file, e.what()));
  }
}

}  // namespace

const char* InterpolationName(eval::Interpolation interpolation) {
  switch (interpolation) {
    case eval::Interpolation::kNearest:
      return "nearest";
    case eval::Interpolation::kAngular4D:
      return "4d";
    case eval::Interpolation::kFull6D:
      return "6d";
  }
  return "?";
}

CodeBtfSampler::CodeBtfSampler(CodeBtfSamplerOptions options)
    : options_(std::move(options)), material_(Load(options_)) {
  const eval::MaterialInfo& m = material_.Info();
  info_.name = "codeBTF";
  info_.channelNames = m.channelNames;
  info_.texture = {static_cast<int>(m.width), static_cast<int>(m.height)};
  info_.foreshortening = options_.foreshortening;
  info_.fadeAboveElevation = options_.fadeAboveElevation.value_or(kDefaultFadeDeg * geometry::kPi / 180.0);
  if (m.materials.size() > 1)
    log::Info("codeBTF {}: material '{}' ({} of {})", options_.file, m.name, m.materialIndex, m.materials.size());
  log::Info("codeBTF {}: {}x{} texels, {} channels, {} nodes, {:.1f} KiB codebooks, {} ({:.3f} s to load)",
            options_.file, m.width, m.height, m.channelNames.size(), m.nodes,
            static_cast<double>(m.codebookBytes) / 1024.0,
            material_.UsesOpenCL() ? "OpenCL on " + material_.DeviceName() : std::string("C++ path"),
            material_.LoadSeconds());
}

std::string CodeBtfSampler::Describe() const {
  return fmt::format("codeBTF {}: {} interpolation through the Evaluator ({})", options_.file,
                     InterpolationName(options_.interpolation),
                     material_.UsesOpenCL() ? "OpenCL, " + material_.DeviceName() : std::string("C++ path"));
}

void CodeBtfSampler::Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const {
  const float sx = 1.0f / static_cast<float>(info_.texture.width), sy = 1.0f / static_cast<float>(info_.texture.height);
  std::lock_guard lock(mutex_);
  queries_.resize(coords.size());
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const BtfCoordinate& c = coords[i];
    eval::CartesianQuery& q = queries_[i];
    q.x = c.x * sx;
    q.y = c.y * sy;
    for (int k = 0; k < 3; ++k) {
      q.view[k] = c.view[k];
      q.light[k] = c.light[k];
    }
  }
  const eval::EvalSettings settings{options_.interpolation, eval::Wrap::kTile};
  const auto start = std::chrono::steady_clock::now();
  try {
    material_.Evaluate(std::span<const eval::CartesianQuery>(queries_), out.first(coords.size() * info_.Channels()),
                       settings);
  } catch (const eval::Error& e) {
    throw Error(fmt::format("{}: Evaluate failed: {}", options_.file, e.what()));
  }
  evaluatorSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  evaluatorQueries_ += coords.size();
}

}  // namespace btf::preview
