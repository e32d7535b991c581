// Node::CheckAllUsed(): the strictness check that turns a typo in a config into an error.
// Whatever no accessor read is reported with its file:line and the names the code asked for there.
#include "btfcut/config/config.h"
#include "btfcut/config/document_state.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace btf::config {
namespace {

std::string KnownHere(const std::unordered_map<const pugi::xml_node_struct*, NameSet>& queried, pugi::xml_node element,
                      std::string_view what) {
  const auto it = queried.find(element.internal_object());
  if (it == queried.end() || it->second.empty()) return fmt::format("no {} are read here", what);
  return fmt::format("known here: {}", fmt::join(it->second, ", "));
}

// Keeps the message one line when a whole paragraph of stray text sits in an element.
std::string Abbreviated(std::string_view text) {
  constexpr std::size_t kMaximum = 40;
  return text.size() <= kMaximum ? std::string(text) : std::string(text.substr(0, kMaximum)) + "...";
}

void CheckBelow(const DocumentState& state, pugi::xml_node element) {
  for (pugi::xml_attribute attribute : element.attributes()) {
    if (state.usedAttributes.contains(attribute.internal_object())) continue;
    const Origin origin = state.OriginOf(attribute, element);
    throw ConfigError(state.FileName(origin), origin.line,
                      fmt::format("unknown attribute '{}' of <{}> ({})", attribute.name(), element.name(),
                                  KnownHere(state.queriedAttributes, element, "attributes")));
  }
  if (!state.readTexts.contains(element.internal_object())) {
    for (pugi::xml_node child : element.children()) {
      if (child.type() != pugi::node_pcdata && child.type() != pugi::node_cdata) continue;
      const Origin origin = state.OriginOf(element);
      throw ConfigError(state.FileName(origin), origin.line,
                        fmt::format("unexpected text '{}' in <{}> (its text is not read)", Abbreviated(child.value()),
                                    element.name()));
    }
  }
  for (pugi::xml_node child : element.children()) {
    if (child.type() != pugi::node_element) continue;
    if (!state.usedElements.contains(child.internal_object())) {
      const Origin origin = state.OriginOf(child);
      throw ConfigError(state.FileName(origin), origin.line,
                        fmt::format("unknown element <{}> in <{}> ({})", child.name(), element.name(),
                                    KnownHere(state.queriedChildren, element, "elements")));
    }
    CheckBelow(state, child);
  }
}

}  // namespace

void Node::CheckAllUsed() const {
  BTF_CHECK(Valid());
  CheckBelow(*state_, ToPugi(handle_));
}

}  // namespace btf::config
