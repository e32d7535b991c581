// Internal: one XML file as written on disk, parsed by pugixml, with offset-to-line lookup.
// Each file of an include tree is parsed once into a SourceFile and then copied into the merge.
#pragma once

#include <pugixml.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace btf::config {

class SourceFile {
 public:
  // Throws IoError when the file cannot be read, ConfigError "file:line" when it is not XML.
  static std::unique_ptr<SourceFile> Read(const std::string& path);
  static std::unique_ptr<SourceFile> FromText(std::string_view xml, const std::string& name);

  const std::string& Name() const { return name_; }
  pugi::xml_node Root() const { return doc_.document_element(); }
  int LineOf(pugi::xml_node element) const;
  int LineOf(pugi::xml_attribute attribute, pugi::xml_node owner) const;

 private:
  SourceFile(std::string text, std::string name);
  int LineAt(std::ptrdiff_t offset) const;

  std::string name_;
  std::size_t size_ = 0;
  std::vector<std::size_t> lineStarts_;  // offset of the first byte of every line after the first
  pugi::xml_document doc_;
};

}  // namespace btf::config
