// The magic of each btfcut format, apart from the texel container so that a decoder that reads
// only codeBTF files does not carry the tempBTF/onionBTF reader and writer with it.
#include "btfcut/formats/texel_file.h"

#include "btfcut/errors.h"

#include <cstdio>
#include <cstring>

namespace btf::format {
namespace {}  // namespace

const char* Magic(Kind kind) {
  switch (kind) {
    case Kind::kTempBtf:
      return "BTFCUTTB";
    case Kind::kOnionBtf:
      return "BTFCUTOB";
    case Kind::kCodeBtf:
      return "BTFCUTCB";
    case Kind::kStateBtf:
      return "BTFCUTSB";
    case Kind::kPcaBtf:
      return "BTFCUTPB";
  }
  return "????????";
}

const char* KindName(Kind kind) {
  switch (kind) {
    case Kind::kTempBtf:
      return "tempBTF";
    case Kind::kOnionBtf:
      return "onionBTF";
    case Kind::kCodeBtf:
      return "codeBTF";
    case Kind::kStateBtf:
      return "stateBTF";
    case Kind::kPcaBtf:
      return "pcaBTF";
  }
  return "?";
}

Kind DetectKind(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) ThrowErrno(path, "cannot open");
  char magic[8] = {};
  const std::size_t got = std::fread(magic, 1, 8, file);
  std::fclose(file);
  if (got == 8) {
    for (Kind kind : kAllKinds) {
      if (std::memcmp(magic, Magic(kind), 8) == 0) return kind;
    }
  }
  throw DataError(path, "magic", "not a btfcut file (expected tempBTF, onionBTF, codeBTF, stateBTF or pcaBTF)");
}

std::uint32_t FileVersion(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) ThrowErrno(path, "cannot open");
  unsigned char bytes[12] = {};
  const std::size_t got = std::fread(bytes, 1, sizeof(bytes), file);
  std::fclose(file);
  if (got != sizeof(bytes)) throw DataError(path, "version", "the file ends before its version");
  std::uint32_t version = 0;
  std::memcpy(&version, bytes + 8, sizeof(version));
  return version;
}

}  // namespace btf::format
