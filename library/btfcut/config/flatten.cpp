// Node::Flatten: a merged config tree as key/value Settings, so that something derived from "the
// whole effective configuration" (a run fingerprint) needs no hand-kept list of attributes.
#include "btfcut/config/config.h"
#include "btfcut/config/document_state.h"

#include <fmt/format.h>

#include <map>

namespace btf::config {
namespace {

// The step of `element` in a key: a discriminating id/name keeps keys stable when an element is
// inserted before it; position only where siblings share a name and have neither.
std::string Step(pugi::xml_node element) {
  for (const char* attribute : {"id", "name"}) {
    if (const pugi::xml_attribute a = element.attribute(attribute))
      return fmt::format("{}[{}={}]", element.name(), attribute, a.value());
  }
  const pugi::xml_node parent = element.parent();
  int position = 0, count = 0;
  for (pugi::xml_node sibling : parent.children(element.name())) {
    ++count;
    if (sibling == element) position = count;
  }
  return count > 1 ? fmt::format("{}[{}]", element.name(), position) : std::string(element.name());
}

void Walk(const DocumentState& state, pugi::xml_node element, const std::string& path, std::vector<Setting>& out,
          std::map<std::string, int>& seen) {
  const auto where = [&](const Origin& o) { return fmt::format("{}:{}", state.FileName(o), o.line); };
  const auto add = [&](std::string key, std::string value, const Origin& origin) {
    // Two siblings with the same id (an error the reader reports) must not merge into one key.
    if (const int n = seen[key]++; n > 0) key += fmt::format("~{}", n + 1);
    out.push_back({std::move(key), std::move(value), where(origin)});
  };
  for (pugi::xml_attribute a : element.attributes()) add(path + "@" + a.name(), a.value(), state.OriginOf(a, element));
  std::string text;
  for (pugi::xml_node child : element.children()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) text += child.value();
  }
  if (!text.empty()) add(path + "#text", text, state.OriginOf(element));
  for (pugi::xml_node child : element.children()) {
    if (child.type() == pugi::node_element) Walk(state, child, path + "/" + Step(child), out, seen);
  }
}

}  // namespace

std::vector<Setting> Node::Flatten() const {
  BTF_CHECK(Valid());
  std::vector<Setting> settings;
  std::map<std::string, int> seen;
  Walk(*state_, ToPugi(handle_), Name(), settings, seen);
  return settings;
}

}  // namespace btf::config
