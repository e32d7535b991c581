// Reading stateBTF versions 2 and 3, written before the stateBTF took the checked preamble of
// the other formats: a snapshot of such a build must still resume after an upgrade.
#include "btfcut/formats/state_btf_fields.h"

#include "btfcut/errors.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/io/checksum.h"

#include <cstring>
#include <filesystem>
#include <fstream>

namespace btf::format {
namespace {

constexpr std::uint64_t kMaxPayloadBytes = 1ull << 36;  // 64 GiB: far above any codebook set

}  // namespace

StateBtf ReadLegacyStateBtf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) ThrowErrno(path, "cannot open");
  const std::uint64_t fileSize = std::filesystem::file_size(path);
  if (fileSize < kPreambleBytes) throw DataError(path, "preamble", "shorter than the 24-byte preamble");
  std::byte preamble[kPreambleBytes];
  file.read(reinterpret_cast<char*>(preamble), kPreambleBytes);
  if (std::memcmp(preamble, Magic(Kind::kStateBtf), 8) != 0)
    throw DataError(path, "magic", "not a stateBTF file (bad magic)");
  std::uint32_t words[2];
  std::uint64_t size = 0;
  std::memcpy(words, preamble + 8, sizeof(words));
  std::memcpy(&size, preamble + 16, sizeof(size));
  if (words[0] == 1) {
    throw DataError(path, "version",
                    "stateBTF version 1 (an older build, whose run fingerprint left out settings that change the "
                    "output) cannot be resumed safely: start the run again");
  }
  if (words[0] != 2 && words[0] != 3) {
    throw DataError(
        path, "version",
        fmt::format("stateBTF version {} is not supported (this build reads 2..{})", words[0], kStateBtfVersion));
  }
  if (size > kMaxPayloadBytes || size != fileSize - kPreambleBytes) {
    throw DataError(path, "payload size",
                    fmt::format("{} bytes claimed, {} in the file", size, fileSize - kPreambleBytes));
  }
  std::vector<std::byte> payload(size);
  file.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(size));
  if (!file) ThrowErrno(path, "cannot read");
  if (io::ChecksumMismatch(io::Crc32(payload), words[1]))
    throw DataError(path, "checksum", "mismatch: the state is corrupt");
  io::ByteReader in(payload, path);
  StateBtf state;
  state.fingerprint = in.GetString("fingerprint", 1u << 20);
  state.stage = in.Get<std::uint32_t>("stage");
  state.stageTexels = in.Get<std::uint64_t>("stage texels");
  state.texelsDone = in.Get<std::uint64_t>("texels done");
  state.nodes = GetStateNodes(in, in.GetU32InRange("node count", 1, kMaxStateNodes));
  if (words[0] >= 3) state.shard = GetStateShard(in);
  in.ExpectEnd();
  return state;
}

}  // namespace btf::format
