// The CodeBTF sampler: compressed MLVQ data decoded at random access through the Evaluator's
// public C++ API (btfcut/evaluator.h), one Evaluate call per batch of the renderer's coordinates.
#pragma once

#include "preview/sampler.h"

#include <btfcut/evaluator.h>

#include <algorithm>
#include <mutex>
#include <optional>
#include <string>

namespace btf::preview {

struct CodeBtfSamplerOptions {
  std::string file;
  // nearest: one leaf value; 4d: linear over (view azimuth, view elevation, alpha, beta), nearest
  // texel; 6d: and bilinear between texel centres (thesis 6.4).
  eval::Interpolation interpolation = eval::Interpolation::kAngular4D;
  eval::Backend backend = eval::Backend::kAuto;
  std::string platform;  // OpenCL platform / device as the Evaluator takes them (index or name)
  std::string device;
  // Which material of a set (eval::Options): by name when not empty, else by index.
  std::string materialName;
  std::uint32_t materialIndex = 0;
  Foreshortening foreshortening = Foreshortening::kIncluded;
  std::optional<double> fadeAboveElevation;  // radians; empty: 75 deg, as for onionBTF (data_samplers.h)
};

// Same texture convention as the data samplers: BtfCoordinate x, y in texels, the texture tiling;
// the Evaluator wants [0, 1), so each coordinate is divided by the material's size.
class CodeBtfSampler : public Sampler {
 public:
  explicit CodeBtfSampler(CodeBtfSamplerOptions options);
  const SamplerInfo& Info() const override { return info_; }
  // The renderer calls this from several threads; Material::Evaluate is not const and one OpenCL
  // queue serves every call, so calls are serialised (the Evaluator parallelises each batch itself).
  void Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const override;
  std::string Describe() const override;

  bool UsesOpenCL() const { return material_.UsesOpenCL(); }
  // Seconds inside Material::Evaluate and the queries it answered: evaluations/s of the Evaluator
  // itself, apart from the renderer's accumulation.
  double EvaluatorSeconds() const { return evaluatorSeconds_; }
  // The same without the one-time OpenCL program builds that the first Evaluate of a mode does.
  double EvaluatorSecondsWithoutBuild() const { return std::max(0.0, evaluatorSeconds_ - material_.BuildSeconds()); }
  double EvaluationsPerSecond() const {
    const double s = EvaluatorSecondsWithoutBuild();
    return s > 0 ? static_cast<double>(evaluatorQueries_) / s : 0.0;
  }
  std::uint64_t EvaluatorQueries() const { return evaluatorQueries_; }
  double LoadSeconds() const { return material_.LoadSeconds(); }
  double BuildSeconds() const { return material_.BuildSeconds(); }

 private:
  CodeBtfSamplerOptions options_;
  mutable eval::Material material_;
  SamplerInfo info_;
  mutable std::mutex mutex_;
  mutable std::vector<eval::CartesianQuery> queries_;  // reused under mutex_
  mutable double evaluatorSeconds_ = 0.0;
  mutable std::uint64_t evaluatorQueries_ = 0;
};

const char* InterpolationName(eval::Interpolation interpolation);

}  // namespace btf::preview
