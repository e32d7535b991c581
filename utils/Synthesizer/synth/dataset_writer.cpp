// Data set writing: lights are the work items (their shadow and irradiance maps are then computed
// once for all views); each image's noise is seeded by its running number, so threads cannot reorder it.
#include "synth/dataset_writer.h"

#include "btfcut/cli/progress.h"
#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"
#include "btfcut/log.h"
#include "synth/color.h"
#include "synth/pattern.h"
#include "synth/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <regex>
#include <set>
#include <thread>

namespace btf::synth {
namespace {

constexpr int kMaxRunningNumber = 99999;  // five digits in the UBO2003 names

bool IsBonnLayout(Layout layout) { return layout != Layout::kUtia; }

std::string Angles(const char* sep, Direction view, Direction light, int lightAzimuthShift = 0) {
  return fmt::format("tl{:03}{}pl{:03}{}tv{:03}{}pv{:03}", ElevationDegrees(light), sep,
                     AzimuthDegrees(light) + lightAzimuthShift, sep, ElevationDegrees(view), sep, AzimuthDegrees(view));
}

// UTIA has no running numbers; its duplicate spells the light azimuth + 360 (the same direction).
std::string DuplicateFileName(const OutputParams& output, int duplicateIndex, int total, Direction view,
                              Direction light) {
  if (IsBonnLayout(output.layout)) return ImageFileName(output, total + duplicateIndex, view, light);
  return Angles("_", view, light, 360) + "." + Extension(output.format);
}

bool Contains(const std::vector<DirectionPair>& list, int view, int light) {
  return std::any_of(list.begin(), list.end(),
                     [&](const DirectionPair& p) { return p.view == view && p.light == light; });
}

void CheckNamesUnique(const Material& m) {
  std::set<std::string> seen;
  for (const Direction& v : m.views)
    if (!seen.insert(ViewFolderName(v)).second)
      throw Error(fmt::format("material '{}': two views are both named {} (whole degrees)", m.name, ViewFolderName(v)));
  seen.clear();
  for (const Direction& l : m.lights)
    if (!seen.insert(Angles("_", {}, l)).second)
      throw Error(fmt::format("material '{}': two lights both round to tl{:03} pl{:03} (whole degrees)", m.name,
                              ElevationDegrees(l), AzimuthDegrees(l)));
  const std::size_t total = m.views.size() * m.lights.size() + m.defects.duplicates.size();
  if (IsBonnLayout(m.output.layout) && total > kMaxRunningNumber + 1u)
    throw Error(fmt::format("material '{}': {} images do not fit five-digit running numbers", m.name, total));
}

void PrepareFolder(const Material& m, const std::filesystem::path& outDir, const DatasetOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(outDir, ec) && !fs::is_empty(outDir, ec)) {
    if (!options.replace)
      throw IoError(outDir.string(), "output folder is not empty (remove it, choose another, or replace)");
    // Only folders that look like ours: a typo in OUT_DIR must not delete someone's data.
    const std::regex ours(R"(tv\d{3}_pv\d{3})");
    for (const fs::directory_entry& entry : fs::directory_iterator(outDir)) {
      if (entry.is_directory() && std::regex_match(entry.path().filename().string(), ours))
        fs::remove_all(entry.path());
    }
  }
  for (const Direction& v : m.views) {
    fs::create_directories(outDir / ViewFolderName(v), ec);
    if (ec) throw IoError((outDir / ViewFolderName(v)).string(), "cannot create folder: " + ec.message());
  }
}

double Gaussian(std::uint32_t seed, std::uint32_t file, std::uint32_t index) {
  // Box-Muller on hashed uniforms; u1 is kept away from 0 so that the log is finite.
  const double u1 = Hash01(seed, file, index, 1) + 0x1p-25;
  const double u2 = Hash01(seed, file, index, 2);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// The linear ground truth -> what the file stores, defects included.
class Encoder {
 public:
  explicit Encoder(const Material& m) : m_(m), names_(ChannelNames(m.output, m.channels)) {}

  void Write(const std::string& path, std::vector<float>& radiance, int runningNumber) const {
    const OutputParams& o = m_.output;
    if (m_.defects.noiseSigma > 0.0) {
      const std::uint32_t seed = HashMix(m_.seed, m_.defects.noiseSeed, 0x5e5e);
      for (std::size_t k = 0; k < radiance.size(); ++k)
        radiance[k] +=
            static_cast<float>(m_.defects.noiseSigma * Gaussian(seed, runningNumber, static_cast<std::uint32_t>(k)));
    }
    for (float& value : radiance) value = std::max(0.0f, value);  // no format here stores negative light
    if (o.format == ImageFormat::kJpeg || o.format == ImageFormat::kPng) {
      bytes_.resize(radiance.size());
      for (std::size_t k = 0; k < radiance.size(); ++k)
        bytes_[k] = ToU8(o.format == ImageFormat::kJpeg ? GammaEncode(radiance[k], o.gamma) : SrgbEncode(radiance[k]));
      image::Write(path, m_.width, m_.height, m_.channels, image::PixelType::kU8, std::as_bytes(std::span(bytes_)),
                   {.jpegQuality = m_.defects.jpegQuality, .channelNames = {}});
      return;
    }
    if (o.colorSpace == ColorSpace::kXyz) {
      for (std::size_t t = 0; t < radiance.size(); t += 3) {
        const double rgb[3] = {radiance[t], radiance[t + 1], radiance[t + 2]};
        for (int r = 0; r < 3; ++r)
          radiance[t + r] =
              static_cast<float>(kRgbToXyz[r][0] * rgb[0] + kRgbToXyz[r][1] * rgb[1] + kRgbToXyz[r][2] * rgb[2]);
      }
    }
    image::Write(path, m_.width, m_.height, m_.channels, image::PixelType::kF32, std::as_bytes(std::span(radiance)),
                 {.jpegQuality = m_.defects.jpegQuality,
                  .channelNames = o.format == ImageFormat::kExr ? names_ : std::vector<std::string>{}});
  }

 private:
  const Material& m_;
  std::vector<std::string> names_;
  mutable std::vector<std::uint8_t> bytes_;  // one Encoder per thread
};

}  // namespace

std::string Extension(ImageFormat format) {
  switch (format) {
    case ImageFormat::kJpeg:
      return "jpg";
    case ImageFormat::kPng:
      return "png";
    case ImageFormat::kExr:
      return "exr";
    case ImageFormat::kHdr:
      return "hdr";
  }
  return "";
}

std::string ViewFolderName(Direction view) {
  return fmt::format("tv{:03}_pv{:03}", ElevationDegrees(view), AzimuthDegrees(view));
}

std::string ImageFileName(const OutputParams& output, int runningNumber, Direction view, Direction light) {
  const std::string ext = Extension(output.format);
  if (IsBonnLayout(output.layout)) return fmt::format("{:05} {}.{}", runningNumber, Angles(" ", view, light), ext);
  return Angles("_", view, light) + "." + ext;
}

std::vector<std::string> ChannelNames(const OutputParams& output, int channels) {
  if (!output.channelNames.empty()) return output.channelNames;
  if (channels == 3)
    return output.colorSpace == ColorSpace::kXyz ? std::vector<std::string>{"X", "Y", "Z"}
                                                 : std::vector<std::string>{"R", "G", "B"};
  if (channels == 1) return {"Y"};
  const int digits = static_cast<int>(fmt::format("{}", channels - 1).size());
  std::vector<std::string> names;
  for (int c = 0; c < channels; ++c) names.push_back(fmt::format("S{:0{}}", c, digits));
  return names;
}

std::vector<std::string> DatasetFiles(const Material& m) {
  std::vector<std::string> files;
  const int lights = static_cast<int>(m.lights.size());
  for (int v = 0; v < static_cast<int>(m.views.size()); ++v) {
    for (int l = 0; l < lights; ++l) {
      if (Contains(m.defects.missing, v, l)) continue;
      files.push_back(ViewFolderName(m.views[v]) + "/" +
                      ImageFileName(m.output, v * lights + l, m.views[v], m.lights[l]));
    }
  }
  const int total = static_cast<int>(m.views.size()) * lights;
  for (std::size_t k = 0; k < m.defects.duplicates.size(); ++k) {
    const DirectionPair& d = m.defects.duplicates[k];
    files.push_back(ViewFolderName(m.views[d.view]) + "/" +
                    DuplicateFileName(m.output, static_cast<int>(k), total, m.views[d.view], m.lights[d.light]));
  }
  return files;
}

DatasetSummary WriteDataset(const Material& m, const std::filesystem::path& outDir, const DatasetOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Renderer renderer(m);
  CheckNamesUnique(m);
  PrepareFolder(m, outDir, options);

  const int views = static_cast<int>(m.views.size()), lights = static_cast<int>(m.lights.size());
  const int total = views * lights;
  const int toWrite =
      total - static_cast<int>(m.defects.missing.size()) + static_cast<int>(m.defects.duplicates.size());
  std::atomic<int> nextLight{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  log::Info("synthesizer: writing {} images of {}x{}x{} ({} views x {} lights) to {}", toWrite, m.width, m.height,
            m.channels, views, lights, outDir.string());

  cli::Progress progress("synthesize", static_cast<std::uint64_t>(toWrite), "images");
  const auto report = [&](int) { progress.Advance(); };

  const auto work = [&] {
    try {
      const Encoder encoder(m);
      std::vector<float> image(static_cast<std::size_t>(m.width) * m.height * m.channels);
      for (int l = nextLight++; l < lights && !failed; l = nextLight++) {
        const LightState light = renderer.PrepareLight(m.lights[l]);
        for (int v = 0; v < views && !failed; ++v) {
          const bool missing = Contains(m.defects.missing, v, l);
          std::vector<int> duplicates;
          for (std::size_t k = 0; k < m.defects.duplicates.size(); ++k)
            if (m.defects.duplicates[k].view == v && m.defects.duplicates[k].light == l)
              duplicates.push_back(static_cast<int>(k));
          if (missing && duplicates.empty()) continue;
          const int number = v * lights + l;
          const std::filesystem::path folder = outDir / ViewFolderName(m.views[v]);
          renderer.Render(m.views[v], light, image);
          if (!missing) {
            std::vector<float> copy = image;
            encoder.Write((folder / ImageFileName(m.output, number, m.views[v], m.lights[l])).string(), copy, number);
            report(++done);
          }
          for (int k : duplicates) {
            // Same running number for the noise: a duplicate is the same measurement stored twice.
            std::vector<float> copy = image;
            encoder.Write((folder / DuplicateFileName(m.output, k, total, m.views[v], m.lights[l])).string(), copy,
                          number);
            report(++done);
          }
        }
      }
    } catch (...) {
      std::lock_guard lock(errorMutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  const int threads = std::clamp(options.threads, 1, std::max(1, lights));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  progress.Finish();
  if (error) std::rethrow_exception(error);

  DatasetSummary summary;
  summary.images = done;
  summary.missing = static_cast<int>(m.defects.missing.size());
  summary.duplicates = static_cast<int>(m.defects.duplicates.size());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log::Info("synthesizer: wrote {} images in {:.2f} s", summary.images, summary.seconds);
  return summary;
}

}  // namespace btf::synth
