// The Compressor's quality pass: the written codeBTF decoded (either codec, format::DecodedTexels)
// against the input, texel by texel on the process's threads: RMSE, relative RMSE and mean SSIM
// per texel and channel over its angular samples (Eq. 3.3, k1 0.01, k2 0.03, L = the input's maximum).
#pragma once

#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "compress/texel_groups.h"

#include <cmath>
#include <string>

namespace btf::compress {

// Sums over one material's texels, the written file decoded (DecodedTexels) against the input.
struct QualitySums {
  double error = 0, energy = 0, ssim = 0;  // squared errors, squared inputs, SSIM per texel and channel
  double values = 0, ssimTerms = 0;
  void Add(const QualitySums& o) {
    error += o.error, energy += o.energy, ssim += o.ssim, values += o.values, ssimTerms += o.ssimTerms;
  }
  void Into(double& rmse, double& relativeRmse, double& meanSsim) const {
    rmse = values > 0 ? std::sqrt(error / values) : 0.0;
    relativeRmse = energy > 0 ? std::sqrt(error / energy) : 0.0;
    meanSsim = ssimTerms > 0 ? ssim / ssimTerms : 0.0;
  }
};

// `code` is the material's view (format::SelectMaterial) of the file at `codePath`. The texels in
// kTexelGroups groups on the process's threads, the groups' sums added in order.
QualitySums MeasureQuality(const format::CodeBtf& code, const std::string& codePath, format::OnionBtfReader& onion,
                           HeldTexels* held);

}  // namespace btf::compress
