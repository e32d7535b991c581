// Internal: what a loaded config Document shares with its Nodes (merged tree, origins, usage).
// Not part of the public API; only the config/*.cpp files include it.
#pragma once

#include <pugixml.hpp>

#include <deque>
#include <functional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace btf::config {

// Where an element or attribute was written, so that errors in included files name that file.
struct Origin {
  int file = 0;  // index into DocumentState::files
  int line = 0;
};

using NameSet = std::set<std::string, std::less<>>;

struct DocumentState {
  pugi::xml_document doc;
  std::string path;       // the top-level file as the caller named it
  std::string configDir;  // its absolute directory (BTFCUT_CONFIG_DIR)
  // A deque because Node::File() hands out references that must survive later includes.
  std::deque<std::string> files;
  // Side tables keyed by pugixml's node and attribute structs (stable for the document's life),
  // which keeps the merged tree free of bookkeeping that EffectiveXml() or XPath could see.
  std::unordered_map<const pugi::xml_node_struct*, Origin> elementOrigins;
  std::unordered_map<const pugi::xml_attribute_struct*, Origin> attributeOrigins;
  std::unordered_set<const pugi::xml_node_struct*> usedElements;
  std::unordered_set<const pugi::xml_attribute_struct*> usedAttributes;
  std::unordered_set<const pugi::xml_node_struct*> readTexts;
  // Names the code asked for at each element, found or not: the "known here" list of CheckAllUsed.
  std::unordered_map<const pugi::xml_node_struct*, NameSet> queriedAttributes;
  std::unordered_map<const pugi::xml_node_struct*, NameSet> queriedChildren;

  int AddFile(const std::string& name) {
    files.push_back(name);
    return static_cast<int>(files.size()) - 1;
  }
  Origin OriginOf(pugi::xml_node element) const {
    auto it = elementOrigins.find(element.internal_object());
    return it == elementOrigins.end() ? Origin{} : it->second;
  }
  // Attributes without an own entry (none today) fall back to their element.
  Origin OriginOf(pugi::xml_attribute attribute, pugi::xml_node owner) const {
    auto it = attributeOrigins.find(attribute.internal_object());
    return it == attributeOrigins.end() ? OriginOf(owner) : it->second;
  }
  const std::string& FileName(const Origin& origin) const { return files.at(origin.file); }
};

inline pugi::xml_node ToPugi(const void* handle) {
  return pugi::xml_node(static_cast<pugi::xml_node_struct*>(const_cast<void*>(handle)));
}

}  // namespace btf::config
