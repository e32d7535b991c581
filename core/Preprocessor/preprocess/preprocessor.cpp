// The Preprocessor pipeline and its config: reader, header, atomic tempBTF writer, reshape,
// commit; figures go to the log and to --report.
#include "preprocess/preprocessor.h"

#include "btfcut/cli/report.h"
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/log.h"
#include "btfcut/util/memory.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

namespace btf::preprocess {
namespace {

std::string MiB(std::uint64_t bytes) { return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1 << 20)); }

Transfer DefaultTransfer(Layout layout) {
  switch (layout) {
    case Layout::kUbo2003:
      return Transfer::kGamma;  // Bonn JPEGs: gamma 2.2
    case Layout::kUtia:
      return Transfer::kSrgb;
    case Layout::kAtriumHdr:
      return Transfer::kLinear;  // float images; only for 8-bit strays
  }
  return Transfer::kLinear;
}

void ParseReshaper(const config::Node& node, const config::Markers& markers, PreprocessorConfig& result);
void ParseBonnInput(const config::Node& input, const config::Node& crop, const config::Node& output,
                    PreprocessorConfig& result);

}  // namespace

PreprocessorConfig ParseConfig(const config::Node& node, const config::Markers& markers) {
  PreprocessorConfig result;

  const config::Node input = node.RequiredChild("Input");
  FolderReaderOptions& in = result.input;
  constexpr int kBonn = -1;
  const int layout = input.GetEnum<int>("layout", {{"ubo2003", static_cast<int>(Layout::kUbo2003)},
                                                   {"utia", static_cast<int>(Layout::kUtia)},
                                                   {"atrium-hdr", static_cast<int>(Layout::kAtriumHdr)},
                                                   {"bonn", kBonn}});
  const config::Node crop = node.Child("Crop");
  if (layout == kBonn) {
    ParseBonnInput(input, crop, node.RequiredChild("Output"), result);
    ParseReshaper(node, markers, result);
    return result;
  }
  if (crop) crop.Fail("<Crop> applies to Bonn .btf files (layout=\"bonn\") only");
  in.layout = static_cast<Layout>(layout);
  in.directory = input.Get<std::string>("dir");
  in.materialName = input.Get<std::string>("name", "");
  in.transfer = input.GetEnum<Transfer>(
      "transfer", {{"gamma", Transfer::kGamma}, {"srgb", Transfer::kSrgb}, {"linear", Transfer::kLinear}},
      DefaultTransfer(in.layout));
  in.gamma = input.GetInRange<float>("gamma", 0.1f, 10.0f, 2.2f);
  in.colorSpace = input.GetEnum<SourceColorSpace>(
      "colorSpace", {{"rgb", SourceColorSpace::kRgb}, {"xyz", SourceColorSpace::kXyz}}, SourceColorSpace::kRgb);

  const config::Node output = node.RequiredChild("Output");
  result.outputPath = output.Get<std::string>("file");
  in.outputType = output.GetEnum<OutputType>(
      "sampleType",
      {{"auto", OutputType::kAuto}, {"u8", OutputType::kU8}, {"f16", OutputType::kF16}, {"f32", OutputType::kF32}},
      OutputType::kAuto);
  result.texelsPerBlock = output.GetInRange<unsigned>("texelsPerBlock", 0u, 1u << 24, 0u);
  if (in.colorSpace == SourceColorSpace::kXyz && in.outputType == OutputType::kU8) {
    output.Fail("sampleType u8 cannot hold XYZ converted to RGB; use f16 or f32");
  }

  ParseReshaper(node, markers, result);
  return result;
}

namespace {

void ParseReshaper(const config::Node& node, const config::Markers& markers, PreprocessorConfig& result) {
  ReshapeOptions& reshape = result.reshape;
  const config::Node reshaper = node.Child("Reshaper");
  if (reshaper) {
    reshape.memoryBudget = reshaper.Get<config::ByteSize>("memoryBudget", config::ByteSize{reshape.memoryBudget}).bytes;
    if (reshape.memoryBudget < 1024) reshaper.Fail("memoryBudget must be at least 1KiB");
    reshape.decodeThreads = reshaper.GetInRange<unsigned>("decodeThreads", 0u, 256u, 2u);
    reshape.scratchDir = reshaper.Get<std::string>("scratchDir", markers.tempDir);
  } else {
    reshape.scratchDir = markers.tempDir;
  }
  // 0: one per hardware thread, for machines where decoding should take them all.
  if (reshape.decodeThreads == 0) reshape.decodeThreads = std::max(1u, std::thread::hardware_concurrency());
}

void ParseBonnInput(const config::Node& input, const config::Node& crop, const config::Node& output,
                    PreprocessorConfig& result) {
  BonnReaderOptions& bonn = result.bonn.emplace();
  bonn.file = input.Get<std::string>("file");
  bonn.materialName = input.Get<std::string>("name", "");
  bonn.logEpsilon = input.GetInRange<double>("logEpsilon", 1e-30, 1.0, format::bonn::kDefaultLogEpsilon);
  bonn.logDynamicRange = input.GetEnum<bool>("dynamicRange", {{"linear", false}, {"log", true}}, false);
  if (crop) {
    bonn.crop = format::bonn::TexelWindow{crop.Get<std::uint32_t>("x"), crop.Get<std::uint32_t>("y"),
                                          crop.GetInRange<std::uint32_t>("width", 1u, 1u << 20),
                                          crop.GetInRange<std::uint32_t>("height", 1u, 1u << 20)};
  }
  const config::Node& out = output;
  result.outputPath = out.Get<std::string>("file");
  bonn.outputType = out.GetEnum<OutputType>(
      "sampleType", {{"auto", OutputType::kAuto}, {"f16", OutputType::kF16}, {"f32", OutputType::kF32}},
      OutputType::kAuto);
  result.texelsPerBlock = out.GetInRange<unsigned>("texelsPerBlock", 0u, 1u << 24, 0u);
}

}  // namespace

PreprocessResult RunPreprocessor(const PreprocessorConfig& config, cli::Report* report) {
  const auto start = std::chrono::steady_clock::now();
  cli::Report scratchReport;
  cli::Report& figures = report ? *report : scratchReport;
  if (config.bonn) return PreprocessBonn(config, figures);
  PreprocessResult result;

  std::optional<FolderBtfReader> reader;
  {
    auto phase = figures.Phase("scan");
    reader.emplace(config.input);
  }
  format::TempBtfHeader& header = result.header;
  header.material = reader->Material();
  header.encoding = reader->Encoding();
  for (const DegreeDirection& view : reader->Views()) header.views.push_back(view.Radians());
  for (const DegreeDirection& light : reader->Lights()) header.lights.push_back(light.Radians());
  header.texelsPerBlock = config.texelsPerBlock;

  const ImageGeometry& geometry = reader->Geometry();
  figures.Set("input.layout", ToString(config.input.layout));
  figures.Set("input.dir", config.input.directory);
  figures.Set("input.views", header.views.size());
  figures.Set("input.lights", header.lights.size());
  figures.Set("input.images", geometry.imageCount);
  figures.Set("input.width", geometry.width);
  figures.Set("input.height", geometry.height);
  figures.Set("input.channels", geometry.channels);
  figures.Set("memory.budgetBytes", config.reshape.memoryBudget);

  // Created before the long work, so that an unwritable output fails at once. Uncommitted, its
  // destructor removes the temporary: an exception below leaves nothing behind.
  format::TempBtfWriter writer(config.outputPath, header);
  header = writer.Header();  // with the block size the writer chose
  result.reshape = Reshape(*reader, writer, config.reshape, &figures);
  {
    auto phase = figures.Phase("commit");
    writer.Commit();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  result.outputBytes = std::filesystem::file_size(config.outputPath, ec);

  const double images = static_cast<double>(geometry.imageCount);
  const double imagesPerSecond = images / std::max(result.seconds, 1e-9);
  const double decodePerSecond = images / std::max(result.reshape.decodeSeconds, 1e-9);
  const std::uint64_t peak = util::PeakRssBytes();
  const ReshapePlan& plan = result.reshape.plan;
  figures.Set("output.file", config.outputPath);
  figures.Set("output.bytes", result.outputBytes);
  figures.Set("output.sampleType", ToString(header.encoding.type));
  figures.Set("output.texels", header.material.TexelCount());
  figures.Set("speed.imagesPerSecond", imagesPerSecond);
  figures.Set("speed.decodeImagesPerSecond", decodePerSecond);
  figures.Set("reshape.inMemory", plan.inMemory);
  figures.Set("reshape.bands", plan.bands);
  figures.Set("reshape.rowsPerBand", plan.rowsPerBand);
  figures.Set("reshape.scratchBytes", result.reshape.scratchBytes);
  figures.Set("reshape.decodeThreads", config.reshape.decodeThreads);
  figures.Set("memory.plannedBytes", plan.plannedBytes);
  figures.Set("memory.peakRssBytes", peak);
  log::Info("wrote {} ({}): {} images in {:.2f} s, {:.0f} images/s overall ({:.0f} images/s decoding)",
            config.outputPath, MiB(result.outputBytes), geometry.imageCount, result.seconds, imagesPerSecond,
            decodePerSecond);
  log::Info("memory: peak {} resident, budget {} ({} planned for buffers, {} band{})", MiB(peak),
            MiB(config.reshape.memoryBudget), MiB(plan.plannedBytes), plan.bands, plan.bands == 1 ? "" : "s");
  return result;
}

int Main(int argc, char** argv) {
  cli::Tool tool(cli::ToolSpec{
      .name = "preprocessor",
      .summary = "Converts a measured BTF (a folder of images per view, or a Bonn .btf file) into one tempBTF file.",
      .arguments = "IN_DIR|IN.btf OUT.tempBTF",
      .configElement = "Preprocessor",
      .usesOpenCL = false,
  });
  return tool.Run(argc, argv, [](cli::RunContext& context) {
    const PreprocessorConfig config = ParseConfig(context.ToolConfig(), context.Markers());
    context.FinishConfig();
    io::CheckOutputCreatable(config.outputPath);  // a read-only output folder fails before the reading
    RunPreprocessor(config, &context.GetReport());
  });
}

}  // namespace btf::preprocess
