// The Preprocessor pipeline (spec 6.2.1) RawBTFReader -> Reshaper -> TempBTFWriter, and its
// <Preprocessor> config element parsed into typed options. main.cpp is a thin shell over Main().
#pragma once

#include "preprocess/bonn_btf_reader.h"
#include "preprocess/raw_btf_reader.h"
#include "preprocess/reshaper.h"

#include "btfcut/config/config.h"
#include "btfcut/formats/temp_btf.h"

#include <cstdint>
#include <optional>
#include <string>

namespace btf::cli {
class Report;
}

namespace btf::preprocess {

struct PreprocessorConfig {
  FolderReaderOptions input;
  std::optional<BonnReaderOptions> bonn;  // set: the input is one Bonn .btf file, `input` unused
  std::string outputPath;
  std::uint32_t texelsPerBlock = 0;  // 0: the tempBTF writer's default
  ReshapeOptions reshape;
};

// Reads <Preprocessor> (see data/configs/preprocess_*.xml for every setting). `markers` give the
// defaults that depend on the environment (the temp dir for scratch files).
PreprocessorConfig ParseConfig(const config::Node& node, const config::Markers& markers);

struct PreprocessResult {
  format::TempBtfHeader header;
  ReshapeStats reshape;
  double seconds = 0.0;  // scan to commit
  std::uint64_t outputBytes = 0;
};

// Runs the whole pipeline; the output appears only when complete. `report` may be null.
PreprocessResult RunPreprocessor(const PreprocessorConfig& config, cli::Report* report);

// The Bonn path (bonn_preprocess.cpp): texel-major, so the Reshaper is not involved.
PreprocessResult PreprocessBonn(const PreprocessorConfig& config, cli::Report& figures);

// The `preprocessor CONFIG.xml IN OUT.tempBTF` executable; returns the exit code.
int Main(int argc, char** argv);

}  // namespace btf::preprocess
