// The parts of a stateBTF that every version lays out alike (the node records and the shard
// record), shared by the reader of today's layout (state_btf.cpp) and of the old one.
#pragma once

#include "btfcut/formats/state_btf.h"
#include "btfcut/io/byte_codec.h"

#include <cstdint>
#include <vector>

namespace btf::format {

inline constexpr std::uint32_t kMaxStateNodes = 4096;

void PutStateNodes(io::ByteWriter& out, const std::vector<StateBtfNode>& nodes);
// `count` node records; DataError when a count runs past the bytes left or rows are not whole.
std::vector<StateBtfNode> GetStateNodes(io::ByteReader& in, std::uint32_t count);
void PutStateShard(io::ByteWriter& out, const StateBtfShard& shard);
StateBtfShard GetStateShard(io::ByteReader& in);

// Versions 1..3, whose preamble was magic, version, payload CRC and a u64 payload size (no
// header of its own); version 1 is refused (its fingerprint cannot be trusted).
StateBtf ReadLegacyStateBtf(const std::string& path);

}  // namespace btf::format
