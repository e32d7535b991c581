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

void SharedTexelReader::Visit(TexelRange range,
                              const std::function<void(std::uint64_t, std::span<const float>)>& visit) {
  const std::uint64_t perTexel = Header().ValuesPerTexel();
  const std::uint64_t perBlock = std::max<std::uint64_t>(1, reader_.Container().Layout().texelsPerBlock);
  std::vector<float> values;
  for (std::uint64_t t = range.first; t < range.last;) {
    const std::uint64_t end = std::min(range.last, (t / perBlock + 1) * perBlock);
    values.resize((end - t) * perTexel);
    {
      std::lock_guard lock(mutex_);
      reader_.ReadLinear(t, end - t, values);
    }
    for (std::uint64_t i = t; i < end; ++i) {
      visit(i, std::span<const float>(values).subspan((i - t) * perTexel, perTexel));
    }
    t = end;
  }
}

}  // namespace btf::compress
