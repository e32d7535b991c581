#include "compress/texel_groups.h"

#include "btfcut/util/thread_pool.h"

#include <algorithm>
#include <vector>

namespace btf::compress {

TexelRange TexelGroup(std::uint64_t texels, std::size_t group) {
  return {texels * group / kTexelGroups, texels * (group + 1) / kTexelGroups};
}

void ForTexelGroups(const std::function<void(std::size_t, std::size_t)>& body) {
  util::ParallelFor(kTexelGroups, body);
}

HeldTexels::HeldTexels(std::uint64_t texels, std::uint64_t perTexel)
    : perTexel_(perTexel), values_(texels * perTexel), held_(texels, 0) {}

bool HeldTexels::Holds(std::uint64_t first, std::uint64_t last) const {
  return std::all_of(held_.begin() + static_cast<std::ptrdiff_t>(first),
                     held_.begin() + static_cast<std::ptrdiff_t>(last), [](std::uint8_t h) { return h != 0; });
}

std::span<const float> HeldTexels::Texels(std::uint64_t first, std::uint64_t last) const {
  return std::span<const float>(values_).subspan(first * perTexel_, (last - first) * perTexel_);
}

void HeldTexels::Keep(std::uint64_t first, std::span<const float> values) {
  std::copy(values.begin(), values.end(), values_.begin() + static_cast<std::ptrdiff_t>(first * perTexel_));
  std::fill_n(held_.begin() + static_cast<std::ptrdiff_t>(first), values.size() / perTexel_, std::uint8_t{1});
}

void SharedTexelReader::Visit(TexelRange range,
                              const std::function<void(std::uint64_t, std::span<const float>)>& visit) {
  format::TexelFileReader& file = reader_.Container();
  const std::uint64_t perTexel = Header().ValuesPerTexel(), texelBytes = file.Layout().texelBytes;
  const std::uint64_t perBlock = std::max<std::uint64_t>(1, file.Layout().texelsPerBlock);
  std::vector<std::byte> raw;
  std::vector<float> values;
  for (std::uint64_t t = range.first; t < range.last;) {
    const std::uint64_t block = t / perBlock;
    const std::uint64_t end = std::min(range.last, (block + 1) * perBlock);
    if (held_ && held_->Holds(t, end)) {
      const std::span<const float> kept = held_->Texels(t, end);
      for (std::uint64_t i = t; i < end; ++i) visit(i, kept.subspan((i - t) * perTexel, perTexel));
      t = end;
      continue;
    }
    {
      std::lock_guard lock(mutex_);  // the file position only: the checksum and decoding run outside
      file.ReadBlockUnverified(block, raw);
    }
    file.VerifyBlock(block, raw);
    values.resize((end - t) * perTexel);
    reader_.DecodeLinear(
        std::span<const std::byte>(raw).subspan((t - block * perBlock) * texelBytes, (end - t) * texelBytes), t,
        values);
    if (held_) held_->Keep(t, values);
    for (std::uint64_t i = t; i < end; ++i) {
      visit(i, std::span<const float>(values).subspan((i - t) * perTexel, perTexel));
    }
    t = end;
  }
}

}  // namespace btf::compress
