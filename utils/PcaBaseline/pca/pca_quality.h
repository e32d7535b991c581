// What a pcaBTF is worth: the compression ratio (the Compressor's raw-size convention), its
// reconstruction error against the onionBTF it came from, and its decode back to an onionBTF.
#pragma once

#include "pca/pca_decoder.h"

#include "btfcut/formats/pca_btf.h"

#include <cstdint>
#include <string>

namespace btf::pca {

struct RawSize {
  std::uint64_t bytes = 0;
  std::string basis;  // which counts gave views x lights
};

// views x lights x width x height x channels x (1 byte LDR, 2 bytes HDR) (docs/compressor.md);
// where the file does not know its measured directions, the onion discretization stands in.
RawSize RawBytes(const format::PcaBtf& pca);

struct Quality {
  double rmse = 0;          // over every value of every texel, linear channels
  double relativeRmse = 0;  // rmse / RMS of the onionBTF (the Compressor's figure)
  double maxAbsError = 0;
  double psnrDb = 0;  // 20 log10(peak / rmse), peak = the onionBTF's largest value; inf if exact
  std::uint64_t values = 0;
};

// Decodes every texel and compares with `onionPath`, which must have the same material size,
// channels and discretization (DataError otherwise).
Quality CompareWithOnion(const PcaDecoder& decoder, const format::PcaBtf& pca, const std::string& onionPath);

// Writes the decoded material as an f32 onionBTF (for the Previewer and the quality tools).
void DecodeToOnion(const PcaDecoder& decoder, const format::PcaBtf& pca, const std::string& pcaPath,
                   const std::string& outPath);

}  // namespace btf::pca
