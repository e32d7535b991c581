// The Preprocessor's Bonn path: BonnBtfReader -> TempBtfWriter, texel chunks sized by the memory
// budget and decoded by `decodeThreads` threads (DFMF, FMF); the tempBTF appears only when complete.
#include "preprocess/preprocessor.h"

#include "btfcut/cli/progress.h"
#include "btfcut/cli/report.h"
#include "btfcut/errors.h"
#include "btfcut/formats/sample_codec.h"
#include "btfcut/log.h"
#include "btfcut/util/memory.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>

namespace btf::preprocess {
namespace {

constexpr std::uint64_t kMaxChunkTexels = 4096;
// Kept back for the tempBTF writer's block buffer (about 4 MiB) and the decoders' scratch: without
// it a 240 MiB budget peaked at 250 MiB resident.
constexpr std::uint64_t kReserveBytes = std::uint64_t{16} << 20;
constexpr float kLargestHalf = 65504.0f;

// f16 would clamp silently; name the first value it cannot hold instead.
void CheckHalfRange(const std::string& path, const BonnBtfReader& reader, std::uint64_t first,
                    std::span<const float> values) {
  const std::uint64_t spt = reader.SamplesPerTexel();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::abs(values[i]) <= kLargestHalf) continue;
    const auto& w = reader.Window();
    const std::uint64_t t = first + i / spt;
    throw DataError(path, "samples",
                    fmt::format("texel x {} y {} holds {}, beyond the largest half float (65504); store the set as "
                                "f32 (<Output sampleType=\"f32\"/>)",
                                w.x + t % w.width, w.y + t / w.width, values[i]));
  }
}

}  // namespace

PreprocessResult PreprocessBonn(const PreprocessorConfig& config, cli::Report& figures) {
  const auto start = std::chrono::steady_clock::now();
  PreprocessResult result;
  const BonnReaderOptions& options = *config.bonn;
  std::optional<BonnBtfReader> reader;
  {
    auto phase = figures.Phase("scan");
    reader.emplace(options);
  }
  format::TempBtfHeader& header = result.header;
  header.material = reader->Material();
  header.encoding = reader->Encoding();
  header.views = reader->Views();
  header.lights = reader->Lights();
  header.texelsPerBlock = config.texelsPerBlock;

  const std::uint64_t texels = header.material.TexelCount();
  const std::uint64_t spt = reader->SamplesPerTexel();
  const std::uint64_t perTexel = spt * (sizeof(float) + BytesPerSample(header.encoding.type));
  // The resident size already holds the factors just read; HeldBytes() covers a platform where
  // it cannot be measured (0).
  const std::uint64_t held = std::max(reader->HeldBytes(), util::CurrentRssBytes()) + kReserveBytes;
  const std::uint64_t budget = config.reshape.memoryBudget;
  if (budget < held + perTexel) {
    throw Error(
        fmt::format("{}: memory budget of {} bytes is too small: the file's factors and the process hold {} "
                    "bytes, one texel needs {} more (raise <Reshaper memoryBudget> or crop)",
                    options.file, budget, held, perTexel));
  }
  // Never more than the window: the buffers are touched whole, so their size is resident memory.
  const std::uint64_t chunk = std::clamp<std::uint64_t>((budget - held) / perTexel, 1,
                                                        std::min(kMaxChunkTexels, std::max<std::uint64_t>(texels, 1)));
  const unsigned threads =
      reader->Variant() != format::bonn::Variant::kBdi ? std::max(1u, config.reshape.decodeThreads) : 1u;

  figures.Set("input.layout", fmt::format("bonn-{}", ToString(reader->Variant())));
  figures.Set("input.file", options.file);
  figures.Set("input.views", header.views.size());
  figures.Set("input.lights", header.lights.size());
  figures.Set("input.width", reader->FileHeader().width);
  figures.Set("input.height", reader->FileHeader().height);
  figures.Set("input.channels", header.material.Channels());
  figures.Set("input.cosineFlag", reader->FileHeader().meta.cosineFlag);
  figures.Set("memory.budgetBytes", budget);
  figures.Set("memory.factorBytes", reader->HeldBytes());

  format::TempBtfWriter writer(config.outputPath, header);
  header = writer.Header();
  std::vector<float> linear(chunk * spt);
  std::vector<std::byte> encoded(chunk * header.TexelBytes());
  cli::Progress progress("decoding", texels, "texels");
  const auto decodeStart = std::chrono::steady_clock::now();
  for (std::uint64_t first = 0; first < texels; first += chunk) {
    const std::uint64_t count = std::min(chunk, texels - first);
    const std::uint64_t share = (count + threads - 1) / threads;
    std::vector<std::future<void>> parts;
    for (std::uint64_t begin = 0; begin < count; begin += share) {
      const std::uint64_t n = std::min(share, count - begin);
      parts.push_back(std::async(threads > 1 ? std::launch::async : std::launch::deferred, [&, begin, n] {
        reader->Decode(first + begin, n, std::span(linear).subspan(begin * spt, n * spt));
      }));
    }
    for (auto& part : parts) part.get();
    const std::span<const float> values(linear.data(), count * spt);
    if (header.encoding.type == SampleType::kF16) CheckHalfRange(options.file, *reader, first, values);
    format::EncodeFromLinear(header.encoding, values, std::span(encoded).first(count * header.TexelBytes()));
    writer.AppendRaw(std::span(encoded).first(count * header.TexelBytes()));
    progress.Advance(count);
  }
  progress.Finish();
  result.reshape.decodeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - decodeStart).count();
  {
    auto phase = figures.Phase("commit");
    writer.Commit();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  result.outputBytes = std::filesystem::file_size(config.outputPath, ec);
  result.reshape.plan.chunkTexels = chunk;
  result.reshape.plan.plannedBytes = chunk * perTexel;
  figures.Set("output.file", config.outputPath);
  figures.Set("output.bytes", result.outputBytes);
  figures.Set("output.sampleType", ToString(header.encoding.type));
  figures.Set("output.texels", texels);
  figures.Set("speed.texelsPerSecond", static_cast<double>(texels) / std::max(result.seconds, 1e-9));
  figures.Set("memory.chunkTexels", chunk);
  figures.Set("memory.peakRssBytes", util::PeakRssBytes());
  log::Info("wrote {} ({} texels, {} samples each) in {:.2f} s; peak {:.1f} MiB resident", config.outputPath, texels,
            spt, result.seconds, static_cast<double>(util::PeakRssBytes()) / (1 << 20));
  return result;
}

}  // namespace btf::preprocess
