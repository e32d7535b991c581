// The one format of the version line every tool prints (library/btfcut/version.h).
#include "btfcut/version.h"

namespace btf {

std::string VersionLine(std::string_view tool) {
  return std::string(tool) + " " + std::string(Version()) + " (git " + std::string(GitRevision()) + ")";
}

}  // namespace btf
