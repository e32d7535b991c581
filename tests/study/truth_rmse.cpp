// study_truth_rmse: error of onionBTFs and codeBTFs against the Synthesizer's analytic model at the
// onion-slices grid points, the accuracy-vs-time study's ground truth (scripts/study/, docs/accuracy-vs-time.md).
// Usage: study_truth_rmse MATERIAL.xml OUT.json FILE.{onionBTF|codeBTF}...  (all files on the grid of the first)
#include "btfcut/config/config.h"
#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/decoded_texels.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "synth/material_xml.h"
#include "synth/renderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace btf::study {
namespace {

// Values of one file, [texel][thetaV][phiV][alpha][beta][channel] like the onionBTF.
struct Decoded {
  format::OnionDiscretization grid;
  std::uint32_t width = 0, height = 0, channels = 0;
  std::vector<float> values;
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Decoded ReadAny(const std::string& path) {
  Decoded d;
  if (EndsWith(path, ".codeBTF")) {
    const format::CodeBtf code = format::ReadCodeBtf(path);
    const format::DecodedTexels decoder(code, path);  // either codec
    d.grid = code.discretization;
    d.width = code.material.width;
    d.height = code.material.height;
    d.channels = static_cast<std::uint32_t>(code.material.channelNames.size());
    const std::uint64_t per = decoder.ValuesPerTexel();
    d.values.resize(per * d.width * d.height);
    for (std::uint32_t y = 0; y < d.height; ++y)
      for (std::uint32_t x = 0; x < d.width; ++x)
        decoder.Decode(x, y, std::span<float>(d.values).subspan((std::uint64_t{y} * d.width + x) * per, per));
  } else if (EndsWith(path, ".onionBTF")) {
    format::OnionBtfReader reader(path);
    const format::OnionBtfHeader& h = reader.Header();
    d.grid = h.discretization;
    d.width = h.material.width;
    d.height = h.material.height;
    d.channels = static_cast<std::uint32_t>(h.material.channelNames.size());
    d.values.resize(h.discretization.ValuesPerChannel() * d.channels * h.material.TexelCount());
    reader.ReadLinear(0, h.material.TexelCount(), d.values);
  } else {
    throw UsageError(path + ": expected a .onionBTF or .codeBTF file");
  }
  return d;
}

// The renderer at every grid point, in the file layout; `inside` marks the queries within the
// measured elevations (where interpolation, not clamping, decides the value).
std::vector<float> RenderTruth(const synth::Renderer& renderer, const format::OnionDiscretization& grid,
                               std::vector<std::uint8_t>& inside) {
  const synth::Material& m = renderer.GetMaterial();
  double maxView = 0, maxLight = 0;
  for (const auto& v : m.views) maxView = std::max(maxView, v.elevation);
  for (const auto& l : m.lights) maxLight = std::max(maxLight, l.elevation);
  std::vector<synth::Direction> views, lights;
  for (double az : grid.viewAzimuths)
    for (double el : grid.viewElevations)
      for (double a : grid.alphas)
        for (double b : grid.betas) {
          const geometry::Spherical light = geometry::OnionSlicesToSpherical(az, {a, b});
          views.push_back({el, az});
          lights.push_back({light.elevation, light.azimuth});
        }
  const std::size_t queries = views.size(), texels = std::size_t(m.width) * m.height, channels = m.channels;
  inside.assign(queries, 0);
  std::vector<float> truth(texels * queries * channels);
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < threads; ++w) {
    pool.emplace_back([&, w] {
      std::vector<float> image(texels * channels);
      for (std::size_t q = w; q < queries; q += threads) {
        inside[q] = views[q].elevation <= maxView + 1e-9 && lights[q].elevation <= maxLight + 1e-9;
        renderer.Render(views[q], renderer.PrepareLight(lights[q]), image);
        for (std::size_t t = 0; t < texels; ++t)
          std::copy_n(image.begin() + std::ptrdiff_t(t * channels), channels,
                      truth.begin() + std::ptrdiff_t((t * queries + q) * channels));
      }
    });
  }
  for (auto& t : pool) t.join();
  return truth;
}

nlohmann::json Compare(const std::string& path, const Decoded& d, const std::vector<float>& truth,
                       const std::vector<std::uint8_t>& inside, std::size_t channels) {
  if (d.values.size() != truth.size())
    throw DataError(path, "size", "expected the material's texels on the grid of the first file");
  double sumAll = 0, sumIn = 0, truthSq = 0, maxAll = 0;
  std::size_t nIn = 0, nonFinite = 0;
  for (std::size_t v = 0; v < truth.size(); ++v) {
    if (!std::isfinite(d.values[v])) {
      ++nonFinite;
      continue;
    }
    const double e = double{d.values[v]} - double{truth[v]};
    sumAll += e * e;
    truthSq += double{truth[v]} * double{truth[v]};
    maxAll = std::max(maxAll, std::abs(e));
    if (inside[(v / channels) % inside.size()]) {
      sumIn += e * e;
      ++nIn;
    }
  }
  const double n = static_cast<double>(truth.size());
  // NaN never escapes into the JSON: non-finite decoded values are counted and reported instead.
  return {{"file", path},
          {"values", truth.size()},
          {"non_finite", nonFinite},
          {"rmse", std::sqrt(sumAll / n)},
          {"relative_rmse", truthSq > 0 ? std::sqrt(sumAll / truthSq) : 0.0},
          {"rmse_inside", nIn ? std::sqrt(sumIn / static_cast<double>(nIn)) : 0.0},
          {"max_error", maxAll},
          {"truth_rms", std::sqrt(truthSq / n)}};
}

int Run(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: study_truth_rmse MATERIAL.xml OUT.json FILE.{onionBTF|codeBTF}...\n";
    return 2;
  }
  synth::Material material = synth::LoadMaterial(argv[1], config::Markers::FromEnvironment({}));
  const synth::Renderer renderer(material);
  std::vector<float> truth;
  std::vector<std::uint8_t> inside;
  format::OnionDiscretization grid;
  nlohmann::json out = {{"material", argv[1]}, {"files", nlohmann::json::array()}};
  for (int i = 3; i < argc; ++i) {
    const Decoded d = ReadAny(argv[i]);
    if (d.width != std::uint32_t(material.width) || d.height != std::uint32_t(material.height) ||
        d.channels != std::uint32_t(material.channels))
      throw DataError(argv[i], "material", "expected the size and channels of " + std::string(argv[1]));
    if (truth.empty()) {
      grid = d.grid;
      truth = RenderTruth(renderer, grid, inside);
    } else if (!(d.grid == grid)) {
      throw DataError(argv[i], "discretization", "expected the grid of " + std::string(argv[3]));
    }
    out["files"].push_back(Compare(argv[i], d, truth, inside, d.channels));
  }
  io::WriteFileAtomically(argv[2], out.dump(2) + "\n");
  return 0;
}

}  // namespace
}  // namespace btf::study

int main(int argc, char** argv) {
  try {
    return btf::study::Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "study_truth_rmse: " << e.what() << "\n";
    return 1;
  }
}
