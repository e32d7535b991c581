// Reshaper (spec 6.2.1): turns image-major input ([view, light]-major, one image holds every texel)
// into texel-major tempBTF records, out of core when needed, within a fixed memory budget.
#pragma once

#include "preprocess/raw_btf_reader.h"

#include <cstdint>
#include <string>

namespace btf::cli {
class Report;
}
namespace btf::format {
class TempBtfWriter;
}

namespace btf::preprocess {

struct ReshapeOptions {
  std::uint64_t memoryBudget = std::uint64_t{1} << 30;
  unsigned decodeThreads = 2;
  std::string scratchDir;  // the band file of the out-of-core path goes here (removed at once)
  // Count what the process already holds (libraries, decoders: ~130 MiB resident for the
  // executable) against the budget, so that the peak resident size stays within it. Off, only a
  // fixed share is kept back - for tests that force bands with budgets of a few KiB.
  bool countProcessMemory = true;
};

// How the work is split. Both paths share the transpose, so they write identical bytes:
//   in memory:   every image is decoded into one image-major buffer, then transposed;
//   out of core: pass 1 decodes each image once and scatters its rows into `bands` horizontal
//                bands of a scratch file; pass 2 loads one band at a time and transposes it.
struct ReshapePlan {
  bool inMemory = true;
  std::uint32_t bands = 1;
  std::uint32_t rowsPerBand = 0;
  std::uint64_t bandBytes = 0;      // the largest band (the whole set in memory)
  std::uint64_t chunkTexels = 0;    // texel records handed to the writer at a time
  std::uint64_t reservedBytes = 0;  // left for the process itself, the decoders and the writer
  std::uint64_t plannedBytes = 0;   // the most the Reshaper itself holds at once
};

// `processBytes`: what the process holds already (its resident size), used when
// options.countProcessMemory. Throws btf::Error when even one row per band does not fit.
ReshapePlan PlanReshape(const ImageGeometry& geometry, std::uint64_t decodeScratchBytes, const ReshapeOptions& options,
                        std::uint64_t processBytes = 0);

struct ReshapeStats {
  ReshapePlan plan;
  double decodeSeconds = 0.0;
  double transposeSeconds = 0.0;
  std::uint64_t scratchBytes = 0;  // written to the scratch file (0 in memory)
};

// Decodes every image of `reader` exactly once and appends all texel records, in texel order, to
// `writer` (whose header must match the reader's geometry). Does not commit: on an exception
// the caller's writer is abandoned, so no half file appears. `report` may be null.
ReshapeStats Reshape(const RawBtfReader& reader, format::TempBtfWriter& writer, const ReshapeOptions& options,
                     cli::Report* report);

}  // namespace btf::preprocess
