// The render loop: passes one at a time (their rasters are built on demand), the sampler on
// compacted batches of the pixels that need it, spread over a few threads.
#include "preview/renderer.h"

#include "btfcut/cli/progress.h"
#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "preview/dump_sampler.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace btf::preview {
namespace {

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Per-channel weights of a pass: RGB radiance per channel for RGB data, its luminance otherwise
// (a grey light for spectral or single-channel BTFs).
std::vector<float> ChannelWeights(const LightPass& pass, std::uint32_t channels) {
  if (channels == 3) return {pass.radiance[0], pass.radiance[1], pass.radiance[2]};
  const float y = 0.2126f * pass.radiance[0] + 0.7152f * pass.radiance[1] + 0.0722f * pass.radiance[2];
  return std::vector<float>(channels, y);
}

}  // namespace

float LightFactor(const SamplerInfo& info, const glm::vec3& localLight) {
  const float cosTheta = localLight.z;
  if (!(cosTheta > 0.0f)) return 0.0f;
  if (info.foreshortening == Foreshortening::kExcluded) return cosTheta;
  const float cosFade = static_cast<float>(std::cos(info.fadeAboveElevation));
  if (cosTheta >= cosFade || cosFade <= 0.0f) return 1.0f;
  return cosTheta / cosFade;
}

RenderResult Render(Rasterizer& rasterizer, Sampler& sampler, const RenderOptions& options) {
  const SamplerInfo& info = sampler.Info();
  const std::uint32_t channels = info.Channels();
  RenderResult result;
  result.width = rasterizer.Width();
  result.height = rasterizer.Height();
  result.channelNames = info.channelNames;
  const std::size_t pixels = static_cast<std::size_t>(result.width) * result.height;
  const std::vector<std::string> labels = rasterizer.SubImageLabels();

  std::uint64_t totalPasses = 0;
  std::vector<int> passCounts;
  for (int s = 0; s < rasterizer.SubImageCount(); ++s) {
    passCounts.push_back(rasterizer.PassCount(s));
    totalPasses += static_cast<std::uint64_t>(passCounts.back());
  }
  if (auto* dump = dynamic_cast<DumpSampler*>(&sampler)) dump->Prepare(result.width, result.height, labels, passCounts);

  std::optional<cli::Progress> progress;
  if (options.progress) progress.emplace("rendering", totalPasses, "passes");
  std::vector<BtfCoordinate> batch;
  std::vector<std::uint32_t> where;
  std::vector<float> factor;
  std::vector<float> values;
  for (int s = 0; s < rasterizer.SubImageCount(); ++s) {
    SubImage image{labels[static_cast<std::size_t>(s)], std::vector<float>(pixels * channels, 0.0f),
                   std::vector<std::uint8_t>(pixels, 0)};
    for (int p = 0; p < passCounts[static_cast<std::size_t>(s)]; ++p) {
      auto start = std::chrono::steady_clock::now();
      const LightPass pass = rasterizer.Pass(s, p);
      if (pass.raster.width != result.width || pass.raster.height != result.height)
        throw InternalError(fmt::format("pass {} of sub-image {} is {}x{}, not {}x{}", p, s, pass.raster.width,
                                        pass.raster.height, result.width, result.height));
      if (info.wantsRaster) sampler.ObservePass(s, p, pass);
      batch.clear();
      where.clear();
      factor.clear();
      for (std::size_t i = 0; i < pixels; ++i) {
        if (!pass.raster.valid[i]) continue;
        image.mask[i] = 1;
        const float f = LightFactor(info, pass.raster.coords[i].light);
        if (f == 0.0f) {
          ++result.stats.belowHorizon;
          continue;
        }
        if (f != 1.0f && info.foreshortening == Foreshortening::kIncluded) ++result.stats.faded;
        batch.push_back(pass.raster.coords[i]);
        where.push_back(static_cast<std::uint32_t>(i));
        factor.push_back(f);
      }
      result.stats.rasterSeconds += Since(start);
      ++result.stats.passes;
      if (progress) progress->Advance();
      if (batch.empty()) {
        ++result.stats.passesSkipped;
        continue;
      }
      start = std::chrono::steady_clock::now();
      values.assign(batch.size() * channels, 0.0f);
      // Disjoint batches per thread; Evaluate() is const and thread-safe by contract.
      std::atomic<std::size_t> next{0};
      std::exception_ptr failure;
      std::mutex failureMutex;
      const auto work = [&] {
        try {
          for (std::size_t b; (b = next.fetch_add(options.batch)) < batch.size();) {
            const std::size_t n = std::min(options.batch, batch.size() - b);
            sampler.Evaluate(std::span<const BtfCoordinate>(batch.data() + b, n),
                             std::span<float>(values.data() + b * channels, n * channels));
          }
        } catch (...) {
          std::lock_guard lock(failureMutex);
          if (!failure) failure = std::current_exception();
        }
      };
      const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(batch.size() / 1024) + 1));
      std::vector<std::thread> pool;
      for (int t = 1; t < threads; ++t) pool.emplace_back(work);
      work();
      for (auto& t : pool) t.join();
      if (failure) std::rethrow_exception(failure);
      const std::vector<float> weights = ChannelWeights(pass, channels);
      for (std::size_t k = 0; k < batch.size(); ++k) {
        float* o = image.pixels.data() + static_cast<std::size_t>(where[k]) * channels;
        for (std::uint32_t c = 0; c < channels; ++c) o[c] += values[k * channels + c] * weights[c] * factor[k];
      }
      result.stats.evaluations += batch.size();
      result.stats.sampleSeconds += Since(start);
    }
    result.subImages.push_back(std::move(image));
  }
  if (progress) progress->Finish();
  sampler.Finish();
  return result;
}

}  // namespace btf::preview
