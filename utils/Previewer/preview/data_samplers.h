// Samplers over the uncompressed intermediate formats: tempBTF (measured directions) and onionBTF
// (Onion-Slices grid). Both load the whole file as linear floats, checked against a memory budget.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "preview/lookup.h"
#include "preview/sampler.h"

#include <optional>
#include <string>
#include <vector>

namespace btf::preview {

struct DataSamplerOptions {
  std::string file;
  SpatialFilter spatial = SpatialFilter::kNearest;  // nearest: 4D, bilinear: 6D
  Foreshortening foreshortening = Foreshortening::kIncluded;
  std::optional<double> fadeAboveElevation;             // radians; empty: from the data (see below)
  std::uint64_t memoryBudget = std::uint64_t{4} << 30;  // linear floats held in memory
};

struct TempBtfSamplerOptions : DataSamplerOptions {
  DirectionFilter directions = DirectionFilter::kNearest;
  int neighbours = 3;  // Shepard only: measured directions blended per view and per light
};

// Interpolates between the measured directions, view and light separately (tempBTF measures the
// same lights for every view), so Shepard weighs k x k samples. Exact at measured directions.
// The fade starts at the highest measured light elevation unless the options say otherwise.
class TempBtfSampler : public Sampler {
 public:
  explicit TempBtfSampler(TempBtfSamplerOptions options);
  const SamplerInfo& Info() const override { return info_; }
  void Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const override;
  std::string Describe() const override;
  const format::TempBtfHeader& Header() const { return header_; }

 private:
  TempBtfSamplerOptions options_;
  SamplerInfo info_;
  format::TempBtfHeader header_;
  DirectionSet views_;
  DirectionSet lights_;
  std::vector<float> data_;
};

enum class OnionFilter { kNearest, kMultilinear };

struct OnionBtfSamplerOptions : DataSamplerOptions {
  OnionFilter angular = OnionFilter::kMultilinear;
  // The grid usually reaches 90 deg, but the Resampler clamped everything above the last measured
  // light ring into it; the 81-direction sets end at 75 deg, hence the default fade.
  static constexpr double kDefaultFadeDeg = 75.0;
};

// Nearest or multilinear (16 grid values) over (view azimuth, view elevation, alpha, beta): view
// azimuth wraps at 2 pi, the others clamp at their end nodes. (alpha, beta) are the Onion-Slices
// coordinates of the light relative to the query's view azimuth (geometry/onion_slices.h). Exact
// on the grid nodes and linear between them along each axis.
class OnionBtfSampler : public Sampler {
 public:
  explicit OnionBtfSampler(OnionBtfSamplerOptions options);
  const SamplerInfo& Info() const override { return info_; }
  void Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const override;
  std::string Describe() const override;
  const format::OnionBtfHeader& Header() const { return header_; }

 private:
  OnionBtfSamplerOptions options_;
  SamplerInfo info_;
  format::OnionBtfHeader header_;
  std::vector<float> data_;
};

}  // namespace btf::preview
