// The Compressor's configuration as typed structs, read in one place from <Compressor> (with its
// included <Pipeline> and <Stages> files, Appendix E); every error names the config's file:line.
#pragma once

#include "compress/leaf_refinement.h"

#include "btfcut/config/config.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/pipeline_layout.h"
#include "btfcut/opencl/device_options.h"
#include "compress/candidate_index.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace btf::compress {

// 6.3.3.3: stop at the first similar-enough entry, compare all and take the best, or never search
// (always add: debugging).
enum class SearchMode { kFirst, kBest, kNone };
const char* ToString(SearchMode mode);

// What a node does during one stage; the pipeline file gives defaults, stages override them.
struct NodeSettings {
  double threshold = 0.95;  // similarity an entry needs to be used
  SearchMode search = SearchMode::kFirst;
  bool lock = false;  // no new entries: the best one is used even below the threshold
  bool cache = true;  // keep reconstructed entries (6.3.6.2)
  // Comparison-order cache (6.3.6.1): first-match searches visit rows most recently used first,
  // in chunks, and stop once every task of the batch has its match.
  bool orderCache = false;
};

struct NodeConfig {
  config::Node where;
  std::string id;
  mlvq::NodeType type = mlvq::NodeType::kLookup;
  std::string compare;                     // compare unit id (FindOr* nodes)
  std::vector<std::string> children;       // by id; SplitChannels: one per <Output>
  std::vector<std::uint32_t> outputs;      // SplitChannels: channels per output
  std::string transform;                   // Transform: ycbcr, logluv, identity, auto (by dynamic range)
  std::optional<std::uint32_t> valueBits;  // FindOrSave: quantization bits of its values
  // FindOr* nodes: the rotating and mirroring modifiers (docs/compressor.md, "Modifiers").
  bool rotate = false;
  bool mirror = false;
  NodeSettings settings;
  // FindOr* nodes: the threshold for an HDR input (its settings' threshold for LDR ones and when
  // absent); stage overrides apply to both.
  std::optional<double> hdrThreshold;
};

// What a compare unit compares: set by the pipeline for range="auto", not configurable
// (compress/compare_range.h). Outside kStored the scaling coefficient stays 1.
enum class CompareDomain : std::uint8_t {
  kStored,        // the stored values
  kLuminance,     // LogLuv's L as luminance, exp2(256 L - 64)
  kChromaOffset,  // LogLuv's u'v' less the white point (4/19, 9/19): 0 is neutral
  kSquareRoot     // the signed square root of linear values (a gamma-2 tone curve); scaling by f
                  // there is scaling by f^2 in linear, so the coefficient is searched
};

struct CompareUnitConfig {
  config::Node where;
  std::string id;
  std::string type;  // a registered compare unit type ("SSIM", "SSIMScaling")
  double k1 = 0.01;  // SSIM constants C1 = (k1 L)^2, C2 = (k2 L)^2 [WBSS04]
  double k2 = 0.03;
  // L, the dynamic range of the compared values; unset ("auto", the default): derived per node
  // from the transform in front of it (compress/compare_range.h; docs/compressor.md, "HDR").
  std::optional<double> range;
  CompareDomain domain = CompareDomain::kStored;
  // Block units: skip pairs whose SSIM bound from block means and variances (compare_unit.cpp)
  // cannot reach the threshold. Exact up to float rounding (a 1e-4 margin); off = exhaustive.
  bool prune = true;
  // Block units: search a FLANN index of row descriptors and compare the nearest rows only
  // (compress/candidate_index.h); off = every row.
  CandidateIndexConfig index;
};

struct PipelineConfig {
  config::Node where;
  std::string root;  // id of the node below the automatic Materials root
  std::vector<CompareUnitConfig> compareUnits;
  std::vector<NodeConfig> nodes;
};

enum class TexelOrder { kSequential, kRandom, kHalton };
const char* ToString(TexelOrder order);

struct StageNodeOverride {
  config::Node where;
  std::string id;
  std::optional<double> threshold;
  std::optional<SearchMode> search;
  std::optional<bool> lock;
  std::optional<bool> cache;
  std::optional<bool> orderCache;
};

struct StageConfig {
  config::Node where;
  std::string name;
  enum class Amount { kCount, kFraction, kRest } amount = Amount::kRest;
  std::uint64_t count = 0;  // kCount
  double fraction = 0;      // kFraction, 0..1 of all texels (rounded up)
  TexelOrder order = TexelOrder::kSequential;
  std::uint64_t seed = 1;           // kRandom
  std::optional<bool> lock;         // every node, unless a <Node> says otherwise
  std::optional<double> threshold;  // every compare node, unless a <Node> says otherwise
  std::vector<StageNodeOverride> nodes;
};

struct WindowConfig {
  std::uint32_t size = 11;                  // odd, texels per side (6.3.4.2)
  double sigma = 1.5;                       // Gaussian weight, in texels
  std::uint64_t cacheBytes = 256ull << 20;  // texels kept in memory between windows
};

struct OutputConfig {
  bool optimize = true;  // 6.3.7 postprocessing
  std::uint32_t floatBits = 8;
  std::uint32_t hdrLuminanceBits = 16;
  // Canonical Huffman per column group where smaller (6.3.7); "always" exists for tests.
  mlvq::HuffmanMode huffman = mlvq::HuffmanMode::kWhenSmaller;
  // Least-squares refinement after the greedy pass (compress/leaf_refinement.h).
  RefineMode refine = RefineMode::kOff;
};

struct ComputeConfig {
  bool useOpenCL = true;
  std::uint64_t minWork = 1u << 18;  // smaller calls run the C++ reference (launch cost)
};

// stateBTF snapshots (6.3.9.1): after every `texels` texels or `seconds` seconds, whichever
// comes first (0 = that trigger off); no target, no snapshots.
struct StateConfig {
  std::string target;
  std::uint64_t texels = 0;
  double seconds = 600;
  std::string resume;  // --resume STATE: continue the run this snapshot belongs to
};

// One material of the run: its onionBTF and its name in the codeBTF.
struct MaterialSource {
  config::Node where;  // <Material> (a batch) or <Compressor>
  std::string name;    // "": the onionBTF's own material name
  std::string path;
};

// <ComparisonImages> (6.3.9.2): per selected texel, its angular data (views x lights) before and
// after compression and |difference| x scale as images. Off unless `directory` is set.
struct ComparisonImagesConfig {
  config::Node where;
  std::string directory;
  enum class Select { kList, kEvery, kAll } select = Select::kAll;
  std::vector<std::uint64_t> texels;  // kList: texel indices y * width + x
  std::uint64_t every = 1;            // kEvery: texels 0, N, 2N, ...
  double scale = 8;                   // of the difference image
  bool Enabled() const { return !directory.empty(); }
  bool Wants(std::uint64_t texel) const;
};

// One material in shards (compress/shards.h, docs/scale-out.md): the run stops after the seed
// stages (every stage but the last) and writes their stateBTF, or compresses only share `index` of
// `count` of the last stage and writes its stateBTF for `compressor merge`. From the command line.
struct ShardConfig {
  enum class Mode { kWhole, kSeedOnly, kShard } mode = Mode::kWhole;
  std::uint32_t index = 0;
  std::uint32_t count = 1;
  std::string seed;  // kShard: the --seed-only stateBTF; empty: the seed stages run here first
};

// <Factor> (issue 11; docs/compressor.md, "The factor codec"): the material coded as a
// transform-coded factorization (factor/material_coding.h) instead of a pipeline of codebooks.
struct FactorConfig {
  config::Node where;
  double step = 0.1;                 // of both factors, in the first coded channel's units
  std::uint32_t maxComponents = 64;  // per channel
  std::string domain = "auto";       // auto, identity, ycbcr, sqrt-ycbcr (factor::ParseColourDomain)
};

struct CompressorConfig {
  config::Node where;  // <Compressor>: the resume fingerprint is derived from it (run_fingerprint.h)
  std::string input;   // onionBTF (of materials[0])
  std::string output;  // codeBTF
  // Every material compressed into the codebooks (thesis 3.6), one after another through the
  // same stages: <Materials> in a batch config, else just `input`.
  std::vector<MaterialSource> materials;
  bool batch = false;  // <Materials> was given
  opencl::DeviceOptions device;
  ComputeConfig compute;
  PipelineConfig pipeline;
  std::vector<StageConfig> stages;
  std::optional<FactorConfig> factor;  // set: <Factor> instead of <Pipeline> and <Stages>
  WindowConfig window;
  OutputConfig codeBtf;
  StateConfig state;
  ShardConfig shard;
  ComparisonImagesConfig comparisonImages;
  bool measureQuality = true;  // <Quality measure="..."/>: decode the output and compare (one pass)
  // <Memory budget="8GiB"/> or --memory-budget (0: none); unset: compress/memory_budget.h's default.
  std::optional<std::uint64_t> memoryBudget;
  // <Memory holdInput="auto|off">: the passes after the search read the decoded input from memory
  // when it fits an eighth of the budget (auto), or the file each time (off: a smaller resident set).
  bool holdInput = true;
  std::uint64_t sourceViews = 0;  // override of the raw-size convention (0: unknown)
  std::uint64_t sourceLights = 0;
};

// Reads <Compressor>; args are IN.onionBTF OUT.codeBTF unless <OnionBTF><Source> / <CodeBTF><Target>
// name them. A batch (<Materials><Material name=".." file=".."/>...</Materials>, instead of
// <OnionBTF>) takes the codeBTF from <CodeBTF><Target> or else the first argument.
// Cross-references (ids, children) are checked by the Pipeline, also at file:line.
CompressorConfig ReadCompressorConfig(const config::Node& element, const std::vector<std::string>& args);
PipelineConfig ReadPipelineConfig(const config::Node& element);
std::vector<StageConfig> ReadStagesConfig(const config::Node& element);

}  // namespace btf::compress
