// The whole-material passes after the search (refinement sums, the quality figures) split the
// texels into a fixed number of groups of consecutive texels, sum each group on its own and add
// the groups in order: what they compute does not depend on the thread count, only on kTexelGroups.
#pragma once

#include "btfcut/formats/onion_btf.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <vector>

namespace btf::compress {

// Up to this many threads share these passes. Each group of the refinement holds sums as large as
// the codebooks it refines (at 256 x 256 texels about 130 MB for the scales of P3), hence not more.
inline constexpr std::size_t kTexelGroups = 4;

// Texels [first, last) of group g of `texels`.
struct TexelRange {
  std::uint64_t first = 0, last = 0;
};
TexelRange TexelGroup(std::uint64_t texels, std::size_t group);

// body(firstGroup, lastGroup) over [0, kTexelGroups) on the process's threads (util::ParallelFor);
// a body sets up its scratch (decoders, walkers) once for its groups.
void ForTexelGroups(const std::function<void(std::size_t firstGroup, std::size_t lastGroup)>& body);

// The decoded input held in memory for the passes after the search (the five refinement steps and
// the two quality passes each read, verify, decode and check the whole file; when it is held, only
// the first does). The first pass fills it as it reads; later passes read it instead of the file.
// Each texel is written by the one group that owns it, so the groups need no lock.
class HeldTexels {
 public:
  HeldTexels(std::uint64_t texels, std::uint64_t perTexel);
  // Whether texels [first, last) are all held.
  bool Holds(std::uint64_t first, std::uint64_t last) const;
  std::span<const float> Texels(std::uint64_t first, std::uint64_t last) const;
  // Keeps texels first.. (values: whole texels).
  void Keep(std::uint64_t first, std::span<const float> values);

 private:
  std::uint64_t perTexel_;
  std::vector<float> values_;
  std::vector<std::uint8_t> held_;  // per texel
};

// An onionBTF reader the groups share. Visit reads a whole checksummed block (texel_file.h) per
// turn, one group at a time; its checksum, decoding and finite check run on the group's thread.
// With `held`, texels held there are not read again and texels read are kept there.
class SharedTexelReader {
 public:
  explicit SharedTexelReader(format::OnionBtfReader& reader, HeldTexels* held = nullptr)
      : reader_(reader), held_(held) {}
  const format::OnionBtfHeader& Header() const { return reader_.Header(); }
  // visit(texel, values) for every texel of `range` in order.
  void Visit(TexelRange range, const std::function<void(std::uint64_t texel, std::span<const float> values)>& visit);

 private:
  format::OnionBtfReader& reader_;
  HeldTexels* held_;
  std::mutex mutex_;
};

}  // namespace btf::compress
