// The hard-case chain: one synthesized material through every tool as users run them (synthesizer,
// preprocessor, resampler, compressor, previewer compare), every output read back and checked.
#pragma once

#include "btfcut/formats/temp_btf.h"
#include "support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace btf::test::hard {

// One tool run: exit code, its stderr (the error message) and wall time.
struct Stage {
  std::string tool;
  int exitCode = -1;
  std::string err;
  double seconds = 0;
};

// The values of one output file as its reader returns them.
struct ValueStats {
  std::uint64_t count = 0;
  std::uint64_t nonFinite = 0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0, sumSquares = 0;  // of the finite values
  void Add(float value);
  double Mean() const;
  double StdDev() const;
};

struct ChainResult {
  std::vector<Stage> stages;         // in order, up to and including the first that failed
  nlohmann::json compress;           // compressor --report
  nlohmann::json compare;            // previewer compare.xml --report
  format::TempBtfHeader tempHeader;  // the measured directions as the Preprocessor read them
  ValueStats tempBtf, onionBtf;
  // The codeBTF decoded by the Evaluator (C++ path, nearest) at every onionBTF grid point of every
  // texel, and its error against the onionBTF: the same measure as the compressor's report.
  ValueStats decoded;
  double decodedRmse = 0, decodedRelativeRmse = 0;
  ValueStats images;  // the compare's original/compressed/difference PNGs and EXRs
  bool Completed() const;
  const Stage* Failed() const;  // the stage that stopped the chain, or null
  double Seconds() const;
};

// Runs data/materials/hard/<material>.xml through the chain in `dir`, preprocessing with
// `preprocessConfig` (a path; a bare name is a bundled config, data/configs/<name>); stops at the
// first tool that fails (its Stage says why). With `stopAfterSynthesis` only the synthesizer runs.
ChainResult RunChain(const std::string& material, const std::string& preprocessConfig, const TempDir& dir,
                     bool stopAfterSynthesis = false);
// Runs the preprocessor on the chain's raw set (after RunChain(..., true) and any damage done to it).
Stage Preprocess(const std::string& preprocessConfig, const TempDir& dir);

// What every case must show when the chain completes: every stage exit 0, no non-finite value in
// any output file or report, qualities in their ranges.
void ExpectFiniteEverywhere(const ChainResult& result);

// Largest |tempBTF - ground truth| over every sample, less `absolute + relative * |truth|` (<= 0:
// within tolerance): the Synthesizer's renderer evaluates the material at the tempBTF's directions.
double WorstExcessOverTruth(const std::string& material, const std::string& tempBtf, double absolute, double relative);

// "[ figures ] <case>: ..." on stdout: the line docs/hard-cases.md quotes.
void PrintFigures(const std::string& name, const ChainResult& result);

std::string DataDir();

}  // namespace btf::test::hard
