// `previewer compare.xml ORIGINAL COMPRESSED.codeBTF OUT_DIR` (thesis 7.1, 8.4, Appendix B): the
// standard scene rendered from the original and from the codeBTF, their difference, MSSIM and PSNR.
#pragma once

#include "btfcut/cli/report.h"
#include "preview/previewer_config.h"

#include <optional>
#include <string>

namespace btf::preview {

struct CompareResult {
  std::string originalKind;  // "tempBTF" or "onionBTF"
  double mssim = 0.0;        // luminance of the tone-mapped images (what Table 8.3 compares)
  double psnr = 0.0;         // dB over the tone-mapped RGB values, L = 1
  double rmse = 0.0;         // same values
  double linearRmse = 0.0;   // over the linear (EXR) values
  double originalSeconds = 0.0, compressedSeconds = 0.0;  // load + render of each
  RenderStats original, compressed;
  std::uint64_t evaluatorQueries = 0;  // through Material::Evaluate
  double evaluatorSeconds = 0.0;
  bool usedOpenCL = false;
};

// The original's sampler is chosen from its magic: tempBTF (Shepard between measured directions)
// or onionBTF (multilinear grid), with the spatial and angular filters that match `interpolation`,
// so that the two images differ by the compression (and, for a tempBTF, the resampling) only.
// platform / device: the command line's --platform / --device, which win over the config.
CompareResult RunCompare(const CompareConfig& config, const RenderOptions& render,
                         const std::optional<std::string>& platform, const std::optional<std::string>& device,
                         cli::Report* report);

}  // namespace btf::preview
