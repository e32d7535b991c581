// stateBTF reading and writing: the checked preamble and header of the other formats (the run's
// position, fingerprint and shard record, the node section's size and CRC), then the node records.
#include "btfcut/formats/state_btf.h"

#include "btfcut/errors.h"
#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/state_btf_fields.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"

#include <filesystem>

namespace btf::format {
namespace {

constexpr std::uint64_t kMaxNodeBytes = 1ull << 36;  // 64 GiB: far above any codebook set
constexpr std::uint32_t kFirstCheckedVersion = 4;

}  // namespace

void WriteStateBtf(const std::string& path, const StateBtf& state) {
  io::ByteWriter nodes;
  PutStateNodes(nodes, state.nodes);
  io::ByteWriter header;
  header.PutString(state.fingerprint);
  header.Put<std::uint32_t>(state.stage);
  header.Put<std::uint64_t>(state.stageTexels);
  header.Put<std::uint64_t>(state.texelsDone);
  PutStateShard(header, state.shard);
  header.Put<std::uint32_t>(static_cast<std::uint32_t>(state.nodes.size()));
  header.Put<std::uint64_t>(nodes.Bytes().size());
  header.Put<std::uint32_t>(io::Crc32(nodes.Bytes()));
  io::AtomicFile file(path);
  WriteCheckedHeader(file, Magic(Kind::kStateBtf), kStateBtfVersion, header.Bytes());
  file.Write(nodes.Bytes());
  file.Commit();
}

StateBtf ReadStateBtf(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path, "is a folder, expected a file");
  // Versions before 4 have a preamble of their own; a file too short to tell goes on to
  // CheckedFile, which names what is missing.
  if (std::filesystem::file_size(path) >= kPreambleBytes && FileVersion(path) < kFirstCheckedVersion) {
    return ReadLegacyStateBtf(path);
  }
  CheckedFile file(path, Magic(Kind::kStateBtf), "stateBTF", 2, kStateBtfVersion);
  io::ByteReader in(file.Header(), path);
  StateBtf state;
  state.fingerprint = in.GetString("fingerprint", 1u << 20);
  state.stage = in.Get<std::uint32_t>("stage");
  state.stageTexels = in.Get<std::uint64_t>("stage texels");
  state.texelsDone = in.Get<std::uint64_t>("texels done");
  state.shard = GetStateShard(in);
  const std::uint32_t nodeCount = in.GetU32InRange("node count", 1, kMaxStateNodes);
  const std::uint64_t nodeBytes = in.Get<std::uint64_t>("node bytes");
  const std::uint32_t nodeCrc = in.Get<std::uint32_t>("node checksum");
  in.ExpectEnd();
  const std::uint64_t expected = kPreambleBytes + file.Header().size() + nodeBytes;
  if (nodeBytes > kMaxNodeBytes || expected != file.FileSize()) {
    throw DataError(path, "node bytes",
                    fmt::format("file is {} bytes, its header implies {}{}", file.FileSize(), expected,
                                file.FileSize() < expected ? ": truncated" : ": trailing bytes"));
  }
  std::vector<std::byte> nodes(nodeBytes);
  file.Read(nodes, "the nodes");
  if (io::ChecksumMismatch(io::Crc32(nodes), nodeCrc))
    throw DataError(path, "node checksum", "mismatch: the state is corrupt");
  io::ByteReader nodeReader(nodes, path);
  state.nodes = GetStateNodes(nodeReader, nodeCount);
  nodeReader.ExpectEnd();
  return state;
}

}  // namespace btf::format
