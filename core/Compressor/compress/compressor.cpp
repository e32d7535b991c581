// The Compressor run: configuration checks first, then material by material (a set shares the
// codebooks) stage by stage (or a seed, or one shard of it), then the finish that merged shards share.
#include "compress/compressor.h"

#include "compress/texel_groups.h"

#include "btfcut/cli/progress.h"
#include "btfcut/errors.h"
#include "btfcut/factor/material_coding.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/log.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "btfcut/util/memory.h"
#include "compress/cells.h"
#include "compress/comparison_images.h"
#include "compress/leaf_refinement.h"
#include "compress/material_set.h"
#include "compress/memory_budget.h"
#include "compress/modifier_use.h"
#include "compress/pipeline.h"
#include "compress/quality_pass.h"
#include "compress/raw_size.h"
#include "compress/run_fingerprint.h"
#include "compress/shards.h"
#include "compress/texel_groups.h"
#include "compress/window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/ranges.h>

namespace btf::compress {

namespace {

// The refinement over every material of the set (their roots, the shared codebooks).
RefinementResult Refine(const Pipeline& pipeline, std::vector<MaterialInput>& inputs, RefineMode mode) {
  const MaterialsNode& root = dynamic_cast<const MaterialsNode&>(pipeline.GetNode(0));
  std::vector<mlvq::Codebook> roots;
  for (std::size_t m = 0; m < inputs.size(); ++m) roots.push_back(root.MaterialCodebook(m));
  std::vector<RefinementInput> sources;
  for (std::size_t m = 0; m < inputs.size(); ++m)
    sources.push_back({&roots[m], inputs[m].reader.get(), inputs[m].held.get()});
  std::vector<const mlvq::Codebook*> books;
  for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) books.push_back(pipeline.GetNode(i).GetCodebook());
  RefinementResult r = RefineCodebooks(pipeline.Layout(), pipeline.Counts(), sources, books, mode);
  if (!r.applied) {
    log::Warn("refinement skipped: the pipeline has rotating or mirroring modifiers, which it does not support");
  }
  for (const RefinementStep& step : r.steps) {
    log::Info(
        "refinement, {}: {} set, {} kept (nothing decodes through them, or only after LogLuv){}", step.what,
        step.refined, step.unused,
        step.objectiveBefore > 0 ? fmt::format(" (weighted squared error before {:.6g})", step.objectiveBefore) : "");
  }
  return r;
}

// What the inputs decide about the config: listed comparison texels must exist.
void CheckAgainstInputs(const CompressorConfig& config, const std::vector<MaterialInput>& inputs) {
  std::uint64_t largest = 0;
  for (const MaterialInput& in : inputs) largest = std::max(largest, in.Header().material.TexelCount());
  CheckComparisonTexels(config.comparisonImages, largest);
}

// The stages' figures and the modifiers' use (every run that compresses, shards included).
void ReportStages(cli::Report* report, const CompressionResult& result, const Pipeline& pipeline) {
  if (!report) return;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : result.stages) {
    nlohmann::json entries = nlohmann::json::object();
    for (const auto& [id, rows] : s.entries) entries[id] = rows;
    stages.push_back({{"name", s.name},
                      {"material", s.material},
                      {"texels", s.texels},
                      {"seconds", s.seconds},
                      {"seconds_per_texel", s.texels ? s.seconds / static_cast<double>(s.texels) : 0.0},
                      {"comparisons", s.comparisons},
                      {"pruned", s.pruned},
                      {"entries", entries}});
  }
  report->Set("stages", stages);
  report->Set("modifiers", ModifierUseJson(pipeline));
}

// The passes after the search read the decoded inputs from memory when they fit an eighth of the
// memory budget beside what is resident now, else the file each time; the values are the same
// either way, so is the codeBTF. An eighth: holding saved up to 8 % of a 32 x 32 run and nothing
// measurable at 64 x 64 (the page cache holds the file; checksums and decoding run on the group
// threads), while it adds the input to the peak (+0.6 GiB at 64 x 64), so larger inputs
// (128 x 128 with the default budget on a 24 GiB machine, anything under an 8 GiB budget) are read.
void HoldInputs(const CompressorConfig& config, std::vector<MaterialInput>& inputs, cli::Report* report) {
  const std::uint64_t budget = config.memoryBudget.value_or(DefaultMemoryBudget());
  std::uint64_t bytes = 0;
  for (const MaterialInput& in : inputs)
    bytes += in.Header().material.TexelCount() * in.Header().ValuesPerTexel() * sizeof(float);
  const std::uint64_t resident = util::CurrentRssBytes();
  const bool fits = config.holdInput && (budget == 0 || (bytes <= budget / 8 && resident + bytes <= budget / 20 * 17));
  if (fits) {
    for (MaterialInput& in : inputs)
      in.held = std::make_unique<HeldTexels>(in.Header().material.TexelCount(), in.Header().ValuesPerTexel());
  }
  log::Info("the passes after the search {} ({:.2f} GiB decoded; budget {:.2f} GiB, {:.2f} GiB resident)",
            fits               ? "keep the decoded input in memory"
            : config.holdInput ? "read the input file each time"
                               : "read the input file each time (<Memory holdInput=\"off\">)",
            static_cast<double>(bytes) / (1ull << 30), static_cast<double>(budget) / (1ull << 30),
            static_cast<double>(resident) / (1ull << 30));
  if (report) report->Set("memory.input_held_bytes", fits ? bytes : 0);
}

// From the compressed codebooks to the written codeBTF (a whole run, or merged shards): the
// refinement, postprocessing, the file, its decoded quality and the report.
// The written file's figures in the report (both codecs).
void ReportOutput(cli::Report& report, const CompressorConfig& config, const CompressionResult& result) {
  report.Set("output.file", config.output);
  report.Set("output.bytes", result.codeBtfBytes);
  report.Set("raw.bytes", result.rawBytes);
  report.Set("raw.basis", result.rawBasis);
  report.Set("compression_ratio", result.ratio);
  if (config.measureQuality) {
    report.Set("quality.mean_ssim", result.meanSsim);
    report.Set("quality.rmse", result.rmse);
    report.Set("quality.relative_rmse", result.relativeRmse);
  }
}

void Finish(const CompressorConfig& config, const Pipeline& pipeline, std::vector<MaterialInput>& inputs,
            const Backend& backend, cli::Report* report, CompressionResult& result) {
  const format::OnionBtfHeader& header = inputs[0].Header();
  // Raw size: the sum over the materials (docs/compressor.md, ratio convention).
  std::vector<RawSize> raws;
  for (const MaterialInput& in : inputs) {
    raws.push_back(RawSizeOf(config, in.Header()));
    result.rawBytes += raws.back().bytes;
  }
  result.rawBasis =
      raws[0].basis +
      (inputs.size() > 1 ? fmt::format(" (material 0; summed over the {} materials)", inputs.size()) : "");
  const bool refining = config.codeBtf.refine != RefineMode::kOff;
  if (refining || config.measureQuality) HoldInputs(config, inputs, report);
  const auto refineStart = std::chrono::steady_clock::now();
  RefinementResult refined = refining ? Refine(pipeline, inputs, config.codeBtf.refine) : RefinementResult{};
  if (report && refining) {
    report->AddPhaseSeconds("refinement",
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - refineStart).count());
    nlohmann::json refineSteps = nlohmann::json::array();
    for (const RefinementStep& step : refined.steps)
      refineSteps.push_back({{"step", step.what}, {"refined", step.refined}, {"unused", step.unused}});
    report->Set("refinement", {{"applied", refined.applied}, {"steps", refineSteps}});
  }
  const auto postStart = std::chrono::steady_clock::now();
  format::CodeBtf code = BuildCodeBtf(pipeline, config.pipeline, header, MaterialInfos(inputs), config.codeBtf,
                                      raws[0].sourceSamples, result.codebooks, refined.books, refined.roots);
  refined.books.clear();
  refined.roots.clear();
  result.refinement = std::move(refined);
  double postSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - postStart).count();
  result.codeBtfBytes = format::CodeBtfFileBytes(code);
  result.ratio = static_cast<double>(result.rawBytes) / static_cast<double>(result.codeBtfBytes);
  log::Info("codebooks (postprocessing {}):\n{}", config.codeBtf.optimize ? "on" : "off", SizesTable(result.codebooks));
  log::Info("codeBTF of {} bytes; raw size {} bytes; compression ratio 1:{:.1f}", result.codeBtfBytes, result.rawBytes,
            result.ratio);
  log::Info("raw size basis: {}", result.rawBasis);
  LogModifierUse(pipeline);
  for (std::size_t m = 0; m < inputs.size(); ++m) result.materials.push_back({inputs[m].name, raws[m].bytes});
  if (config.measureQuality) {
    const auto qualityStart = std::chrono::steady_clock::now();
    QualitySums all;
    for (std::size_t m = 0; m < inputs.size(); ++m) {
      const QualitySums q =
          MeasureQuality(format::SelectMaterial(code, m), config.output, *inputs[m].reader, inputs[m].held.get());
      MaterialResult& r = result.materials[m];
      q.Into(r.rmse, r.relativeRmse, r.meanSsim);
      if (inputs.size() > 1) {
        log::Info("material {}: mean SSIM {:.5f}, RMSE {:.6g}, relative RMSE {:.5f} (raw size {} bytes)", r.name,
                  r.meanSsim, r.rmse, r.relativeRmse, r.rawBytes);
      }
      all.Add(q);
    }
    all.Into(result.rmse, result.relativeRmse, result.meanSsim);
    log::Info(
        "reconstruction quality (decoded codeBTF vs input{}, {:.2f} s): mean SSIM {:.5f}, RMSE {:.6g}, relative RMSE "
        "{:.5f}",
        inputs.size() > 1 ? ", all materials" : "",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - qualityStart).count(), result.meanSsim,
        result.rmse, result.relativeRmse);
  }
  for (MaterialInput& in : inputs) in.held.reset();
  // Written last: the quality pass reads the input once more, and an input that fails it (cut short
  // by another program meanwhile) must not leave a codeBTF behind an error.
  const auto writeStart = std::chrono::steady_clock::now();
  format::WriteCodeBtf(config.output, code);
  postSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();
  log::Info("wrote {} ({} bytes)", config.output, result.codeBtfBytes);

  ReportStages(report, result, pipeline);
  if (report) {
    report->AddPhaseSeconds("postprocess and write", postSeconds);
    report->Set("codebooks", SizesJson(result.codebooks));
    ReportOutput(*report, config, result);
    nlohmann::json materials = nlohmann::json::array();
    for (const auto& r : result.materials) {
      nlohmann::json entry = {{"name", r.name}, {"raw_bytes", r.rawBytes}};
      if (config.measureQuality)
        entry["quality"] = {{"mean_ssim", r.meanSsim}, {"rmse", r.rmse}, {"relative_rmse", r.relativeRmse}};
      materials.push_back(entry);
    }
    report->Set("materials", materials);
    report->Set("backend", backend.Name());
  }
}

// <Factor>: the whole material factor-coded in one pass (factor/material_coding.h), no stages,
// codebooks or snapshots. Deterministic (the randomized SVD is seeded), so a resumed or repeated
// run writes the same bytes.
CompressionResult CompressFactor(const CompressorConfig& config, std::vector<MaterialInput>& inputs,
                                 cli::Report* report) {
  const FactorConfig& f = *config.factor;
  if (config.shard.mode != ShardConfig::Mode::kWhole) {
    throw UsageError("--seed-only and --shard split the stages of a <Pipeline>; <Factor> codes the material at once");
  }
  if (!config.state.resume.empty()) {
    log::Info("<Factor> keeps no snapshots: --resume codes the material again (the same bytes)");
  }
  MaterialInput& in = inputs[0];
  const format::OnionBtfHeader& header = in.Header();
  const std::uint64_t texels = header.material.TexelCount(), perTexel = header.ValuesPerTexel();
  const std::uint32_t channels = header.material.Channels();
  // The input as floats and the factorization's copy of it (one matrix per channel, the same size).
  const std::uint64_t bytes = 2 * texels * perTexel * sizeof(float);
  const std::uint64_t budget = config.memoryBudget.value_or(DefaultMemoryBudget());
  if (bytes > budget) {
    throw UsageError(
        fmt::format("<Factor> holds the input twice in memory, {} bytes, over the memory budget of {} "
                    "(<Memory budget=\"...\"/> or --memory-budget)",
                    bytes, budget));
  }
  const factor::ColourDomain domain = [&] {
    try {
      return factor::ParseColourDomain(f.domain, header.material);
    } catch (const UsageError& e) {
      f.where.Fail(e.what());
    }
  }();
  CompressionResult result;
  const RawSize raw = RawSizeOf(config, header);
  result.rawBytes = raw.bytes;
  result.rawBasis = raw.basis;
  log::Info("factor-coding {} ({} x {} texels, {} channels, {} samples) at step {} (at most {} components a channel)",
            in.name, header.material.width, header.material.height, channels, perTexel / channels, f.step,
            f.maxComponents);
  const auto start = std::chrono::steady_clock::now();
  std::vector<float> values(texels * perTexel);
  in.reader->ReadLinear(0, texels, values);
  factor::TransformCodingOptions options;
  options.step = f.step;
  options.maxComponents = f.maxComponents;
  format::CodeBtf code;
  code.material = MaterialInfos(inputs)[0];
  code.discretization = header.discretization;
  code.compressor = "btfcut compressor " BTFCUT_VERSION " (factor)";
  code.sourceSamplesPerTexel = raw.sourceSamples;
  code.factor = factor::EncodeMaterial(values, static_cast<std::uint32_t>(texels),
                                       static_cast<std::uint32_t>(perTexel / channels), channels, domain, options);
  values = {};
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::uint32_t> components;
  for (const factor::CodedChannel& ch : code.factor->channels) components.push_back(ch.Components());
  result.codeBtfBytes = format::CodeBtfFileBytes(code);
  result.ratio = static_cast<double>(result.rawBytes) / static_cast<double>(result.codeBtfBytes);
  log::Info(
      "factor code in {:.2f} s: components {} per channel; codeBTF of {} bytes; raw size {} bytes; "
      "compression ratio 1:{:.1f}",
      seconds, fmt::join(components, "/"), result.codeBtfBytes, result.rawBytes, result.ratio);
  log::Info("raw size basis: {}", result.rawBasis);
  result.materials.push_back({in.name, raw.bytes});
  if (config.measureQuality) {
    const QualitySums q = MeasureQuality(code, config.output, *in.reader, nullptr);
    q.Into(result.rmse, result.relativeRmse, result.meanSsim);
    MaterialResult& r = result.materials[0];
    r.rmse = result.rmse, r.relativeRmse = result.relativeRmse, r.meanSsim = result.meanSsim;
    log::Info("reconstruction quality (decoded codeBTF vs input): mean SSIM {:.5f}, RMSE {:.6g}, relative RMSE {:.5f}",
              result.meanSsim, result.rmse, result.relativeRmse);
  }
  format::WriteCodeBtf(config.output, code);
  log::Info("wrote {} ({} bytes)", config.output, result.codeBtfBytes);
  if (report) {
    report->AddPhaseSeconds("factor coding", seconds);
    report->Set("codec", "factor");
    report->Set("factor", {{"step", f.step}, {"max_components", f.maxComponents}, {"components", components}});
    ReportOutput(*report, config, result);
  }
  return result;
}

}  // namespace

void CheckConfig(const CompressorConfig& config) {
  const std::vector<MaterialInput> inputs = OpenMaterials(config);
  CheckAgainstInputs(config, inputs);
  if (config.factor) {
    try {
      factor::ParseColourDomain(config.factor->domain, inputs[0].Header().material);
    } catch (const UsageError& e) {
      config.factor->where.Fail(e.what());
    }
    return;
  }
  CpuBackend cpu;
  Pipeline pipeline(config.pipeline, inputs[0].Header(), cpu);
  for (const StageConfig& stage : config.stages) pipeline.ApplyStage(stage);
}

CompressionResult Compress(const CompressorConfig& config, Backend& backend, cli::Report* report,
                           const std::function<void(Pipeline&, std::uint64_t)>& afterTexel) {
  std::vector<MaterialInput> inputs = OpenMaterials(config);  // a set that does not fit fails here
  CheckAgainstInputs(config, inputs);
  if (config.factor) return CompressFactor(config, inputs, report);
  const format::OnionBtfHeader& header = inputs[0].Header();
  Pipeline pipeline(config.pipeline, header, backend);
  for (const StageConfig& stage : config.stages) pipeline.ApplyStage(stage);  // config errors first
  std::vector<std::uint64_t> texelCounts;
  for (const MaterialInput& in : inputs) texelCounts.push_back(in.Header().material.TexelCount());
  MaterialsNode& root = pipeline.Materials();
  root.SetMaterials(texelCounts);

  CompressionResult result;
  MemoryBudget budget(config.memoryBudget.value_or(DefaultMemoryBudget()), config.window.cacheBytes);
  budget.LogStart(config.memoryBudget.has_value());
  log::Info("compressing {} ({} x {} texels, {} channels, discretization {} x {} x {} x {}) on the {} backend{}",
            inputs[0].name, header.material.width, header.material.height, header.material.Channels(),
            header.discretization.viewAzimuths.size(), header.discretization.viewElevations.size(),
            header.discretization.alphas.size(), header.discretization.betas.size(), backend.Name(),
            inputs.size() > 1 ? fmt::format(", the first of a set of {} materials sharing the codebooks", inputs.size())
                              : "");
  // stateBTF: what a resume continues from, and when the next snapshot is due. A set runs its
  // stages once per material; the snapshot's stage counts these steps, material-major.
  const std::uint32_t stageCount = static_cast<std::uint32_t>(config.stages.size());
  const std::uint32_t steps = static_cast<std::uint32_t>(inputs.size()) * stageCount;
  const ShardConfig& shard = config.shard;
  if (shard.mode != ShardConfig::Mode::kWhole && inputs.size() > 1) {
    throw UsageError("--seed-only and --shard take one material, not a <Materials> set");
  }
  if (shard.mode != ShardConfig::Mode::kWhole && config.stages.back().amount != StageConfig::Amount::kRest) {
    config.stages.back().where.Fail("--seed-only and --shard split the last stage: it must take texels=\"rest\"");
  }
  // A shard continues from the seed state as a resume would.
  const std::string resumePath =
      shard.mode == ShardConfig::Mode::kShard && !shard.seed.empty() ? shard.seed : config.state.resume;
  const bool resuming = !resumePath.empty();
  // Reads every input once, so only for runs that snapshot, resume or shard.
  const std::string fingerprint = resuming || !config.state.target.empty() || shard.mode != ShardConfig::Mode::kWhole
                                      ? RunFingerprint(config, backend.Name())
                                      : std::string();
  format::StateBtf resume;
  if (resuming) {
    resume = format::ReadStateBtf(resumePath);
    if (const std::string difference = FingerprintDifference(resume.fingerprint, fingerprint); !difference.empty()) {
      throw DataError(
          resumePath, "fingerprint",
          "the snapshot belongs to another run (its configuration, input, backend or format differ): " + difference);
    }
    if (resume.stage >= steps) throw DataError(resumePath, "stage", "past the last stage");
    if (resume.shard.count != 0)
      throw DataError(resumePath, "shard", "a shard's state: compressor merge joins it, nothing resumes it");
    if (shard.mode == ShardConfig::Mode::kShard && (resume.stage + 1 != steps || resume.stageTexels != 0)) {
      throw DataError(resumePath, "stage",
                      "not a seed state (compressor --seed-only writes one: every stage but the last done)");
    }
    pipeline.LoadState(resumePath, resume);
    log::Info("resuming from {}: material '{}', stage '{}', {} texels done", resumePath,
              inputs[resume.stage / stageCount].name, config.stages[resume.stage % stageCount].name, resume.texelsDone);
  }
  std::uint64_t texelsDone = 0, sinceSnapshot = 0;
  auto lastSnapshot = std::chrono::steady_clock::now();
  const auto snapshot = [&](std::uint32_t step, std::uint64_t stageTexels, const std::string& path = {},
                            format::StateBtfShard shardRecord = {}) {
    format::StateBtf state;
    state.fingerprint = fingerprint;
    state.stage = step;
    state.stageTexels = stageTexels;
    state.texelsDone = texelsDone;
    state.shard = std::move(shardRecord);
    pipeline.SaveState(state);
    const std::string& target = path.empty() ? config.state.target : path;
    format::WriteStateBtf(target, state);
    sinceSnapshot = 0;
    lastSnapshot = std::chrono::steady_clock::now();
    log::Debug("snapshot {}: step {}, {} texels done", target, step, texelsDone);
  };
  // Rows of every codebook when the last stage begins: a shard's rows after them are its own.
  std::vector<std::uint64_t> seedRows;
  const auto snapshotDue = [&] {
    if (config.state.target.empty()) return false;
    if (config.state.texels > 0 && sinceSnapshot >= config.state.texels) return true;
    return config.state.seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - lastSnapshot).count() >=
               config.state.seconds;
  };
  std::optional<ComparisonImages> images;
  if (config.comparisonImages.Enabled()) images.emplace(config.comparisonImages, header);
  std::vector<float> original, reconstructed;
  for (std::uint32_t m = 0; m < inputs.size(); ++m) {
    format::OnionBtfReader& reader = *inputs[m].reader;
    const MaterialInfo& material = reader.Header().material;
    root.SelectMaterial(m);
    CellManager cells(material.width, material.height);
    CellQueue queue;
    // Block units read the centre texel only: loading and transforming its 11 x 11 neighbours
    // for them was a fifth of the compression time.
    WindowManager windows(reader, pipeline.UsesWindow() ? config.window.size : 1, config.window.sigma,
                          config.window.cacheBytes);
    if (inputs.size() > 1)
      log::Info("material {} of {}: {} ({} x {} texels)", m + 1, inputs.size(), inputs[m].name, material.width,
                material.height);
    for (std::uint32_t stageIndex = 0; stageIndex < stageCount; ++stageIndex) {
      const StageConfig& stage = config.stages[stageIndex];
      const std::uint32_t step = m * stageCount + stageIndex;
      const bool lastStage = stageIndex + 1 == stageCount;
      if (lastStage && shard.mode == ShardConfig::Mode::kSeedOnly) {
        snapshot(step, 0, config.output);
        log::Info("wrote the seed state {} ({} texels done): compressor --shard i/N --seed {} compresses the rest",
                  config.output, texelsDone, config.output);
        ReportStages(report, result, pipeline);
        return result;
      }
      if (lastStage) {
        for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
          const mlvq::Codebook* book = pipeline.GetNode(i).GetCodebook();
          seedRows.push_back(book ? book->Rows() : 0);
        }
      }
      pipeline.ApplyStage(stage);
      // The queue is a pure function of the stages, so a resume rebuilds it and skips what the
      // snapshot already holds.
      const std::vector<std::uint64_t> texels = queue.Fill(cells, stage);
      std::uint64_t skip = 0;
      if (resuming) skip = step < resume.stage ? texels.size() : step == resume.stage ? resume.stageTexels : 0;
      if (skip > texels.size()) throw DataError(resumePath, "stage texels", "more than the stage has");
      for (std::uint64_t i = 0; i < skip; ++i) {
        if (!root.Written(root.RowOf(texels[i])))
          throw DataError(resumePath, "Materials", "a texel the state counts as done was not written");
        cells.MarkProcessed(texels[i]);
      }
      texelsDone += skip;
      // A shard compresses its share of the last stage only (a seed state has none of it done);
      // the other texels stay reserved.
      std::uint64_t begin = skip, end = texels.size();
      if (lastStage && shard.mode == ShardConfig::Mode::kShard)
        std::tie(begin, end) = ShareOf(texels.size(), shard.index, shard.count);
      const auto comparisons = [&] {
        std::uint64_t total = 0;
        for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) total += pipeline.GetNode(i).Stats().comparisons;
        return total;
      };
      const std::uint64_t comparisonsBefore = comparisons();
      const std::uint64_t prunedBefore = pipeline.PrunedPairs();
      const auto start = std::chrono::steady_clock::now();
      {
        cli::Progress progress("stage " + stage.name, end - begin, "texels");
        for (std::uint64_t i = begin; i < end; ++i) {
          const std::uint64_t texel = texels[i];
          windows.Load(texel, pipeline.GetWindow());
          pipeline.CompressTexel(texel);
          if (images && config.comparisonImages.Wants(texel)) {
            original.resize(reader.Header().ValuesPerTexel());
            reconstructed.resize(original.size());
            reader.ReadLinear(texel, 1, original);
            pipeline.ReconstructTexel(texel, reconstructed);
            images->Write(inputs[m].name, texel, original, reconstructed);
          }
          cells.MarkProcessed(texel);
          ++texelsDone;
          ++sinceSnapshot;
          if (snapshotDue()) snapshot(step, i + 1);
          if (afterTexel) afterTexel(pipeline, texel);
          budget.Check(pipeline);
          progress.Advance();
        }
      }
      StageResult s;
      s.name = stage.name;
      s.material = inputs[m].name;
      s.texels = end - begin;
      s.comparisons = comparisons() - comparisonsBefore;
      s.pruned = pipeline.PrunedPairs() - prunedBefore;
      s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
        if (const auto* book = pipeline.GetNode(i).GetCodebook())
          s.entries.emplace_back(pipeline.Layout().nodes[i].id, book->Rows());
      }
      std::string entries;
      for (const auto& [id, rows] : s.entries) entries += fmt::format(" {}={}", id, rows);
      log::Info(
          "stage '{}'{}: {} texels ({} order) in {:.2f} s ({:.4f} s per texel), {} comparisons ({} pruned); entries:{}",
          s.name, inputs.size() > 1 ? " of " + s.material : std::string(), s.texels, ToString(stage.order), s.seconds,
          s.texels ? s.seconds / static_cast<double>(s.texels) : 0.0, s.comparisons, s.pruned, entries);
      if (report)
        report->AddPhaseSeconds(inputs.size() > 1 ? "stage " + s.name + " of " + s.material : "stage " + s.name,
                                s.seconds);
      result.stages.push_back(s);
    }
    if (shard.mode == ShardConfig::Mode::kShard) break;  // the other shards compress the rest
    if (cells.Processed() != cells.Count()) {
      throw Error(fmt::format("{} of {} texels{} were not compressed by any stage: end the stages with texels=\"rest\"",
                              cells.Count() - cells.Processed(), cells.Count(),
                              inputs.size() > 1 ? " of " + inputs[m].name : std::string()));
    }
    for (std::uint64_t t = 0; t < cells.Count(); ++t) {
      const std::uint64_t writes = root.WriteCount(root.RowOf(t));
      if (writes != 1)
        throw InternalError(fmt::format("texel {} of {} was compressed {} times", t, inputs[m].name, writes));
    }
  }

  if (shard.mode == ShardConfig::Mode::kShard) {
    const std::uint64_t shardTexels = result.stages.empty() ? 0 : result.stages.back().texels;
    snapshot(stageCount - 1, shardTexels, config.output,
             {shard.index, shard.count, std::filesystem::absolute(config.input).string(), seedRows});
    log::Info("wrote shard {}/{} ({} texels of the last stage) to {}: compressor merge joins the {} shards",
              shard.index, shard.count, shardTexels, config.output, shard.count);
    ReportStages(report, result, pipeline);
    return result;
  }
  budget.SearchDone(pipeline, report);
  Finish(config, pipeline, inputs, backend, report, result);
  return result;
}

CompressionResult Merge(const CompressorConfig& config, const std::vector<std::string>& shardPaths, bool deduplicate,
                        Backend& backend, cli::Report* report) {
  if (config.factor) throw UsageError("compressor merge joins the shards of a <Pipeline> run; <Factor> has none");
  std::vector<MaterialInput> inputs = OpenMaterials(config);
  if (inputs.size() > 1)
    throw UsageError("compressor merge joins the shards of one material, not of a <Materials> set");
  const format::OnionBtfHeader& header = inputs[0].Header();
  Pipeline pipeline(config.pipeline, header, backend);
  for (const StageConfig& stage : config.stages) pipeline.ApplyStage(stage);
  pipeline.Materials().SetMaterials({header.material.TexelCount()});
  std::vector<format::StateBtf> shards;
  for (const std::string& path : shardPaths) shards.push_back(format::ReadStateBtf(path));
  // The shards must come from this configuration, input and backend, as a resume must.
  if (const std::string d = FingerprintDifference(shards.at(0).fingerprint, RunFingerprint(config, backend.Name()));
      !d.empty()) {
    throw DataError(shardPaths[0], "fingerprint",
                    "a shard of another configuration, input, backend or format than this merge: " + d);
  }
  format::StateBtf merged = MergeShards(pipeline.Layout(), shardPaths, shards);
  shards.clear();
  const std::uint64_t dropped = deduplicate ? DeduplicateRows(pipeline.Layout(), merged) : 0;
  pipeline.LoadState(shardPaths[0] + " (merged with the other shards)", merged);
  std::string entries;
  for (std::uint32_t i = 1; i < pipeline.NodeCount(); ++i) {
    if (const auto* book = pipeline.GetNode(i).GetCodebook())
      entries += fmt::format(" {}={}", pipeline.Layout().nodes[i].id, book->Rows());
  }
  log::Info("merged {} shards of {}; entries:{}{}", shardPaths.size(), config.input, entries,
            deduplicate ? fmt::format(" ({} equal rows joined)", dropped) : std::string());
  CompressionResult result;
  Finish(config, pipeline, inputs, backend, report, result);
  if (report)
    report->Set("merge", {{"shards", shardPaths.size()}, {"deduplicate", deduplicate}, {"rows_joined", dropped}});
  return result;
}

}  // namespace btf::compress
