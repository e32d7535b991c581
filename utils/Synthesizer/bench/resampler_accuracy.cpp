// resampler_accuracy: what each interpolator's accuracy costs in time. Renders Synthesizer
// materials into a tempBTF, resamples them, and compares with the renderer at the grid directions.
// Usage: resampler_accuracy OUT_DIR MATERIAL.xml... (prints the Markdown table of docs/accuracy-vs-time.md)
#include "btfcut/config/config.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/log.h"
#include "resample/parallel.h"
#include "resample/resampler.h"
#include "synth/material_xml.h"
#include "synth/renderer.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace btf::resample {
namespace {

constexpr int kSide = 16;  // texels per side: the renderer's cost grows with it, the errors hardly

struct Row {
  std::string name;
  InterpolatorType type;
  std::size_t k;
  WeightsMode mode = WeightsMode::kPrecomputed;
};

// tempBTF of the material's measured directions, straight from the renderer (f32, no JPEG).
void WriteMeasured(const synth::Renderer& renderer, const std::string& path) {
  const synth::Material& m = renderer.GetMaterial();
  format::TempBtfHeader header;
  header.material.name = m.name;
  header.material.source = "resampler_accuracy (Synthesizer renderer)";
  header.material.width = static_cast<std::uint32_t>(m.width);
  header.material.height = static_cast<std::uint32_t>(m.height);
  for (int c = 0; c < m.channels; ++c)
    header.material.channelNames.push_back(m.channels == 3 ? std::string(1, "RGB"[c]) : fmt::format("S{}", c));
  header.material.dynamicRange = DynamicRange::kHdr;
  for (const auto& v : m.views) header.views.push_back({v.elevation, v.azimuth});
  for (const auto& l : m.lights) header.lights.push_back({l.elevation, l.azimuth});
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  const std::size_t channels = static_cast<std::size_t>(m.channels);
  std::vector<float> all(texels * header.SamplesPerTexel());
  ParallelFor(m.lights.size(), 2, [&](std::size_t begin, std::size_t end) {
    std::vector<float> image(texels * channels);
    for (std::size_t l = begin; l < end; ++l) {
      const synth::LightState light = renderer.PrepareLight(m.lights[l]);
      for (std::size_t v = 0; v < m.views.size(); ++v) {
        renderer.Render(m.views[v], light, image);
        for (std::size_t t = 0; t < texels; ++t)
          for (std::size_t c = 0; c < channels; ++c)
            all[t * header.SamplesPerTexel() + header.SampleIndex(v, l, static_cast<std::uint32_t>(c))] =
                image[t * channels + c];
      }
    }
  });
  format::TempBtfWriter writer(path, header);
  writer.AppendRaw({reinterpret_cast<const std::byte*>(all.data()), all.size() * sizeof(float)});
  writer.Commit();
}

// Ground truth at every grid point: [texel][query][channel], and which queries are inside.
std::vector<float> RenderTruth(const synth::Renderer& renderer, const format::OnionDiscretization& grid, double maxView,
                               double maxLight, std::vector<std::uint8_t>& inside) {
  const synth::Material& m = renderer.GetMaterial();
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  const std::size_t channels = static_cast<std::size_t>(m.channels);
  std::vector<geometry::Spherical> views, lights;
  for (double az : grid.viewAzimuths)
    for (double el : grid.viewElevations)
      for (double a : grid.alphas)
        for (double b : grid.betas) {
          views.push_back({el, az});
          lights.push_back(geometry::OnionSlicesToSpherical(az, {a, b}));
        }
  const std::size_t queries = views.size();
  inside.resize(queries);
  std::vector<float> truth(texels * queries * channels);
  ParallelFor(queries, 2, [&](std::size_t begin, std::size_t end) {
    std::vector<float> image(texels * channels);
    for (std::size_t q = begin; q < end; ++q) {
      inside[q] = views[q].elevation <= maxView + 1e-9 && lights[q].elevation <= maxLight + 1e-9;
      const synth::LightState light = renderer.PrepareLight({lights[q].elevation, lights[q].azimuth});
      renderer.Render({views[q].elevation, views[q].azimuth}, light, image);
      for (std::size_t t = 0; t < texels; ++t)
        for (std::size_t c = 0; c < channels; ++c) truth[(t * queries + q) * channels + c] = image[t * channels + c];
    }
  });
  return truth;
}

int Run(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: resampler_accuracy OUT_DIR MATERIAL.xml...\n";
    return 2;
  }
  log::Configure({log::Level::kWarn, log::Level::kOff, ""});
  const std::filesystem::path outDir = argv[1];
  std::filesystem::create_directories(outDir);
  const std::vector<Row> rows = {{"nearest", InterpolatorType::kNearest, 1},
                                 {"rbf-cpu k=4", InterpolatorType::kRbfCpu, 4},
                                 {"rbf-cpu k=8", InterpolatorType::kRbfCpu, 8},
                                 {"rbf-cpu k=16", InterpolatorType::kRbfCpu, 16},
                                 {"rbf-opencl k=8", InterpolatorType::kRbfOpenCL, 8},
                                 {"rbf-cpu k=8 per-texel", InterpolatorType::kRbfCpu, 8, WeightsMode::kPerTexel},
                                 {"rbf-opencl k=8 per-texel", InterpolatorType::kRbfOpenCL, 8, WeightsMode::kPerTexel}};
  std::cout << "| material | interpolator | mean value inside | RMSE inside | max error inside | RMSE all | max error "
               "all | prepare s | resample s |\n"
               "|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 2; i < argc; ++i) {
    synth::Material material = synth::LoadMaterial(argv[i], config::Markers::FromEnvironment({}));
    material.width = kSide;
    material.height = kSide;
    const synth::Renderer renderer(material);
    const std::string in = (outDir / (material.name + ".tempBTF")).string();
    WriteMeasured(renderer, in);
    double maxView = 0, maxLight = 0;
    for (const auto& v : material.views) maxView = std::max(maxView, v.elevation);
    for (const auto& l : material.lights) maxLight = std::max(maxLight, l.elevation);
    const format::OnionDiscretization grid = MakeDiscretization({});
    std::vector<std::uint8_t> inside;
    const std::vector<float> truth = RenderTruth(renderer, grid, maxView, maxLight, inside);
    for (const Row& row : rows) {
      ResamplerConfig config;
      config.input = in;
      config.output = (outDir / (material.name + ".onionBTF")).string();
      config.interpolator.type = row.type;
      config.interpolator.k = row.k;
      config.interpolator.mode = row.mode;
      const ResampleResult result = RunResampler(config);
      format::OnionBtfReader reader(config.output);
      std::vector<float> values(truth.size());
      reader.ReadLinear(0, reader.Header().material.TexelCount(), values);
      const std::size_t channels = static_cast<std::size_t>(material.channels);
      double sumIn = 0, sumAll = 0, maxIn = 0, maxAll = 0, meanIn = 0;
      std::size_t nIn = 0;
      for (std::size_t v = 0; v < values.size(); ++v) {
        const double e = std::abs(double{values[v]} - double{truth[v]});
        sumAll += e * e;
        maxAll = std::max(maxAll, e);
        if (inside[(v / channels) % inside.size()]) {
          sumIn += e * e;
          meanIn += std::abs(double{truth[v]});
          maxIn = std::max(maxIn, e);
          ++nIn;
        }
      }
      std::cout << fmt::format("| {} | {} | {:.4f} | {:.5f} | {:.4f} | {:.5f} | {:.4f} | {:.2f} | {:.2f} |\n",
                               material.name, row.name, meanIn / static_cast<double>(nIn),
                               std::sqrt(sumIn / static_cast<double>(nIn)), maxIn,
                               std::sqrt(sumAll / static_cast<double>(values.size())), maxAll, result.prepareSeconds,
                               result.resampleSeconds);
      std::cout.flush();
    }
  }
  return 0;
}

}  // namespace
}  // namespace btf::resample

int main(int argc, char** argv) {
  try {
    return btf::resample::Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "resampler_accuracy: " << e.what() << "\n";
    return 1;
  }
}
