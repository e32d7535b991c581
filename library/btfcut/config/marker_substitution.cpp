// Replaces BTFCUT_DATA_DIR, BTFCUT_ARGn and the other markers in attribute values and text.
// A marker is found by its prefix and ends where its name cannot go on, so ARG10 is not ARG1 + "0".
#include "btfcut/config/marker_substitution.h"

#include "btfcut/errors.h"

#include <fmt/format.h>

#include <charconv>
#include <utility>

namespace btf::config {
namespace {

constexpr std::string_view kPrefix = "BTFCUT_";
constexpr std::string_view kArgument = "ARG";

bool IsAsciiDigit(char c) { return c >= '0' && c <= '9'; }
bool IsAsciiLetter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
// '_' deliberately ends a marker: "BTFCUT_ARG1_onion" is argument 1 followed by "_onion".
bool ContinuesName(std::string_view rest, std::size_t at) {
  return at < rest.size() && (IsAsciiLetter(rest[at]) || IsAsciiDigit(rest[at]));
}

std::string KnownMarkers(std::size_t argumentCount) {
  std::string known = "BTFCUT_DATA_DIR, BTFCUT_TEMP_DIR, BTFCUT_WORKING_DIR, BTFCUT_CONFIG_DIR";
  if (argumentCount == 1) known += ", BTFCUT_ARG1";
  if (argumentCount > 1) known += fmt::format(", BTFCUT_ARG1 ... BTFCUT_ARG{}", argumentCount);
  return known;
}

}  // namespace

std::string SubstituteMarkers(std::string_view text, const MarkerValues& values, std::string& out) {
  const std::pair<std::string_view, const std::string*> named[] = {
      {"DATA_DIR", &values.dataDir},
      {"TEMP_DIR", &values.tempDir},
      {"WORKING_DIR", &values.workingDir},
      {"CONFIG_DIR", &values.configDir},
  };
  out.clear();
  std::size_t position = 0;
  for (std::size_t hit = text.find(kPrefix); hit != std::string_view::npos; hit = text.find(kPrefix, position)) {
    out.append(text.substr(position, hit - position));
    const std::string_view rest = text.substr(hit + kPrefix.size());
    std::size_t length = 0;  // of the marker's name after the prefix; 0 while unrecognised
    for (const auto& [name, value] : named) {
      if (rest.starts_with(name) && !ContinuesName(rest, name.size())) {
        out += *value;
        length = name.size();
        break;
      }
    }
    if (length == 0 && rest.starts_with(kArgument)) {
      std::size_t end = kArgument.size();
      while (end < rest.size() && IsAsciiDigit(rest[end])) ++end;
      if (end > kArgument.size() && !ContinuesName(rest, end)) {
        const std::string_view digits = rest.substr(kArgument.size(), end - kArgument.size());
        std::size_t index = 0;
        const auto parsed = std::from_chars(digits.data(), digits.data() + digits.size(), index);
        const std::string marker = fmt::format("{}{}", kPrefix, rest.substr(0, end));
        if (parsed.ec == std::errc() && index == 0) {
          return fmt::format("marker {}: arguments are numbered from BTFCUT_ARG1", marker);
        }
        if (parsed.ec != std::errc() || index > values.args.size()) {
          return fmt::format(
              "marker {} needs command-line argument {}, but {} given after the config file", marker, digits,
              values.args.empty()
                  ? std::string("none was")
                  : fmt::format("only {} {}", values.args.size(), values.args.size() == 1 ? "was" : "were"));
        }
        out += values.args[index - 1];
        length = end;
      }
    }
    if (length == 0) {
      std::size_t end = 0;
      while (end < rest.size() && (ContinuesName(rest, end) || rest[end] == '_')) ++end;
      return fmt::format("unknown marker '{}{}' (known: {})", kPrefix, rest.substr(0, end),
                         KnownMarkers(values.args.size()));
    }
    position = hit + kPrefix.size() + length;
  }
  out.append(text.substr(position));
  return {};
}

namespace {

void SubstituteBelow(DocumentState& state, pugi::xml_node element, const MarkerValues& values) {
  std::string replaced;
  for (pugi::xml_attribute attribute : element.attributes()) {
    const std::string error = SubstituteMarkers(attribute.value(), values, replaced);
    if (!error.empty()) {
      const Origin origin = state.OriginOf(attribute, element);
      throw ConfigError(state.FileName(origin), origin.line,
                        fmt::format("attribute '{}' of <{}>: {}", attribute.name(), element.name(), error));
    }
    attribute.set_value(replaced.c_str());
  }
  for (pugi::xml_node child : element.children()) {
    if (child.type() == pugi::node_element) {
      SubstituteBelow(state, child, values);
    } else if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      const std::string error = SubstituteMarkers(child.value(), values, replaced);
      if (!error.empty()) {
        const Origin origin = state.OriginOf(element);
        throw ConfigError(state.FileName(origin), origin.line, fmt::format("text of <{}>: {}", element.name(), error));
      }
      child.set_value(replaced.c_str());
    }
  }
}

}  // namespace

void SubstituteMarkersInDocument(DocumentState& state, const MarkerValues& values) {
  for (pugi::xml_node child : state.doc.children()) {
    if (child.type() == pugi::node_element) SubstituteBelow(state, child, values);
  }
}

}  // namespace btf::config
