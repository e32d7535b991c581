// The Compressor's driver (6.3.3): onionBTF -> pipeline -> stages -> postprocessing -> codeBTF,
// with the figures of the run (sizes, ratio, times) in the log and the --report JSON.
#pragma once

#include "btfcut/cli/report.h"
#include "btfcut/formats/onion_btf.h"
#include "compress/backend.h"
#include "compress/compressor_config.h"
#include "compress/leaf_refinement.h"
#include "compress/postprocess.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace btf::compress {

struct StageResult {
  std::string name;
  std::string material;  // of a set: stages run once per material
  std::uint64_t texels = 0;
  double seconds = 0;
  std::vector<std::pair<std::string, std::uint64_t>> entries;  // codebook rows after the stage
  std::uint64_t comparisons = 0;                               // task x candidate pairs compared during the stage
  std::uint64_t pruned = 0;                                    // of those, decided by the pruning bound alone
};

// One material of the run: its raw size and its own reconstruction quality (as below).
struct MaterialResult {
  std::string name;
  std::uint64_t rawBytes = 0;
  double rmse = 0, relativeRmse = 0, meanSsim = 0;
};

struct CompressionResult {
  std::vector<StageResult> stages;
  std::vector<MaterialResult> materials;
  std::vector<CodebookSizes> codebooks;
  std::uint64_t codeBtfBytes = 0;
  std::uint64_t rawBytes = 0;  // summed over the materials
  std::string rawBasis;        // how rawBytes was obtained (docs/compressor.md, ratio convention)
  double ratio = 0;            // rawBytes / codeBtfBytes
  // Reconstruction quality: the written codeBTF decoded (mlvq::TexelDecoder) against the input,
  // over all texels and values (of every material). SSIM per texel and channel over its angular samples (Eq. 3.3,
  // k1 0.01, k2 0.03, L = the input's maximum), averaged.
  double rmse = 0;
  double relativeRmse = 0;  // rmse / RMS of the input
  double meanSsim = 0;
  // The refinement's figures (its codebooks went into the codeBTF; `books` and `roots` are empty here).
  RefinementResult refinement;
};

// Validates `config` against the input (pipeline, stages) before any work, then compresses.
// `afterTexel` (tests) sees the pipeline after each texel.
class Pipeline;
CompressionResult Compress(const CompressorConfig& config, Backend& backend, cli::Report* report = nullptr,
                           const std::function<void(Pipeline&, std::uint64_t texel)>& afterTexel = {});

// Joins the stateBTFs of `compressor --shard i/N` (all N, any order) into the codeBTF of
// config.output (compress/shards.h; docs/scale-out.md); `deduplicate` joins equal rows.
CompressionResult Merge(const CompressorConfig& config, const std::vector<std::string>& shardPaths, bool deduplicate,
                        Backend& backend, cli::Report* report = nullptr);

// Opens the materials (a set must fit together) and builds the pipeline without compressing:
// every config error surfaces here (used before FinishConfig so errors precede the work).
void CheckConfig(const CompressorConfig& config);

// The executable's body: compressor CONFIG.xml IN.onionBTF OUT.codeBTF, and compressor merge.
int Main(int argc, char** argv);

}  // namespace btf::compress
