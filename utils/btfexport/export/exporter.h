// btfexport's work: onionBTF or codeBTF -> Bonn DFMF ("!DFMF08FCR"): the records resampled to Bonn
// sampling (onion_to_bonn.h), then each channel factorised by the PCA baseline's truncated SVD
// (pca/bonn_factorise.h, the Synthesizer's DFMF writer too), written atomically.
#pragma once

#include <cstdint>
#include <string>

namespace btf::exporter {

struct ExportOptions {
  std::string input;              // onionBTF or codeBTF
  std::string output;             // .btf
  std::uint32_t components = 32;  // per channel; 0 = full rank (min(texels, views x lights))
  bool half = false;              // f16 factors, as btflib writes them; default f32
  // The resampled samples and one channel's matrix are held whole (the SVD needs them): above this
  // the export is refused before anything is allocated.
  std::uint64_t memoryBudget = std::uint64_t{4} << 30;
};

struct ExportResult {
  std::uint64_t texels = 0;
  std::uint64_t views = 0;
  std::uint64_t lights = 0;
  std::uint32_t components = 0;
  std::uint64_t clampedTaps = 0;  // (view, light) pairs clamped to the edge of the (alpha, beta) grid
  // Root mean square of (factorised - resampled) over the root mean square of the resampled
  // samples, factors rounded to their stored precision: what the component count and f16 cost.
  double relativeRmse = 0;
  std::uint64_t fileBytes = 0;
};

// Throws DataError naming the input file and field for an unreadable input, btf::Error for an
// impossible option (more components than the rank) or a material beyond the memory budget. Nothing appears at `output`
// on failure.
ExportResult Export(const ExportOptions& options);

}  // namespace btf::exporter
