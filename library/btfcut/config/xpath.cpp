// XPath queries over the merged tree (Node::Select), so one query can reach into included files.
// Results count as read, and so do the elements on the way to them, for CheckAllUsed().
#include "btfcut/config/config.h"
#include "btfcut/config/document_state.h"

#include <fmt/format.h>

#include <algorithm>

namespace btf::config {
namespace {

void MarkWithAncestors(DocumentState& state, pugi::xml_node element) {
  for (pugi::xml_node node = element; node.type() == pugi::node_element; node = node.parent()) {
    state.usedElements.insert(node.internal_object());
    const pugi::xml_node parent = node.parent();
    if (parent.type() == pugi::node_element) {
      state.queriedChildren[parent.internal_object()].emplace(node.name());
    }
  }
}

// The elements selected by `xpath`, in document order, without repeats; attribute and text hits
// yield their element. Only what is returned is marked, so SelectOne leaves later matches unread.
std::vector<pugi::xml_node> Query(DocumentState& state, pugi::xml_node self, std::string_view xpath, bool firstOnly) {
  pugi::xpath_node_set found;
  try {
    found = self.select_nodes(std::string(xpath).c_str());
  } catch (const pugi::xpath_exception& e) {
    const Origin origin = state.OriginOf(self);
    throw ConfigError(state.FileName(origin), origin.line,
                      fmt::format("invalid XPath query '{}': {}", xpath, e.what()));
  }
  found.sort();
  std::vector<pugi::xml_node> result;
  for (const pugi::xpath_node& hit : found) {
    pugi::xml_node element = hit.attribute() ? hit.parent() : hit.node();
    const bool isText = element.type() == pugi::node_pcdata || element.type() == pugi::node_cdata;
    if (isText) element = element.parent();
    if (element.type() != pugi::node_element) continue;  // e.g. "/" selects the document itself
    if (hit.attribute()) {
      state.usedAttributes.insert(hit.attribute().internal_object());
      state.queriedAttributes[element.internal_object()].emplace(hit.attribute().name());
    }
    if (isText) state.readTexts.insert(element.internal_object());
    MarkWithAncestors(state, element);
    if (std::find(result.begin(), result.end(), element) == result.end()) result.push_back(element);
    if (firstOnly) break;
  }
  return result;
}

}  // namespace

std::vector<Node> Node::Select(std::string_view xpath) const {
  BTF_CHECK(Valid());
  std::vector<Node> result;
  for (pugi::xml_node element : Query(*state_, ToPugi(handle_), xpath, false)) {
    result.push_back(Node(state_, element.internal_object()));
  }
  return result;
}

Node Node::SelectOne(std::string_view xpath) const {
  BTF_CHECK(Valid());
  const std::vector<pugi::xml_node> first = Query(*state_, ToPugi(handle_), xpath, true);
  return first.empty() ? Node() : Node(state_, first.front().internal_object());
}

}  // namespace btf::config
