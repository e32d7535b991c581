// The version of btfcut and the git revision its binaries were built from, for --version, the
// reports and bug reports. Both are compiled in at build time (cmake/BtfcutRevision.cmake).
#pragma once

#include <string>
#include <string_view>

namespace btf {

std::string_view Version();      // the project version, e.g. "0.1.0"
std::string_view GitRevision();  // "<12-digit commit>", "<commit>-dirty" (uncommitted changes), or "unknown"
// What `TOOL --version` prints: "TOOL 0.1.0 (git 19df044abcde)".
std::string VersionLine(std::string_view tool);

}  // namespace btf
