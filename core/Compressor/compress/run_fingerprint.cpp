// RunFingerprint from the flattened <Compressor> element: a setting added to the reader later is in
// the fingerprint without anyone remembering it (the hand-kept list missed index, candidates,
// indexDimensions and indexChecks).
#include "compress/run_fingerprint.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/io/checksum.h"

#include <algorithm>
#include <fstream>
#include <map>

#include <fmt/format.h>

namespace btf::compress {
namespace {

// Values may hold any text; one line per setting needs newlines (and the escape) escaped.
std::string Escape(std::string_view value) {
  std::string out;
  for (char c : value) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

struct Identity {
  std::uint64_t bytes = 0;
  std::uint32_t crc = 0;
};

// The input by content: a copy or a move keeps the run resumable, a rewritten file does not.
Identity IdentityOf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) ThrowErrno(path, "cannot open");
  Identity id;
  std::vector<std::byte> chunk(1u << 20);
  while (file) {
    file.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(file.gcount());
    id.crc = io::Crc32(std::span(chunk.data(), got), id.crc);
    id.bytes += got;
  }
  if (file.bad()) ThrowErrno(path, "cannot read");
  return id;
}

// Key -> value, in the order of the lines (for naming the first difference).
std::vector<std::pair<std::string, std::string>> Lines(const std::string& fingerprint) {
  std::vector<std::pair<std::string, std::string>> lines;
  std::size_t start = 0;
  while (start < fingerprint.size()) {
    std::size_t end = fingerprint.find('\n', start);
    if (end == std::string::npos) end = fingerprint.size();
    const std::string line = fingerprint.substr(start, end - start);
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos)
      lines.emplace_back(line, "");
    else
      lines.emplace_back(line.substr(0, eq), line.substr(eq + 3));
    start = end + 1;
  }
  return lines;
}

}  // namespace

std::string SettingName(const std::string& key) {
  // Exclusions name settings, not instances; ids hold no brackets (they are XML names).
  std::string plain;
  int depth = 0;
  for (char c : key) {
    if (c == '[')
      ++depth;
    else if (c == ']')
      --depth;
    else if (depth == 0)
      plain += c;
  }
  return plain;
}

const std::vector<std::string_view>& ResumeFreeSettings() {
  static const std::vector<std::string_view> kFree = {"Compressor/StateBTF@target",
                                                      "Compressor/StateBTF@texels",
                                                      "Compressor/StateBTF@seconds",
                                                      "Compressor/OnionBTF/Source#text",
                                                      "Compressor/CodeBTF/Target#text",
                                                      "Compressor/Materials/Material@file",
                                                      "Compressor/ComparisonImages@directory",
                                                      "Compressor/WindowManager/Cache@size",
                                                      "Compressor/Memory@budget",
                                                      "Compressor/Memory@holdInput"};
  return kFree;
}

// The decisions of the search, versioned: bumped when one configuration gives other bytes than the
// build before (the config text cannot say so), so that a stateBTF of that build is refused.
// 1: the search until session 9; 2: the levels above an HDR input's LogLuv compare square roots.
constexpr int kSearchVersion = 2;

std::string RunFingerprint(const CompressorConfig& config, const std::string& backend) {
  if (!config.where) throw InternalError("RunFingerprint of a CompressorConfig not read from a <Compressor> element");
  std::string f;
  const auto& free = ResumeFreeSettings();
  for (const config::Setting& s : config.where.Flatten()) {
    if (std::find(free.begin(), free.end(), SettingName(s.key)) != free.end()) continue;
    f += fmt::format("{} = {}\n", s.key, Escape(s.value));
  }
  for (std::size_t i = 0; i < config.materials.size(); ++i) {
    const Identity id = IdentityOf(config.materials[i].path);
    f += fmt::format("input[{}] bytes = {}\ninput[{}] crc32 = {:08x}\n", i, id.bytes, i, id.crc);
  }
  f += fmt::format("backend = {}\nformat codeBTF = {}\nformat stateBTF = {}\nsearch = {}\n", backend,
                   format::kCodeBtfVersion, format::kStateBtfVersion, kSearchVersion);
  return f;
}

std::string FingerprintDifference(const std::string& snapshot, const std::string& now) {
  if (snapshot == now) return {};
  const auto a = Lines(snapshot), b = Lines(now);
  const std::map<std::string, std::string> inA(a.begin(), a.end()), inB(b.begin(), b.end());
  const auto describe = [](const std::map<std::string, std::string>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? std::string("absent") : "'" + it->second + "'";
  };
  // The current run's order first: it is the config the user is looking at.
  for (const auto* lines : {&b, &a}) {
    for (const auto& [key, value] : *lines) {
      if (describe(inA, key) != describe(inB, key)) {
        return fmt::format("{}: {} in the snapshot, {} now", key, describe(inA, key), describe(inB, key));
      }
    }
  }
  // Same settings, another order (stages swapped): the first position where the keys differ.
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].first != b[i].first)
      return fmt::format("order: '{}' in the snapshot where '{}' comes now", a[i].first, b[i].first);
  }
  return "the settings differ";
}

}  // namespace btf::compress
