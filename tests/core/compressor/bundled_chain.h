// The main job's way for the quality regression tests: a bundled material at a small size through
// the real synthesizer, preprocessor and resampler executables, and the compressor on the result.
#pragma once

#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>

namespace btf::test {

inline std::string BundledDataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

// Runs `tool arguments --quiet` in `dir`; a failure is a fatal gtest failure naming the tool.
inline void RunToolOk(const TempDir& dir, const char* tool, const std::string& arguments) {
  const ToolResult r = RunTool(tool, arguments + " --quiet", dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << tool << ": " << r.err;
}

// data/materials/MATERIAL at side x side texels -> dir/m.onionBTF (via raw/ and m.tempBTF).
inline void BundledMaterialToOnion(const TempDir& dir, const std::string& material, int side) {
  std::string xml = Slurp(BundledDataDir() + "/materials/" + material);
  xml = std::regex_replace(xml, std::regex("width=\"[0-9]+\" height=\"[0-9]+\""),
                           fmt::format("width=\"{0}\" height=\"{0}\"", side));
  ASSERT_NE(xml.find(fmt::format("width=\"{}\"", side)), std::string::npos) << material;
  std::ofstream(dir.File("material.xml")) << xml;
  const std::string data = BundledDataDir();
  RunToolOk(dir, "synthesizer", fmt::format("'{}' '{}'", dir.File("material.xml"), dir.File("raw")));
  if (::testing::Test::HasFatalFailure()) return;
  RunToolOk(dir, "preprocessor",
            fmt::format("{}/configs/preprocess_ubo2003.xml '{}' '{}'", data, dir.File("raw"), dir.File("m.tempBTF")));
  if (::testing::Test::HasFatalFailure()) return;
  RunToolOk(dir, "resampler",
            fmt::format("{}/configs/resample.xml '{}' '{}'", data, dir.File("m.tempBTF"), dir.File("m.onionBTF")));
}

// compressor CONFIG m.onionBTF OUT.codeBTF --report REPORT.
inline void CompressOnion(const TempDir& dir, const std::string& config, const std::string& code,
                          const std::string& report) {
  RunToolOk(
      dir, "compressor",
      fmt::format("'{}' '{}' '{}' --report '{}'", config, dir.File("m.onionBTF"), dir.File(code), dir.File(report)));
}

}  // namespace btf::test
