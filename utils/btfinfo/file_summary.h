// Header summaries of our files as JSON (btfinfo --json) and as readable text (btfinfo).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace btf::info {

// Opens and validates the file (any of our formats) and describes its header.
// With `verify`, every data block's checksum is checked too.
nlohmann::json Summarize(const std::string& path, bool verify);
// Renders a summary as aligned "key: value" lines.
std::string SummaryText(const nlohmann::json& summary);

}  // namespace btf::info
