// Where the marker values come from when a tool starts: environment, build tree, install tree.
// The data folder search order lets the same binary run from the build tree and once installed.
#include "btfcut/config/config.h"

#include "btfcut/util/executable.h"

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

// <exe dir>/../share/btfcut: where `cmake --install` and the btfcut package put data/ relative to
// the tools (BTFCUT_DATA_DIR_FROM_BIN comes from the install layout, cmake/BtfcutInstallLayout.cmake).
std::string InstalledDataDir() {
  const fs::path bin = util::ExecutableDir();
  if (bin.empty()) return "";  // no /proc: only $BTFCUT_DATA_DIR or the source tree can say
  return (bin / BTFCUT_DATA_DIR_FROM_BIN).lexically_normal().string();
}

}  // namespace

Markers Markers::FromEnvironment(std::vector<std::string> args) {
  Markers markers;
  markers.args = std::move(args);

  markers.dataDir = EnvironmentOrEmpty("BTFCUT_DATA_DIR");
  if (markers.dataDir.empty()) {
    // An installed tool uses the data installed with it, even where the checkout it was built from
    // still exists (that one may have moved on); a tool in the build tree has no share/btfcut next
    // to it and uses the source tree's data/ (compiled in).
    std::error_code error;
    const std::string installed = InstalledDataDir();
    const std::string sourceData = BTFCUT_SOURCE_DATA_DIR;
    if (!installed.empty() && fs::is_directory(installed, error)) {
      markers.dataDir = installed;
    } else if (fs::is_directory(sourceData, error)) {
      markers.dataDir = sourceData;
    } else {
      // Neither exists: keep the installed location, so that a config using BTFCUT_DATA_DIR
      // fails naming the folder where the data was expected.
      markers.dataDir = installed.empty() ? std::string("share/btfcut") : installed;
    }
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
