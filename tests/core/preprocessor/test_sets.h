// Shared fixtures of the Preprocessor tests: tiny synthetic data sets in each public layout, a
// fresh scratch folder per test, and running the pipeline on them.
#pragma once

#include "preprocess/preprocessor.h"

#include "synth/material.h"

#include <filesystem>
#include <string>
#include <vector>

namespace btf::preprocess::test {

namespace fs = std::filesystem;

// $BTFCUT_TEMP_DIR/preprocessor-tests/<suite>.<test>, emptied.
fs::path FreshDir();

// 8x8 texels, 3 channels, 4 views (0 deg; 30 deg x 3) x 5 lights (0 deg; 45 deg x 4): every angle
// a whole number of degrees. Noise albedo and a GGX lobe, so that texels and directions differ.
synth::Material TinyMaterial(synth::Layout layout, synth::ImageFormat format);

// Writes the set under `dir` (created).
void WriteSet(const synth::Material& material, const fs::path& dir);

// The config the bundled file would give, in code: `layout` reading `in`, writing `out`.
PreprocessorConfig MakeConfig(Layout layout, const fs::path& in, const fs::path& out);

// Files (recursively) under `dir`: the tests check that a failure left nothing behind.
std::vector<fs::path> FilesUnder(const fs::path& dir);

// The ground truth of image (view, light) of `material`: linear, clamped like the writer does.
std::vector<float> Truth(const synth::Material& material, int view, int light, bool clampToOne);

std::vector<std::byte> ReadAll(const fs::path& file);

}  // namespace btf::preprocess::test
