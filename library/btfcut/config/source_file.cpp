// Reads one config file and maps pugixml's byte offsets to the line numbers users see.
// Malformed XML becomes a ConfigError at the line pugixml stopped at.
#include "btfcut/config/source_file.h"

#include "btfcut/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>

namespace btf::config {
namespace {

std::string ReadWholeFile(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) ThrowErrno(path, "cannot open config file");
  std::string text;
  char buffer[1 << 14];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, count);
  const bool failed = std::ferror(file) != 0;
  const int savedErrno = errno;
  std::fclose(file);
  if (failed) {
    errno = savedErrno;
    ThrowErrno(path, "cannot read config file");
  }
  return text;
}

}  // namespace

std::unique_ptr<SourceFile> SourceFile::Read(const std::string& path) {
  return std::unique_ptr<SourceFile>(new SourceFile(ReadWholeFile(path), path));
}

std::unique_ptr<SourceFile> SourceFile::FromText(std::string_view xml, const std::string& name) {
  return std::unique_ptr<SourceFile>(new SourceFile(std::string(xml), name));
}

SourceFile::SourceFile(std::string text, std::string name) : name_(std::move(name)), size_(text.size()) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') lineStarts_.push_back(i + 1);
  }
  // Comments, declarations and processing instructions are dropped: a config is elements,
  // attributes and text only. Forcing UTF-8 keeps pugixml's offsets equal to our byte offsets.
  const pugi::xml_parse_result result =
      doc_.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw ConfigError(name_, LineAt(result.offset), fmt::format("malformed XML: {}", result.description()));
  }
  int roots = 0;
  for (pugi::xml_node child : doc_.children()) {
    if (child.type() == pugi::node_element && ++roots == 2) {
      throw ConfigError(name_, LineOf(child),
                        fmt::format("malformed XML: second root element <{}> (a file has one root)", child.name()));
    }
  }
}

int SourceFile::LineAt(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - lineStarts_.begin()) + 1;
}

int SourceFile::LineOf(pugi::xml_node element) const { return LineAt(element.offset_debug()); }

int SourceFile::LineOf(pugi::xml_attribute attribute, pugi::xml_node owner) const {
  // pugixml parses in place, so an attribute's name points into the same buffer as its element's
  // name, whose offset we know; that gives the attribute's own line in multi-line elements. The
  // bounds check keeps us on the element's line should that ever not hold.
  const std::ptrdiff_t ownerOffset = owner.offset_debug();
  if (ownerOffset < 0) return 0;
  const auto base = reinterpret_cast<std::uintptr_t>(owner.name()) - static_cast<std::uintptr_t>(ownerOffset);
  const auto position = reinterpret_cast<std::uintptr_t>(attribute.name());
  if (position < base || position - base >= size_) return LineAt(ownerOffset);
  return LineAt(static_cast<std::ptrdiff_t>(position - base));
}

}  // namespace btf::config
