// Export: read and resample every texel, factorise per channel, measure the factorisation's error
// on the rounded factors, write the DFMF file.
#include "export/exporter.h"

#include "export/onion_records.h"
#include "export/onion_to_bonn.h"

#include "btfcut/cli/progress.h"
#include "btfcut/errors.h"
#include "btfcut/formats/bonn_dfmf.h"
#include "btfcut/log.h"
#include "pca/bonn_factorise.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace btf::exporter {
namespace {

namespace bonn = format::bonn;

bonn::CommonHeader BonnHeader(const OnionRecords& records, const BonnSampling& sampling, const std::string& input) {
  bonn::CommonHeader h;
  h.meta.measurementSetup = "btfcut btfexport";
  h.meta.imageSensor = "none (resampled from Onion-Slices)";
  h.meta.lightSource = "";
  h.meta.xml = fmt::format("<btfexport material=\"{}\" source=\"{}\"/>", records.Material().name,
                           std::filesystem::path(input).filename().string());
  h.meta.channelNames = records.Material().channelNames;
  h.views = sampling.views;
  h.lights = sampling.lights;
  h.width = records.Material().width;
  h.height = records.Material().height;
  return h;
}

float Stored(float value, std::uint8_t scalarBytes) {
  return scalarBytes == 2 ? static_cast<float>(Imath::half(value)) : value;
}

// RMSE of the product of the factors, as a reader sees them (rounded), against `tensor`.
double RelativeRmse(const bonn::DfmfFile& file, const std::vector<float>& tensor) {
  const std::uint64_t directions = file.header.Directions(), channels = file.header.Channels();
  double error = 0, energy = 0;
  for (std::uint64_t c = 0; c < channels; ++c) {
    const bonn::DfmfChannel& ch = file.channels[c];
    const std::uint64_t k = ch.components;
    for (std::uint64_t t = 0; t < tensor.size() / (directions * channels); ++t)
      for (std::uint64_t d = 0; d < directions; ++d) {
        double value = 0;
        for (std::uint64_t i = 0; i < k; ++i)
          value += double{Stored(ch.texels[t * k + i], ch.scalarBytes)} *
                   double{Stored(ch.directions[d * k + i], ch.scalarBytes)};
        const double truth = double{tensor[(t * directions + d) * channels + c]};
        error += (value - truth) * (value - truth);
        energy += truth * truth;
      }
  }
  return energy > 0 ? std::sqrt(error / energy) : std::sqrt(error);
}

}  // namespace

ExportResult Export(const ExportOptions& options) {
  OnionRecords records(options.input);
  const BonnSampling sampling = SampleOnionGrid(options.input, records.Grid());
  const MaterialInfo& material = records.Material();
  const std::uint32_t channels = material.Channels();
  const std::uint64_t texels = material.TexelCount(), directions = sampling.taps.size();
  const std::uint64_t rank = std::min(texels, directions);
  if (options.components > rank) {
    throw Error(
        fmt::format("{}: --components {} exceeds the rank {} of its texels x (view, light) matrix ({} texels, "
                    "{} directions); use at most {}, or 0 for full rank",
                    options.input, options.components, rank, texels, directions, rank));
  }
  const std::uint32_t components = pca::ComponentsWithin(options.components, texels, directions);
  log::Info(
      "{}: {} x {} texels, {} views x {} lights (Onion-Slices grid {} x {} x {} x {}), {} channels; {} "
      "components per channel, {} factors; {:.1f} MiB of samples in memory",
      options.input, material.width, material.height, sampling.views.size(), sampling.lights.size(),
      records.Grid().viewAzimuths.size(), records.Grid().viewElevations.size(), records.Grid().alphas.size(),
      records.Grid().betas.size(), channels, components, options.half ? "f16" : "f32",
      static_cast<double>(texels * directions * channels * sizeof(float)) / (1 << 20));
  const std::uint64_t needed = texels * directions * (channels + 1) * sizeof(float);
  if (needed > options.memoryBudget) {
    throw Error(fmt::format(
        "{}: exporting needs {:.1f} MiB in memory (texels x views x lights x channels floats, "
        "plus one channel's matrix), above the budget of {:.1f} MiB (--memory-budget)",
        options.input, static_cast<double>(needed) / (1 << 20), static_cast<double>(options.memoryBudget) / (1 << 20)));
  }
  if (sampling.clampedTaps > 0) {
    log::Warn("{}: {} of {} (view, light) pairs fall outside the (alpha, beta) grid and take its edge values",
              options.input, sampling.clampedTaps, sampling.taps.size());
  }

  std::vector<float> tensor(texels * directions * channels);
  {
    std::vector<float> record(records.ValuesPerTexel());
    cli::Progress progress("resampling", texels, "texels");
    for (std::uint64_t t = 0; t < texels; ++t) {
      records.Read(t, record);
      ResampleTexel(sampling, channels, record,
                    std::span(tensor).subspan(t * directions * channels, directions * channels));
      progress.Advance();
    }
  }
  const bonn::CommonHeader header = BonnHeader(records, sampling, options.input);
  pca::BonnFactorOptions factorOptions;
  factorOptions.components = components;
  factorOptions.scalarBytes = options.half ? 2 : 4;
  bonn::DfmfFile file;
  {
    cli::Progress progress("factorising", channels, "channels");
    file = pca::FactoriseDfmf(header, tensor, factorOptions, [&] { progress.Advance(); });
  }
  for (const bonn::DfmfChannel& ch : file.channels) {
    const auto finite = [](const std::vector<float>& v) {
      return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
    };
    if (!finite(ch.texels) || !finite(ch.directions)) {
      throw DataError(options.input, "samples", "factorise to values that are not finite (a non-finite input sample?)");
    }
  }
  ExportResult result;
  result.texels = texels;
  result.views = sampling.views.size();
  result.lights = sampling.lights.size();
  result.components = components;
  result.clampedTaps = sampling.clampedTaps;
  result.relativeRmse = RelativeRmse(file, tensor);
  bonn::WriteDfmf(options.output, file);
  result.fileBytes = std::filesystem::file_size(options.output);
  log::Info("wrote {} ({} bytes): relative RMSE of the factors against the resampled samples {:.3g}", options.output,
            result.fileBytes, result.relativeRmse);
  return result;
}

}  // namespace btf::exporter
