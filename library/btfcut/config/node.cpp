// Node navigation: names, origins, children, raw attributes and text, with usage bookkeeping.
// Everything a Node hands out is marked used here, which is what makes CheckAllUsed() possible.
#include "btfcut/config/config.h"
#include "btfcut/config/document_state.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace btf::config {
namespace {

bool IsText(pugi::xml_node node) { return node.type() == pugi::node_pcdata || node.type() == pugi::node_cdata; }

}  // namespace

std::string Node::Name() const {
  BTF_CHECK(Valid());
  return ToPugi(handle_).name();
}

const std::string& Node::File() const {
  BTF_CHECK(Valid());
  return state_->FileName(state_->OriginOf(ToPugi(handle_)));
}

int Node::Line() const {
  BTF_CHECK(Valid());
  return state_->OriginOf(ToPugi(handle_)).line;
}

std::string Node::Where() const { return fmt::format("{}:{}", File(), Line()); }

void Node::Fail(const std::string& message) const { throw ConfigError(File(), Line(), message); }

Node Node::Child(std::string_view name) const {
  BTF_CHECK(Valid());
  const pugi::xml_node self = ToPugi(handle_);
  state_->queriedChildren[self.internal_object()].emplace(name);
  pugi::xml_node found;
  for (pugi::xml_node child : self.children()) {
    if (child.type() != pugi::node_element || child.name() != name) continue;
    if (found) {
      // Silently taking the first of two would make the second look like a typo to CheckAllUsed().
      const Node first(state_, found.internal_object());
      Node(state_, child.internal_object())
          .Fail(fmt::format("<{}> may appear only once in <{}> (first at {})", name, self.name(), first.Where()));
    }
    found = child;
  }
  if (!found) return {};
  state_->usedElements.insert(found.internal_object());
  return Node(state_, found.internal_object());
}

Node Node::RequiredChild(std::string_view name) const {
  Node child = Child(name);
  if (!child) Fail(fmt::format("<{}> needs a child element <{}>", Name(), name));
  return child;
}

std::vector<Node> Node::Children(std::string_view name) const {
  BTF_CHECK(Valid());
  const pugi::xml_node self = ToPugi(handle_);
  state_->queriedChildren[self.internal_object()].emplace(name);
  std::vector<Node> result;
  for (pugi::xml_node child : self.children()) {
    if (child.type() != pugi::node_element || child.name() != name) continue;
    state_->usedElements.insert(child.internal_object());
    result.push_back(Node(state_, child.internal_object()));
  }
  return result;
}

std::vector<Node> Node::Children() const {
  BTF_CHECK(Valid());
  const pugi::xml_node self = ToPugi(handle_);
  std::vector<Node> result;
  for (pugi::xml_node child : self.children()) {
    if (child.type() != pugi::node_element) continue;
    state_->queriedChildren[self.internal_object()].emplace(child.name());
    state_->usedElements.insert(child.internal_object());
    result.push_back(Node(state_, child.internal_object()));
  }
  return result;
}

bool Node::Has(std::string_view attribute) const {
  BTF_CHECK(Valid());
  const pugi::xml_node self = ToPugi(handle_);
  state_->queriedAttributes[self.internal_object()].emplace(attribute);
  const pugi::xml_attribute found = self.attribute(std::string(attribute).c_str());
  if (found) state_->usedAttributes.insert(found.internal_object());
  return static_cast<bool>(found);
}

std::string Node::RawAttribute(std::string_view attribute) const {
  if (!Has(attribute)) Fail(fmt::format("<{}> needs attribute '{}'", Name(), attribute));
  return ToPugi(handle_).attribute(std::string(attribute).c_str()).value();
}

void Node::FailAttribute(std::string_view attribute, const std::string& message) const {
  BTF_CHECK(Valid());
  const pugi::xml_node self = ToPugi(handle_);
  const pugi::xml_attribute found = self.attribute(std::string(attribute).c_str());
  const Origin origin = found ? state_->OriginOf(found, self) : state_->OriginOf(self);
  throw ConfigError(state_->FileName(origin), origin.line,
                    fmt::format("attribute '{}' of <{}>: {}", attribute, self.name(), message));
}

void Node::FailEnum(std::string_view attribute, const std::string& value, const std::vector<std::string>& names) const {
  FailAttribute(attribute, fmt::format("expected one of {}, got '{}'", fmt::join(names, ", "), value));
}

std::string Node::Text() const {
  BTF_CHECK(Valid());
  const pugi::xml_node self = ToPugi(handle_);
  state_->readTexts.insert(self.internal_object());
  // Pieces are already trimmed by the merge; several appear only around CDATA or child elements.
  std::string text;
  for (pugi::xml_node child : self.children()) {
    if (IsText(child)) text += child.value();
  }
  if (text.empty()) Fail(fmt::format("<{}> needs text content", self.name()));
  return text;
}

}  // namespace btf::config
