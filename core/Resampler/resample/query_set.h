// The measured samples (references) and the Onion-Slices grid points (queries) as points of the
// sample space, with the configured treatment of queries outside what was measured.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "resample/sample_space.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace btf::resample {

// What happens to a query whose view (or light) elevation is above the highest measured one.
// Light directions of the grid never fall below the horizon (|alpha|, |beta| <= pi/2 gives z >= 0);
// a light above the measured ring is "outside" in the same way.
enum class OutsideTreatment {
  kClamp,        // move the direction along its meridian down to the highest measured elevation
  kZero,         // the value is 0 (all channels)
  kExtrapolate,  // no treatment: the interpolator uses the nearest measured samples as they are
};

struct OutsidePolicy {
  OutsideTreatment view = OutsideTreatment::kClamp;
  OutsideTreatment light = OutsideTreatment::kClamp;
};

// The highest view and light elevations of a measurement (radians).
struct MeasuredRange {
  double maxViewElevation = 0.0;
  double maxLightElevation = 0.0;
  static MeasuredRange Of(const format::TempBtfHeader& header);
};

// One point per grid value, in onionBTF order [thetaV][phiV][alpha][beta].
struct QuerySet {
  std::vector<Feature> features;
  std::vector<std::uint8_t> zero;  // 1: the value is 0 (OutsideTreatment::kZero)
  std::size_t viewOutside = 0;     // queries whose view elevation is above the measured ones
  std::size_t lightOutside = 0;    // ... whose light elevation is
  std::size_t Size() const { return features.size(); }
};

// Directions below this much above the measured maximum count as inside (rounding of degrees).
inline constexpr double kOutsideTolerance = 1e-9;

QuerySet MakeQueries(const format::OnionDiscretization& grid, const MeasuredRange& range, const OutsidePolicy& policy,
                     const SampleSpace& space);

// One reference per measured (view, light) pair, index = view * lights + light: the sample's
// position in a tempBTF texel record divided by the channel count.
std::vector<Feature> MakeReferences(const format::TempBtfHeader& header, const SampleSpace& space);

const char* ToString(OutsideTreatment treatment);

}  // namespace btf::resample
