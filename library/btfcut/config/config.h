// XML configuration of every btfcut tool: includes, markers, XPath, strict typed access.
// Parsed in one place; every error is a ConfigError "file:line: message"; unread input is an error.
#pragma once

#include "btfcut/errors.h"

#include <compare>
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
// A marker ends at the first character that cannot continue its name, so "BTFCUT_ARG10" is argument
// 10 and "BTFCUT_ARG1_onion.onionBTF" is argument 1 followed by "_onion.onionBTF"; the replacement
// text is not scanned again. Markers work in attribute values, text and `src` include paths.
struct Markers {
  std::string dataDir;
  std::string tempDir;
  std::string workingDir;
  std::vector<std::string> args;

  // dataDir: $BTFCUT_DATA_DIR, else <exe>/../share/btfcut when it exists (an installed tool), else
  // the source tree's data/ (compiled in; a tool in the build tree).
  // tempDir: $BTFCUT_TEMP_DIR, else $TMPDIR/btfcut, else /tmp/btfcut. workingDir: current directory.
  static Markers FromEnvironment(std::vector<std::string> args);
};

// Parsed from "512MiB", "2GiB", "64KiB", "1000000" (plain bytes), "1.5GB". Suffixes B, kB/KB, MB,
// GB, TB are powers of 1000, KiB, MiB, GiB, TiB powers of 1024; a value that is not a whole number
// of bytes ("0.3KiB") or above 2^64-1 is an error, never rounded.
struct ByteSize {
  std::uint64_t bytes = 0;
  auto operator<=>(const ByteSize&) const = default;
};

// The parser behind Node::Get<T>, for a value that a caller takes apart itself (the number of
// "1.25%"): stores the value of `text` in `out` and returns an empty string, or returns what was
// wrong ("expected a number, got 'x'") for the caller to locate with Node::Fail. Same types as Get.
template <typename T>
std::string ParseValue(std::string_view text, T& out);

class Document;
struct DocumentState;

// One attribute or text of a merged tree (Node::Flatten). The key is a path from the flattened
// element, each step named by its `id` or `name` attribute when it has one, else by its position
// among same-named siblings when there are several: "Compressor/Pipeline/CompareUnit[id=ssim]@index",
// "Compressor/Stages/Stage[name=strict]/Node[id=M]@threshold", "Compressor/CodeBTF/Target#text".
struct Setting {
  std::string key;
  std::string value;
  std::string where;  // file:line it was written at
};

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
  std::string Where() const;  // "file:line"

  // Children. Child() returns an invalid Node when absent; RequiredChild() throws. Both throw when
  // the element occurs more than once (use Children() for repeated elements).
  Node Child(std::string_view name) const;
  Node RequiredChild(std::string_view name) const;
  std::vector<Node> Children(std::string_view name) const;
  std::vector<Node> Children() const;  // all element children, in document order

  // Attributes. Supported T: bool ("true"/"false"/"1"/"0"), int, std::int64_t, unsigned,
  // std::uint64_t, float, double, std::string, ByteSize. Numbers parse in the C locale; trailing
  // garbage, overflow and NaN are errors. Surrounding white space is ignored except for strings.
  // Has() and the optional forms also count as reading the attribute (its name becomes "known").
  bool Has(std::string_view attribute) const;
  template <typename T>
  T Get(std::string_view attribute) const;  // required
  template <typename T>
  T Get(std::string_view attribute, T fallback) const;  // optional
  template <typename T>
  std::optional<T> Find(std::string_view attribute) const;
  // Range-checked: lo <= value <= hi, else a ConfigError that states the range. T: the numeric
  // types above and ByteSize. A fallback is returned as given.
  template <typename T>
  T GetInRange(std::string_view attribute, T lo, T hi) const;
  template <typename T>
  T GetInRange(std::string_view attribute, T lo, T hi, T fallback) const;
  // One of a fixed set of names, e.g. GetEnum("order", {{"sequential", kSeq}, {"halton", kHalton}}).
  template <typename E>
  E GetEnum(std::string_view attribute, const std::vector<std::pair<std::string, E>>& choices) const;
  template <typename E>
  E GetEnum(std::string_view attribute, const std::vector<std::pair<std::string, E>>& choices, E fallback) const;

  // Trimmed text content (markers substituted). Text() throws when empty.
  std::string Text() const;
  template <typename T>
  T TextAs() const;

  // Lists, the one list syntax of every config: items separated by a comma, by white space, or by
  // a comma with white space around it ("0.8 0.5 0.3", "0,5,17", "0, 5, 17"). Each item parses as
  // Get<T> parses a single value, so lists too ignore the process locale. A blank attribute is an
  // empty list (callers that need items say so); an empty item (",,", a leading or trailing comma)
  // is an error, and so is a bad item, named with its position: "file:line: attribute 'drop' of
  // <Directions>: item 2 of '0 x': expected an integer, got 'x'". T: int, unsigned, std::uint64_t,
  // float, double, std::string (names; a name cannot contain a comma). TextAsList() reads the text,
  // which like Text() must not be empty.
  template <typename T>
  std::vector<T> GetList(std::string_view attribute) const;
  template <typename T>
  std::vector<T> TextAsList() const;

  // XPath 1.0 queries relative to this element; results and their ancestors are marked used. An
  // attribute or text result is marked used and yields its element. Attributes that appear only in
  // predicates ("Stage[@name='x']") are not marked. A malformed query is a ConfigError here.
  std::vector<Node> Select(std::string_view xpath) const;
  Node SelectOne(std::string_view xpath) const;  // invalid Node when nothing matches

  // Every attribute and text of this element and all below it, in document order, as one Setting
  // each (derived fingerprints, e.g. the Compressor's resume check). Marks nothing used, so that
  // CheckAllUsed() still sees typos.
  std::vector<Setting> Flatten() const;

  // Throws a ConfigError located at this element.
  [[noreturn]] void Fail(const std::string& message) const;
  // Throws for the first element or attribute below (and including) this node that no accessor
  // read: "file:line: unknown attribute 'gama' of <Input> (known here: gamma, type)".
  void CheckAllUsed() const;

 private:
  friend class Document;
  Node(std::shared_ptr<DocumentState> state, const void* handle) : state_(std::move(state)), handle_(handle) {}
  std::string RawAttribute(std::string_view attribute) const;  // marks used; throws when absent
  // Throws a ConfigError located at the attribute: "attribute 'a' of <E>: message".
  [[noreturn]] void FailAttribute(std::string_view attribute, const std::string& message) const;
  [[noreturn]] void FailEnum(std::string_view attribute, const std::string& value,
                             const std::vector<std::string>& names) const;
  std::shared_ptr<DocumentState> state_;
  const void* handle_ = nullptr;  // pugi::xml_node_struct*
};

// A configuration file with its includes resolved and its markers substituted.
// Includes: an element with a `src` attribute takes the attributes and children of the root
// element of that file (path relative to the including file); the root must have the same name.
// Include cycles and missing files are errors naming the including file:line.
// Merging: an attribute written on the including element wins over the same attribute of the
// included root (so <Window src="w.xml" size="5"/> overrides one value of a shared file); the
// included children come first, then the including element's own children. `src` is consumed by
// the include (it is absent from the merged tree, XPath and EffectiveXml). The merged element
// itself is located at the including element; every attribute, child and deeper element keeps the
// file and line it was written at. Text is trimmed of surrounding white space.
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

template <typename E>
E Node::GetEnum(std::string_view attribute, const std::vector<std::pair<std::string, E>>& choices) const {
  const std::string value = RawAttribute(attribute);
  std::vector<std::string> names;
  for (const auto& [name, choice] : choices) {
    if (name == value) return choice;
    names.push_back(name);
  }
  FailEnum(attribute, value, names);
}

template <typename E>
E Node::GetEnum(std::string_view attribute, const std::vector<std::pair<std::string, E>>& choices, E fallback) const {
  return Has(attribute) ? GetEnum(attribute, choices) : fallback;
}

}  // namespace btf::config
