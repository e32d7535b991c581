// Fuzz target: the XML config layer (includes, markers, merging, typed access, CheckAllUsed).
// Input: the top-level file, a NUL byte, then the file it may include as src="inc.xml" (a second
// NUL, then a third file, "more.xml"), all written next to each other.
#include "btfcut/config/config.h"
#include "btfcut/errors.h"
#include "fuzz_input.h"

#include <string_view>

namespace {

// Typed reads of the attribute names the corpus and our configs use; each may fail cleanly.
void ReadEverything(const btf::config::Node& node) {
  using btf::config::ByteSize;
  for (const char* name : {"id", "size", "threshold", "texels", "seed", "src", "value", "bits"}) {
    try {
      (void)node.Find<double>(name);
    } catch (const btf::ConfigError&) {
    }
    try {
      (void)node.Find<std::int64_t>(name);
    } catch (const btf::ConfigError&) {
    }
    try {
      (void)node.Find<unsigned>(name);
    } catch (const btf::ConfigError&) {
    }
    try {
      (void)node.Find<ByteSize>(name);
    } catch (const btf::ConfigError&) {
    }
    try {
      (void)node.Find<bool>(name);
    } catch (const btf::ConfigError&) {
    }
    try {
      (void)node.GetInRange<float>(name, -1.0f, 1.0f, 0.0f);
    } catch (const btf::ConfigError&) {
    }
  }
  try {
    (void)node.Text();
  } catch (const btf::ConfigError&) {
  }
  for (const btf::config::Node& child : node.Children()) ReadEverything(child);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t first = all.find('\0');
  const std::string_view top = all.substr(0, first);
  const std::string_view rest = first == std::string_view::npos ? std::string_view() : all.substr(first + 1);
  const std::size_t second = rest.find('\0');
  const std::string_view include = rest.substr(0, second);
  const std::string_view more = second == std::string_view::npos ? std::string_view() : rest.substr(second + 1);
  btf::fuzz::WriteInput("inc.xml", reinterpret_cast<const std::uint8_t*>(include.data()), include.size());
  btf::fuzz::WriteInput("more.xml", reinterpret_cast<const std::uint8_t*>(more.data()), more.size());
  const std::string path =
      btf::fuzz::WriteInput("top.xml", reinterpret_cast<const std::uint8_t*>(top.data()), top.size());
  try {
    btf::config::Markers markers;
    markers.dataDir = "/data";
    markers.tempDir = "/tmp";
    markers.workingDir = "/work";
    markers.args = {"first", "second.onionBTF", "third"};
    const btf::config::Document doc = btf::config::Document::Load(path, markers);
    BTF_FUZZ_ASSERT(!doc.EffectiveXml().empty());
    const btf::config::Node root = doc.Root();
    (void)root.Flatten();
    try {
      (void)root.Select("//*[@id]");
    } catch (const btf::ConfigError&) {
    }
    ReadEverything(root);
    root.CheckAllUsed();
  } catch (const btf::Error&) {
  }
  return 0;
}
