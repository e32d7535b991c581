// Internal: merges a config file and everything it includes (`src`) into one pugixml tree,
// recording where each element and attribute was written (rules in config.h, class Document).
#pragma once

#include "btfcut/config/document_state.h"
#include "btfcut/config/marker_substitution.h"
#include "btfcut/config/source_file.h"

#include <string>
#include <vector>

namespace btf::config {

class IncludeResolver {
 public:
  // `values` are needed because an include path may itself contain markers.
  IncludeResolver(DocumentState& state, const MarkerValues& values) : state_(state), values_(values) {}
  // Builds state.doc from `top`. Throws ConfigError for bad includes, at the including file:line.
  void Merge(const SourceFile& top);

 private:
  void MergeInto(const SourceFile& file, int fileIndex, pugi::xml_node from, pugi::xml_node to);
  void Include(const SourceFile& file, pugi::xml_node from, pugi::xml_attribute src, pugi::xml_node to);

  DocumentState& state_;
  const MarkerValues& values_;
  std::vector<std::string> openFiles_;  // canonical paths of the include chain, for cycles
};

}  // namespace btf::config
