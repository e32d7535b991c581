// The Onion-Slices grid the Resampler samples: counts and end points of (thetaV, phiV, alpha, beta)
// turned into the explicit coordinate lists an onionBTF header stores (docs/formats.md).
#pragma once

#include "btfcut/formats/onion_btf.h"

namespace btf::resample {

// Angles in radians. Defaults: the thesis' (16, 7, 11, 11) = 13,552 values per channel per texel.
struct DiscretizationParams {
  unsigned viewAzimuths = 16;                    // k * 2 pi / n, k = 0 .. n-1: 0 sampled, 2 pi is the same as 0
  unsigned viewElevations = 7;                   // evenly from 0 (the normal) to maxViewElevation, both included
  unsigned alphas = 11;                          // evenly from -maxAlpha to +maxAlpha, both included
  unsigned betas = 11;                           // evenly from -maxBeta to +maxBeta, both included
  double maxViewElevation = 1.5707963267948966;  // pi/2
  double maxAlpha = 1.5707963267948966;
  double maxBeta = 1.5707963267948966;
};

// Throws btf::Error for counts of 0 or end points outside the onionBTF ranges.
format::OnionDiscretization MakeDiscretization(const DiscretizationParams& params);

}  // namespace btf::resample
