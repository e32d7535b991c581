// Document: loading a config (parse, merge includes, substitute markers, check the root) and
// printing the merged result. The one place where config files enter btfcut.
#include "btfcut/config/config.h"
#include "btfcut/config/document_state.h"
#include "btfcut/config/include_resolver.h"
#include "btfcut/config/marker_substitution.h"
#include "btfcut/config/source_file.h"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>

namespace btf::config {
namespace {

constexpr std::string_view kRootName = "BTFCut";
constexpr std::string_view kVersion = "1.0";

std::shared_ptr<DocumentState> Build(const SourceFile& top, const Markers& markers) {
  auto state = std::make_shared<DocumentState>();
  state->path = top.Name();
  state->configDir = std::filesystem::absolute(top.Name()).lexically_normal().parent_path().string();

  const pugi::xml_node root = top.Root();
  if (root.name() != kRootName) {
    throw ConfigError(top.Name(), top.LineOf(root),
                      fmt::format("the root element is <{}>, but a btfcut config starts with "
                                  "<{} version=\"{}\">",
                                  root.name(), kRootName, kVersion));
  }
  const MarkerValues values{markers.dataDir, markers.tempDir, markers.workingDir, state->configDir, markers.args};
  IncludeResolver(*state, values).Merge(top);
  SubstituteMarkersInDocument(*state, values);

  const pugi::xml_node merged = state->doc.document_element();
  const pugi::xml_attribute version = merged.attribute("version");
  const Origin origin = version ? state->OriginOf(version, merged) : state->OriginOf(merged);
  if (!version) {
    throw ConfigError(state->FileName(origin), origin.line,
                      fmt::format("<{}> needs version=\"{}\"", kRootName, kVersion));
  }
  if (version.value() != kVersion) {
    throw ConfigError(
        state->FileName(origin), origin.line,
        fmt::format("unsupported config version \"{}\" (this btfcut reads version \"{}\")", version.value(), kVersion));
  }
  state->usedElements.insert(merged.internal_object());
  state->usedAttributes.insert(version.internal_object());
  state->queriedAttributes[merged.internal_object()].emplace("version");
  return state;
}

}  // namespace

Document Document::Load(const std::string& path, const Markers& markers) {
  Document document;
  document.state_ = Build(*SourceFile::Read(path), markers);
  return document;
}

Document Document::Parse(std::string_view xml, const std::string& fileName, const Markers& markers) {
  Document document;
  document.state_ = Build(*SourceFile::FromText(xml, fileName), markers);
  return document;
}

Node Document::Root() const {
  BTF_CHECK(state_ != nullptr);
  return Node(state_, state_->doc.document_element().internal_object());
}

Node Document::Tool(std::string_view name) const { return Root().RequiredChild(name); }

std::string Document::EffectiveXml() const {
  BTF_CHECK(state_ != nullptr);
  // Origins and usage live in side tables, so the tree prints as it is: nothing to strip.
  std::ostringstream out;
  state_->doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
  return out.str();
}

const std::string& Document::Path() const {
  BTF_CHECK(state_ != nullptr);
  return state_->path;
}

}  // namespace btf::config
