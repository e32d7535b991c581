// Query points of the Onion-Slices grid with the outside treatment applied, and the measured
// samples as reference points. Light directions come from geometry/onion_slices (Eq. 3.2).
#include "resample/query_set.h"

#include "btfcut/geometry/onion_slices.h"

#include <algorithm>

namespace btf::resample {

MeasuredRange MeasuredRange::Of(const format::TempBtfHeader& header) {
  MeasuredRange range;
  for (const auto& view : header.views) range.maxViewElevation = std::max(range.maxViewElevation, view.elevation);
  for (const auto& light : header.lights) range.maxLightElevation = std::max(range.maxLightElevation, light.elevation);
  return range;
}

QuerySet MakeQueries(const format::OnionDiscretization& grid, const MeasuredRange& range, const OutsidePolicy& policy,
                     const SampleSpace& space) {
  QuerySet queries;
  const std::size_t count = grid.ValuesPerChannel();
  queries.features.reserve(count);
  queries.zero.reserve(count);
  for (const double viewAzimuth : grid.viewAzimuths) {
    for (const double viewElevation : grid.viewElevations) {
      geometry::Spherical view{viewElevation, viewAzimuth};
      bool zero = false;
      const bool viewOutside = viewElevation > range.maxViewElevation + kOutsideTolerance;
      if (viewOutside) {
        if (policy.view == OutsideTreatment::kClamp) view.elevation = range.maxViewElevation;
        if (policy.view == OutsideTreatment::kZero) zero = true;
      }
      for (const double alpha : grid.alphas) {
        for (const double beta : grid.betas) {
          // The light's frame follows the grid's view azimuth (not a clamped one: only elevations move).
          geometry::Spherical light = geometry::OnionSlicesToSpherical(viewAzimuth, {alpha, beta});
          bool lightZero = false;
          const bool lightOutside = light.elevation > range.maxLightElevation + kOutsideTolerance;
          if (lightOutside) {
            if (policy.light == OutsideTreatment::kClamp) light.elevation = range.maxLightElevation;
            if (policy.light == OutsideTreatment::kZero) lightZero = true;
          }
          queries.viewOutside += viewOutside ? 1 : 0;
          queries.lightOutside += lightOutside ? 1 : 0;
          queries.features.push_back(Embed(space, view, light));
          queries.zero.push_back(zero || lightZero ? 1 : 0);
        }
      }
    }
  }
  return queries;
}

std::vector<Feature> MakeReferences(const format::TempBtfHeader& header, const SampleSpace& space) {
  std::vector<Feature> references;
  references.reserve(header.views.size() * header.lights.size());
  for (const auto& view : header.views) {
    for (const auto& light : header.lights) references.push_back(Embed(space, view, light));
  }
  return references;
}

const char* ToString(OutsideTreatment treatment) {
  switch (treatment) {
    case OutsideTreatment::kClamp:
      return "clamp";
    case OutsideTreatment::kZero:
      return "zero";
    case OutsideTreatment::kExtrapolate:
      return "extrapolate";
  }
  return "?";
}

}  // namespace btf::resample
