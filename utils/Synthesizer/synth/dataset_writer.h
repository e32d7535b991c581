// Writes a material as a raw measured data set in a public layout (UBO2003, UTIA, ATRIUM HDR),
// defects included: the input of the Preprocessor, with a known ground truth behind it.
#pragma once

#include "synth/material.h"

#include <filesystem>
#include <string>
#include <vector>

namespace btf::synth {

struct DatasetOptions {
  int threads = 2;       // image encoding dominates; 2 shares a small machine politely
  bool replace = false;  // remove existing tv###_pv### folders in the output folder first
};

struct DatasetSummary {
  int images = 0;      // files written, duplicates included
  int missing = 0;     // directions left out on purpose
  int duplicates = 0;  // extra copies
  double seconds = 0.0;
};

// "tv030_pv030": view elevation and azimuth in whole degrees (every layout).
std::string ViewFolderName(Direction view);
// "00008 tl000 pl000 tv030 pv030.jpg" (UBO2003, ATRIUM) or "tl000_pl000_tv030_pv030.png" (UTIA).
// `runningNumber` is ignored by UTIA, which has none.
std::string ImageFileName(const OutputParams& output, int runningNumber, Direction view, Direction light);
std::string Extension(ImageFormat format);  // "jpg", "png", "exr", "hdr"
// EXR channel names: Output::channelNames, else R,G,B / X,Y,Z / Y / S0..Sn-1 (zero-padded so that
// the alphabetical order of EXR files is the band order).
std::vector<std::string> ChannelNames(const OutputParams& output, int channels);

// Relative paths (folder/file) of every file the set has, in running-number order, then the
// duplicates: what WriteDataset writes.
std::vector<std::string> DatasetFiles(const Material& material);

// Renders and writes every (view, light) image under `outDir` (created). Throws btf::Error when
// `outDir` holds anything and `replace` is off, when two directions round to one file name, or on
// I/O failure. Same material -> same bytes, whatever the thread count.
DatasetSummary WriteDataset(const Material& material, const std::filesystem::path& outDir,
                            const DatasetOptions& options = {});

}  // namespace btf::synth
