// Internal: replacing the predefined BTFCUT_* markers in config values (rules in config.h).
// Runs on the merged tree, so included files see the same markers as the top-level one.
#pragma once

#include "btfcut/config/document_state.h"

#include <string>
#include <string_view>
#include <vector>

namespace btf::config {

struct MarkerValues {
  std::string dataDir;
  std::string tempDir;
  std::string workingDir;
  std::string configDir;
  std::vector<std::string> args;
};

// Writes `text` with every marker replaced to `out`. Returns an error message (unknown marker,
// argument not given), empty on success.
std::string SubstituteMarkers(std::string_view text, const MarkerValues& values, std::string& out);

// Substitutes every attribute value and text of state.doc; errors name the value's file:line.
void SubstituteMarkersInDocument(DocumentState& state, const MarkerValues& values);

}  // namespace btf::config
