// Resolves <Element src="file.xml"/> includes by copying the included root into the merged tree.
// Copies by hand rather than with pugixml's append_copy so that every copy gets its origin.
#include "btfcut/config/include_resolver.h"

#include "btfcut/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace btf::config {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIncludeAttribute = "src";

// Identity of a file for cycle detection; weakly_canonical also works for Parse()'s made-up names.
std::string Identity(const std::string& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path), error);
  return error ? fs::absolute(path).lexically_normal().string() : canonical.string();
}

std::string_view Trimmed(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n";
  const std::size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpace) - first + 1);
}

}  // namespace

void IncludeResolver::Merge(const SourceFile& top) {
  const int fileIndex = state_.AddFile(top.Name());
  const pugi::xml_node root = top.Root();
  pugi::xml_node merged = state_.doc.append_child(root.name());
  state_.elementOrigins[merged.internal_object()] = Origin{fileIndex, top.LineOf(root)};
  openFiles_.push_back(Identity(top.Name()));
  MergeInto(top, fileIndex, root, merged);
  openFiles_.pop_back();
}

void IncludeResolver::MergeInto(const SourceFile& file, int fileIndex, pugi::xml_node from, pugi::xml_node to) {
  // Attributes already on `to` came from the including element and win; a name repeated within
  // `from` itself is a mistake that pugixml does not catch.
  std::vector<std::string_view> own;
  pugi::xml_attribute src;
  for (pugi::xml_attribute attribute : from.attributes()) {
    const std::string_view name = attribute.name();
    if (std::find(own.begin(), own.end(), name) != own.end()) {
      throw ConfigError(file.Name(), file.LineOf(attribute, from),
                        fmt::format("duplicate attribute '{}' of <{}>", name, from.name()));
    }
    own.push_back(name);
    if (name == kIncludeAttribute) {
      src = attribute;
      continue;
    }
    if (to.attribute(attribute.name())) continue;
    pugi::xml_attribute copy = to.append_attribute(attribute.name());
    copy.set_value(attribute.value());
    state_.attributeOrigins[copy.internal_object()] = Origin{fileIndex, file.LineOf(attribute, from)};
  }
  if (src) Include(file, from, src, to);

  for (pugi::xml_node child : from.children()) {
    if (child.type() == pugi::node_element) {
      pugi::xml_node copy = to.append_child(child.name());
      state_.elementOrigins[copy.internal_object()] = Origin{fileIndex, file.LineOf(child)};
      MergeInto(file, fileIndex, child, copy);
    } else if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      const std::string_view text = Trimmed(child.value());
      if (text.empty()) continue;
      to.append_child(child.type()).set_value(std::string(text).c_str());
    }
  }
}

void IncludeResolver::Include(const SourceFile& file, pugi::xml_node from, pugi::xml_attribute src, pugi::xml_node to) {
  const int line = file.LineOf(src, from);
  auto error = [&](const std::string& message) {
    return ConfigError(file.Name(), line, fmt::format("<{} src=\"{}\">: {}", from.name(), src.value(), message));
  };
  std::string target;
  const std::string markerError = SubstituteMarkers(src.value(), values_, target);
  if (!markerError.empty()) throw error(markerError);
  if (target.empty()) throw error("empty include path");

  fs::path path(target);
  if (path.is_relative()) path = fs::path(file.Name()).parent_path() / path;
  const std::string pathName = path.lexically_normal().string();
  std::error_code ignored;
  if (!fs::is_regular_file(pathName, ignored)) {
    throw error(fs::exists(pathName, ignored) ? fmt::format("'{}' is not a regular file", pathName)
                                              : fmt::format("included file '{}' does not exist", pathName));
  }
  const std::string identity = Identity(pathName);
  if (std::find(openFiles_.begin(), openFiles_.end(), identity) != openFiles_.end()) {
    throw error(fmt::format("include cycle: '{}' is already being included", pathName));
  }

  std::unique_ptr<SourceFile> included;
  try {
    included = SourceFile::Read(pathName);
  } catch (const IoError& e) {
    throw error(e.what());
  }
  const pugi::xml_node root = included->Root();
  if (std::string_view(root.name()) != from.name()) {
    throw error(fmt::format("the root element of '{}' is <{}> (line {}), but an include into <{}> needs <{}>", pathName,
                            root.name(), included->LineOf(root), from.name(), from.name()));
  }
  openFiles_.push_back(identity);
  MergeInto(*included, state_.AddFile(pathName), root, to);
  openFiles_.pop_back();
}

}  // namespace btf::config
