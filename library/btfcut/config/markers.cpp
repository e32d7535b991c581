// Where the marker values come from when a tool starts: environment, build tree, install tree.
// The data folder search order lets the same binary run from the build tree and once installed.
#include "btfcut/config/config.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace btf::config {
namespace {

namespace fs = std::filesystem;

std::string EnvironmentOrEmpty(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : std::string();
}

std::string InstalledDataDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return "share/btfcut";  // relative to the working directory: the best we can say
  return (exe.parent_path().parent_path() / "share" / "btfcut").lexically_normal().string();
}

}  // namespace

Markers Markers::FromEnvironment(std::vector<std::string> args) {
  Markers markers;
  markers.args = std::move(args);

  markers.dataDir = EnvironmentOrEmpty("BTFCUT_DATA_DIR");
  if (markers.dataDir.empty()) {
    // The compiled-in source tree only counts while it still exists (an installed binary may
    // outlive the checkout it was built from).
    std::error_code error;
    const std::string sourceData = BTFCUT_SOURCE_DATA_DIR;
    markers.dataDir = fs::is_directory(sourceData, error) ? sourceData : InstalledDataDir();
  }

  markers.tempDir = EnvironmentOrEmpty("BTFCUT_TEMP_DIR");
  if (markers.tempDir.empty()) {
    const std::string systemTemp = EnvironmentOrEmpty("TMPDIR");
    markers.tempDir = (fs::path(systemTemp.empty() ? "/tmp" : systemTemp) / "btfcut").string();
  }

  std::error_code error;
  const fs::path current = fs::current_path(error);
  markers.workingDir = error ? std::string(".") : current.string();
  return markers;
}

}  // namespace btf::config
