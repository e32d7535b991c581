// Embedded / on-disk OpenCL sources and the include inliner with #line bookkeeping.
// Inlining ourselves makes embedded sources self-contained and behaves the same on every driver.
#include "btfcut/opencl/source_loader.h"

#include <fmt/ranges.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "btfcut/errors.h"
#include "btfcut/util/embedded_files.h"

namespace btf::opencl {
namespace {

const char* SourceDir() {
  const char* dir = std::getenv(kSourceDirVariable);
  return dir != nullptr && *dir != '\0' ? dir : nullptr;
}

std::optional<std::string> ReadFromDisk(const std::string& dir, const std::string& name) {
  std::ifstream in(std::filesystem::path(dir) / name, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::optional<std::string> ReadEmbedded(const std::string& name) {
  for (const embedded::File& file : embedded::OpenclSources()) {
    if (file.path == name) return std::string(file.bytes);
  }
  return std::nullopt;
}

std::optional<std::string> ReadAny(const std::string& name) {
  if (const char* dir = SourceDir()) return ReadFromDisk(dir, name);
  return ReadEmbedded(name);
}

// "a/./b/../c.h" -> "a/c.h"; empty when the path is absolute or leaves the source root.
std::string Normalized(const std::string& path) {
  const std::filesystem::path normal = std::filesystem::path(path).lexically_normal();
  if (normal.empty() || normal.is_absolute() || *normal.begin() == "..") return {};
  return normal.generic_string();
}

// #line wants a string literal; our paths have no quotes or backslashes, but keep it well-formed.
std::string LineDirective(std::size_t line, const std::string& file) {
  std::string quoted;
  for (char c : file) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return "#line " + std::to_string(line) + " \"" + quoted + "\"\n";
}

class Inliner {
 public:
  explicit Inliner(const SourceReader& read) : read_(read) {}

  void Append(const std::string& name, const std::string& text) {
    included_.insert(name);
    out_ += LineDirective(1, name);
    static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]*)[>"].*$)");
    std::istringstream lines(text);
    std::string line;
    std::size_t number = 0;
    while (std::getline(lines, line)) {
      ++number;
      std::smatch match;
      if (!std::regex_match(line, match, kInclude)) {
        out_ += line;
        out_ += '\n';
        continue;
      }
      if (match[1] == "<") {
        // Left to the compiler: shared headers include <cmath> in their C++-only branch, which the
        // OpenCL preprocessor skips. A live <...> include in OpenCL C fails there with its own
        // message.
        out_ += line;
        out_ += '\n';
        continue;
      }
      const std::string where = name + ":" + std::to_string(number);
      const auto [childName, childText] = Find(name, match[2].str(), where);
      if (included_.contains(childName)) {
        out_ += "// " + line + " (already inlined above)\n";  // same line count: no #line needed
        continue;
      }
      Append(childName, childText);
      out_ += LineDirective(number + 1, name);
    }
  }

  std::string Take() { return std::move(out_); }

 private:
  std::pair<std::string, std::string> Find(const std::string& from, const std::string& path, const std::string& where) {
    const std::string parent = std::filesystem::path(from).parent_path().generic_string();
    std::vector<std::string> tried;
    for (const std::string& candidate : {parent.empty() ? path : parent + "/" + path, path}) {
      const std::string normal = Normalized(candidate);
      if (normal.empty()) continue;  // "../x.h" is fine relative to a folder, not relative to the root
      if (auto text = read_(normal)) return {normal, std::move(*text)};
      tried.push_back(normal);
    }
    if (tried.empty()) {
      throw DataError(where, "", "include path '" + path + "' leaves the OpenCL source folder");
    }
    throw IoError(where, fmt::format("included OpenCL source '{}' not found (looked for '{}'{})", path,
                                     fmt::join(tried, "', '"), SourceOrigin()));
  }

  static std::string SourceOrigin() {
    if (const char* dir = SourceDir()) return fmt::format(" in ${}={}", kSourceDirVariable, dir);
    return " among the embedded sources";
  }

  const SourceReader& read_;
  std::set<std::string> included_;
  std::string out_;
};

}  // namespace

std::string ReadSource(std::string_view name) {
  const std::string normal = Normalized(std::string(name));
  std::optional<std::string> text = normal.empty() ? std::nullopt : ReadAny(normal);
  if (!text) {
    if (const char* dir = SourceDir()) {
      throw IoError((std::filesystem::path(dir) / name).string(),
                    fmt::format("OpenCL source not found (${} is set)", kSourceDirVariable));
    }
    throw IoError(std::string(name), fmt::format("not an embedded OpenCL source (data/OpenCL/{}); "
                                                 "rebuild after adding it, or set ${}",
                                                 name, kSourceDirVariable));
  }
  return std::move(*text);
}

std::string LoadSource(std::string_view name) {
  const std::string root = ReadSource(name);  // the clearer error for a missing top-level file
  const std::string normal = Normalized(std::string(name));
  const SourceReader read = [&](const std::string& path) -> std::optional<std::string> {
    return path == normal ? std::optional<std::string>(root) : ReadAny(path);
  };
  return ResolveIncludes(normal, read);
}

std::string ResolveIncludes(std::string_view name, const SourceReader& read) {
  const std::string normal = Normalized(std::string(name));
  std::optional<std::string> text = normal.empty() ? std::nullopt : read(normal);
  if (!text) throw IoError(std::string(name), "OpenCL source not found");
  Inliner inliner(read);
  inliner.Append(normal, *text);
  return inliner.Take();
}

}  // namespace btf::opencl
