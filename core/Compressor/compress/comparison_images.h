// Comparison images per texel (thesis 6.3.9.2): a texel's angular data before and after
// compression and their absolute difference x scale, for a quick look at new settings.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "compress/compressor_config.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::compress {

// Image layout: one row per view (thetaV-major, then phiV), one column per light (alpha-major,
// then beta): the onionBTF's sample order, so pixel (row, column) is sample row * width + column.
// Three channels give one RGB image, any other count one grey image per channel (suffix _cK).
// LDR: 8-bit PNG of the values clamped to 0..1 (difference clamped too); HDR: float EXR.
// A listed texel that no material has is a config error at the element (before any work).
void CheckComparisonTexels(const ComparisonImagesConfig& config, std::uint64_t largestTexelCount);

class ComparisonImages {
 public:
  // Creates the directory. `header` fixes the discretization, channels and dynamic range.
  ComparisonImages(const ComparisonImagesConfig& config, const format::OnionBtfHeader& header);
  // Writes <directory>/<material>_texel<N>_{original,compressed,difference}[_cK].{png,exr}
  // (each atomically). `original` and `compressed` are [sample][channel] of one texel.
  void Write(const std::string& material, std::uint64_t texel, std::span<const float> original,
             std::span<const float> compressed) const;
  std::uint32_t Width() const { return width_; }    // lights
  std::uint32_t Height() const { return height_; }  // views

 private:
  void WriteImage(const std::string& stem, std::span<const float> values) const;
  ComparisonImagesConfig config_;
  std::uint32_t width_ = 0, height_ = 0, channels_ = 0;
  bool hdr_ = false;
};

}  // namespace btf::compress
