// XML configuration of every btfcut tool: includes, markers, XPath, strict typed access.
// Parsed in one place; every error is a ConfigError "file:line: message"; unread input is an error.
#pragma once

#include "btfcut/errors.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace btf::config {

// Values of the predefined markers. A marker is a bare token in any attribute value or text:
//   BTFCUT_DATA_DIR     the data/ folder (configs, OpenCL sources, materials)
//   BTFCUT_TEMP_DIR     scratch and default output folder
//   BTFCUT_WORKING_DIR  the directory the tool was started in
//   BTFCUT_CONFIG_DIR   the directory of the top-level config file
//   BTFCUT_ARG1 ... BTFCUT_ARGn   the tool's positional arguments after CONFIG.xml
// An unknown BTFCUT_* token or an argument that was not given is a ConfigError.
struct Markers {
  std::string dataDir;
  std::string tempDir;
  std::string workingDir;
  std::vector<std::string> args;

  // dataDir: $BTFCUT_DATA_DIR, else the source tree's data/ (compiled in), else <exe>/../share/btfcut.
  // tempDir: $BTFCUT_TEMP_DIR, else $TMPDIR/btfcut, else /tmp/btfcut. workingDir: current directory.
  static Markers FromEnvironment(std::vector<std::string> args);
};

struct ByteSize {
  std::uint64_t bytes = 0;
};  // parsed from "512MiB", "2GiB", "64KiB", "1000000" (plain bytes), "1.5GB"

class Document;
struct DocumentState;

// A handle to one element of a loaded Document. Cheap to copy. Every accessor that reads an
// attribute or a child marks it as used, so that CheckAllUsed() can reject what nobody read
// (typos in configs). Missing required values and bad values throw ConfigError naming file:line.
class Node {
 public:
  Node() = default;
  bool Valid() const { return handle_ != nullptr; }
  explicit operator bool() const { return Valid(); }

  std::string Name() const;
  const std::string& File() const;  // the file this element came from (includes keep their origin)
  int Line() const;
  std::string Where() const;        // "file:line"

  // Children. Child() returns an invalid Node when absent; RequiredChild() throws.
  Node Child(std::string_view name) const;
  Node RequiredChild(std::string_view name) const;
  std::vector<Node> Children(std::string_view name) const;
  std::vector<Node> Children() const;  // all element children, in document order

  // Attributes. Supported T: bool ("true"/"false"/"1"/"0"), int, std::int64_t, unsigned,
  // std::uint64_t, float, double, std::string, ByteSize. Numbers parse in the C locale; trailing
  // garbage, overflow and NaN are errors.
  bool Has(std::string_view attribute) const;
  template <typename T> T Get(std::string_view attribute) const;              // required
  template <typename T> T Get(std::string_view attribute, T fallback) const;  // optional
  template <typename T> std::optional<T> Find(std::string_view attribute) const;
  // Range-checked: lo <= value <= hi, else a ConfigError that states the range.
  template <typename T> T GetInRange(std::string_view attribute, T lo, T hi) const;
  template <typename T> T GetInRange(std::string_view attribute, T lo, T hi, T fallback) const;
  // One of a fixed set of names, e.g. GetEnum("order", {{"sequential", kSeq}, {"halton", kHalton}}).
  template <typename E>
  E GetEnum(std::string_view attribute, const std::vector<std::pair<std::string, E>>& choices) const;
  template <typename E>
  E GetEnum(std::string_view attribute, const std::vector<std::pair<std::string, E>>& choices,
            E fallback) const;

  // Trimmed text content (markers substituted). Text() throws when empty.
  std::string Text() const;
  template <typename T> T TextAs() const;

  // XPath 1.0 queries relative to this element; results are marked used.
  std::vector<Node> Select(std::string_view xpath) const;
  Node SelectOne(std::string_view xpath) const;  // invalid Node when nothing matches

  // Throws a ConfigError located at this element.
  [[noreturn]] void Fail(const std::string& message) const;
  // Throws for the first element or attribute below (and including) this node that no accessor
  // read: "file:line: unknown attribute 'gama' of <Input> (known here: gamma, type)".
  void CheckAllUsed() const;

 private:
  friend class Document;
  Node(std::shared_ptr<DocumentState> state, const void* handle) : state_(std::move(state)), handle_(handle) {}
  std::string RawAttribute(std::string_view attribute) const;  // marks used; throws when absent
  std::shared_ptr<DocumentState> state_;
  const void* handle_ = nullptr;  // pugi::xml_node_struct*
};

// A configuration file with its includes resolved and its markers substituted.
// Includes: an element with a `src` attribute takes the attributes and children of the root
// element of that file (path relative to the including file); the root must have the same name.
// Include cycles and missing files are errors naming the including file:line.
class Document {
 public:
  static Document Load(const std::string& path, const Markers& markers);
  // For tests and generated configs; `fileName` is used in error messages.
  static Document Parse(std::string_view xml, const std::string& fileName, const Markers& markers);

  // The <BTFCut version="1.0"> root element (checked on load).
  Node Root() const;
  // Root().RequiredChild(name), e.g. Tool("Preprocessor").
  Node Tool(std::string_view name) const;
  // The merged, substituted XML as text (for --print-config).
  std::string EffectiveXml() const;
  const std::string& Path() const;

 private:
  std::shared_ptr<DocumentState> state_;
};

}  // namespace btf::config
