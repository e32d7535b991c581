// Tiny onionBTF files written directly for the PCA baseline tests: a known rank, constant or
// black texels, HDR ranges; and the decode of a pcaBTF compared with its onionBTF.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "pca/pca_compress.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::test {

// width x height texels over counts (thetaV, phiV, alpha, beta) with uniform steps inside the
// onionBTF's ranges; RGB (3 channels) or band0..; HDR when `hdr`.
format::OnionBtfHeader TinyOnionHeader(std::uint32_t width, std::uint32_t height, const std::uint32_t (&counts)[4],
                                       std::uint32_t channels = 3, bool hdr = false);

// Values of exactly `rank` texel-varying terms around a shared angular function (the centred
// matrix of every channel then has rank <= `rank`), in [lo, hi]; fixed seed.
std::vector<float> LowRankValues(const format::OnionBtfHeader& header, std::uint32_t rank, float lo, float hi,
                                 unsigned seed = 3);

void WriteOnion(const std::string& path, const format::OnionBtfHeader& header, const std::vector<float>& values);

// Compress `onion` into `pca` with these options (input/output filled in).
pca::CompressResult CompressFile(const std::string& onion, const std::string& pca, pca::CompressOptions options);

// LowRankValues(header, rank, lo, hi) written as <dir>/m.onionBTF and compressed with `options`
// into <dir>/m.pcaBTF; returns the values.
std::vector<float> WriteAndCompress(const std::string& dir, const format::OnionBtfHeader& header, std::uint32_t rank,
                                    float lo, float hi, const pca::CompressOptions& options);

// Decodes every texel of a pcaBTF; texel-major like the onionBTF's values.
std::vector<float> DecodeAll(const std::string& pcaPath);

double Rmse(const std::vector<float>& a, const std::vector<float>& b);
double MaxAbs(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace btf::test
