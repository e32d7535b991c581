// The stateBTF's node and shard records; every count is checked against the bytes left before
// anything is allocated.
#include "btfcut/formats/state_btf_fields.h"

#include "btfcut/errors.h"

namespace btf::format {
namespace {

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

void PutStateNodes(io::ByteWriter& out, const std::vector<StateBtfNode>& nodes) {
  for (const StateBtfNode& n : nodes) {
    out.Put<std::uint32_t>(n.columns);
    PutWords(out, n.words);
    PutWords(out, n.extra);
  }
}

std::vector<StateBtfNode> GetStateNodes(io::ByteReader& in, std::uint32_t count) {
  std::vector<StateBtfNode> nodes(count);
  for (StateBtfNode& n : nodes) {
    n.columns = in.Get<std::uint32_t>("node columns");
    n.words = GetWords(in, "node words");
    if (n.columns == 0 ? !n.words.empty() : n.words.size() % n.columns != 0) {
      throw DataError(in.File(), "node words", "not a whole number of rows");
    }
    n.extra = GetWords(in, "node extra");
  }
  return nodes;
}

void PutStateShard(io::ByteWriter& out, const StateBtfShard& shard) {
  out.Put<std::uint32_t>(shard.index);
  out.Put<std::uint32_t>(shard.count);
  out.PutString(shard.input);
  out.Put<std::uint64_t>(shard.seedRows.size());
  for (std::uint64_t rows : shard.seedRows) out.Put<std::uint64_t>(rows);
}

StateBtfShard GetStateShard(io::ByteReader& in) {
  StateBtfShard shard;
  shard.index = in.Get<std::uint32_t>("shard index");
  shard.count = in.Get<std::uint32_t>("shard count");
  if (shard.count != 0 && shard.index >= shard.count)
    throw DataError(in.File(), "shard index", "not below the shard count");
  shard.input = in.GetString("shard input", 1u << 16);
  const std::uint64_t seedNodes = in.Get<std::uint64_t>("shard seed rows");
  if (seedNodes > in.Remaining() / 8) throw DataError(in.File(), "shard seed rows", "runs past the end of the state");
  shard.seedRows.resize(seedNodes);
  for (std::uint64_t& rows : shard.seedRows) rows = in.Get<std::uint64_t>("shard seed rows");
  return shard;
}

}  // namespace btf::format
