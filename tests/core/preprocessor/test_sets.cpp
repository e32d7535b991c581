// Shared fixtures of the Preprocessor tests: material, folders, config, ground truth.
// The Synthesizer writes the sets, so that the layouts are those of its own tested writer.
#include "test_sets.h"

#include "btfcut/cli/progress.h"
#include "btfcut/log.h"
#include "synth/dataset_writer.h"
#include "synth/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace btf::preprocess::test {

fs::path FreshDir() {
  // Only problems on the console: the pipeline's progress would drown the test output.
  log::Options quiet;
  quiet.consoleLevel = log::Level::kWarn;
  log::Configure(quiet);
  cli::Progress::SetEnabled(false);
  const char* temp = std::getenv("BTFCUT_TEMP_DIR");
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(temp ? temp : "/tmp/btfcut") / "preprocessor-tests" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

synth::Material TinyMaterial(synth::Layout layout, synth::ImageFormat format) {
  synth::Material material = synth::DefaultMaterial(8, 8, 3);
  material.name = "tiny";
  material.albedo.pattern = synth::Pattern::kNoise;
  material.albedo.colorA = {0.25f, 0.35f, 0.45f};
  material.albedo.colorB = {0.75f, 0.6f, 0.5f};
  material.albedo.scale = 6.0;
  synth::SpecularLobe lobe;
  lobe.color = {0.04f, 0.04f, 0.04f};
  lobe.alphaX = lobe.alphaY = 0.3;
  material.specular = {lobe};
  material.views = synth::MakeDirections({{0.0, 1, 0.0}, {30.0, 3, 0.0}});
  material.lights = synth::MakeDirections({{0.0, 1, 0.0}, {45.0, 4, 0.0}});
  material.output.layout = layout;
  material.output.format = format;
  // Brighter than the default so that 8-bit codes span most of their range.
  material.output.intensity = 2.0;
  return material;
}

void WriteSet(const synth::Material& material, const fs::path& dir) {
  synth::DatasetOptions options;
  options.threads = 1;
  synth::WriteDataset(material, dir, options);
}

PreprocessorConfig MakeConfig(Layout layout, const fs::path& in, const fs::path& out) {
  PreprocessorConfig config;
  config.input.layout = layout;
  config.input.directory = in.string();
  config.input.transfer = layout == Layout::kUtia ? Transfer::kSrgb : Transfer::kGamma;
  config.outputPath = out.string();
  config.reshape.memoryBudget = std::uint64_t{64} << 20;
  config.reshape.decodeThreads = 2;
  config.reshape.scratchDir = (out.parent_path() / "scratch").string();
  // Budgets of a few KiB force bands on these tiny sets; the test process's own memory would
  // not fit them.
  config.reshape.countProcessMemory = false;
  return config;
}

std::vector<fs::path> FilesUnder(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  return files;
}

std::vector<float> Truth(const synth::Material& material, int view, int light, bool clampToOne) {
  std::vector<float> image = synth::RenderImage(material, material.views[view], material.lights[light]);
  for (float& value : image) value = std::clamp(value, 0.0f, clampToOne ? 1.0f : 1e30f);
  return image;
}

std::vector<std::byte> ReadAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> result(bytes.size());
  std::transform(bytes.begin(), bytes.end(), result.begin(), [](char c) { return static_cast<std::byte>(c); });
  return result;
}

}  // namespace btf::preprocess::test
