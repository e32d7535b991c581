// stateBTF reading and writing: the common 24-byte preamble (magic, version, payload size, CRC),
// then one payload; every count is checked against the bytes left before anything is allocated.
#include "btfcut/formats/state_btf.h"

#include "btfcut/errors.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"

#include <cstring>
#include <filesystem>
#include <fstream>

namespace btf::format {
namespace {

constexpr std::uint32_t kMaxNodes = 4096;
constexpr std::uint64_t kMaxPayloadBytes = 1ull << 36;  // 64 GiB: far above any codebook set

void PutWords(io::ByteWriter& out, const std::vector<std::uint32_t>& words) {
  out.Put<std::uint64_t>(words.size());
  for (std::uint32_t w : words) out.Put<std::uint32_t>(w);
}

std::vector<std::uint32_t> GetWords(io::ByteReader& in, const char* field) {
  const std::uint64_t count = in.Get<std::uint64_t>(field);
  if (count > in.Remaining() / 4) throw DataError(in.File(), field, "runs past the end of the state");
  std::vector<std::uint32_t> words(count);
  for (auto& w : words) w = in.Get<std::uint32_t>(field);
  return words;
}

}  // namespace

void WriteStateBtf(const std::string& path, const StateBtf& state) {
  io::ByteWriter out;
  out.PutString(state.fingerprint);
  out.Put<std::uint32_t>(state.stage);
  out.Put<std::uint64_t>(state.stageTexels);
  out.Put<std::uint64_t>(state.texelsDone);
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(state.nodes.size()));
  for (const StateBtfNode& n : state.nodes) {
    out.Put<std::uint32_t>(n.columns);
    PutWords(out, n.words);
    PutWords(out, n.extra);
  }
  out.Put<std::uint32_t>(state.shard.index);
  out.Put<std::uint32_t>(state.shard.count);
  out.PutString(state.shard.input);
  out.Put<std::uint64_t>(state.shard.seedRows.size());
  for (std::uint64_t rows : state.shard.seedRows) out.Put<std::uint64_t>(rows);
  const std::vector<std::byte>& payload = out.Bytes();
  io::AtomicFile file(path);
  std::byte preamble[kPreambleBytes] = {};
  std::memcpy(preamble, Magic(Kind::kStateBtf), 8);
  const std::uint32_t words[2] = {kStateBtfVersion, io::Crc32(payload)};
  const std::uint64_t size = payload.size();
  std::memcpy(preamble + 8, words, sizeof(words));
  std::memcpy(preamble + 16, &size, sizeof(size));
  file.Write(std::span<const std::byte>(preamble, kPreambleBytes));
  file.Write(payload);
  file.Commit();
}

StateBtf ReadStateBtf(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path, "is a folder, expected a file");
  std::ifstream file(path, std::ios::binary);
  if (!file) ThrowErrno(path, "cannot open");
  const std::uint64_t fileSize = std::filesystem::file_size(path);
  if (fileSize < kPreambleBytes) throw DataError(path, "preamble", "shorter than the 24-byte preamble");
  std::byte preamble[kPreambleBytes];
  file.read(reinterpret_cast<char*>(preamble), kPreambleBytes);
  if (std::memcmp(preamble, Magic(Kind::kStateBtf), 8) != 0) throw DataError(path, "magic", "not a stateBTF file (bad magic)");
  std::uint32_t words[2];
  std::uint64_t size = 0;
  std::memcpy(words, preamble + 8, sizeof(words));
  std::memcpy(&size, preamble + 16, sizeof(size));
  if (words[0] == 1) {
    throw DataError(path, "version",
                    "stateBTF version 1 (an older build, whose run fingerprint left out settings that change the "
                    "output) cannot be resumed safely: start the run again");
  }
  if (words[0] != 2 && words[0] != kStateBtfVersion) {
    throw DataError(path, "version", fmt::format("stateBTF version {} is not supported (this build reads 2 and {})", words[0], kStateBtfVersion));
  }
  if (size > kMaxPayloadBytes || size != fileSize - kPreambleBytes) {
    throw DataError(path, "payload size", fmt::format("{} bytes claimed, {} in the file", size, fileSize - kPreambleBytes));
  }
  std::vector<std::byte> payload(size);
  file.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(size));
  if (!file) ThrowErrno(path, "cannot read");
  if (io::ChecksumMismatch(io::Crc32(payload), words[1])) throw DataError(path, "checksum", "mismatch: the state is corrupt");
  io::ByteReader in(payload, path);
  StateBtf state;
  state.fingerprint = in.GetString("fingerprint", 1u << 20);
  state.stage = in.Get<std::uint32_t>("stage");
  state.stageTexels = in.Get<std::uint64_t>("stage texels");
  state.texelsDone = in.Get<std::uint64_t>("texels done");
  const std::uint32_t nodes = in.GetU32InRange("node count", 1, kMaxNodes);
  state.nodes.resize(nodes);
  for (StateBtfNode& n : state.nodes) {
    n.columns = in.Get<std::uint32_t>("node columns");
    n.words = GetWords(in, "node words");
    if (n.columns == 0 ? !n.words.empty() : n.words.size() % n.columns != 0) {
      throw DataError(path, "node words", "not a whole number of rows");
    }
    n.extra = GetWords(in, "node extra");
  }
  if (words[0] >= 3) {
    state.shard.index = in.Get<std::uint32_t>("shard index");
    state.shard.count = in.Get<std::uint32_t>("shard count");
    if (state.shard.count != 0 && state.shard.index >= state.shard.count) throw DataError(path, "shard index", "not below the shard count");
    state.shard.input = in.GetString("shard input", 1u << 16);
    const std::uint64_t seedNodes = in.Get<std::uint64_t>("shard seed rows");
    if (seedNodes > in.Remaining() / 8) throw DataError(path, "shard seed rows", "runs past the end of the state");
    state.shard.seedRows.resize(seedNodes);
    for (std::uint64_t& rows : state.shard.seedRows) rows = in.Get<std::uint64_t>("shard seed rows");
  }
  in.ExpectEnd();
  return state;
}

}  // namespace btf::format
