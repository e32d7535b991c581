// Small synthetic onionBTF files with exact ground truth and repeated structure (a few albedos
// times one smooth angular function), and configs built from XML text, for the Compressor tests.
#pragma once

#include "btfcut/config/config.h"
#include "btfcut/formats/onion_btf.h"
#include "compress/compressor_config.h"

#include <string>
#include <vector>

namespace btf::test {

struct SyntheticOnion {
  format::OnionBtfHeader header;
  std::vector<float> values;  // all texels, texel-major, as in the file
};

// width x height texels, discretization counts (thetaV, phiV, alpha, beta), 3 channels (RGB) or
// `channels`; HDR spans 1e-4..1e4 when `hdr`; `sourceViews` x `sourceLights` are recorded as the
// measured directions (0: unknown).
SyntheticOnion WriteSyntheticOnion(const std::string& path, std::uint32_t width, std::uint32_t height,
                                   const std::uint32_t (&counts)[4], std::uint32_t channels = 3, bool hdr = false,
                                   std::uint32_t sourceViews = 0, std::uint32_t sourceLights = 0);

// A <BTFCut><Compressor> document from `body` (the children of <Compressor>).
config::Document CompressorDocument(const std::string& body, const std::vector<std::string>& args);
compress::CompressorConfig ParseCompressorConfig(const config::Document& document,
                                                 const std::vector<std::string>& args);

// The hfm10 pipeline inline, with every threshold set to `threshold`; the luminance branch
// compares with SSIM range `luminanceRange` (HDR: LogLuv's L moves 1/256 per stop).
std::string Hfm10Pipeline(double threshold, double luminanceRange = 1.0);
// The same pipeline with the block units ("BlockSSIM", "BlockSSIMScaling"), `attributes` added to
// each compare unit (e.g. ` prune="false"`, ` index="true"`).
std::string BlockHfm10Pipeline(double threshold, const std::string& attributes = "");

// Thrown by CompressStoppingAfter where a kill would stop the run.
struct StopRun {};
// Compresses with `config` on the CPU backend; a non-zero `stopAfter` throws StopRun after that
// many texels, when the snapshot of the last one (if the config snapshots) is already written.
void CompressStoppingAfter(const compress::CompressorConfig& config, std::uint64_t stopAfter);

}  // namespace btf::test
