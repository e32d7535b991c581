// Code lengths of a canonical Huffman code from symbol counts: the encoder's half of huffman.cpp
// (decoders only need the stored lengths).
#include "btfcut/mlvq/huffman.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <queue>

namespace btf::mlvq {
namespace {

// Depth of every leaf of a Huffman tree over `weights` (all > 0, at least two).
std::vector<std::uint32_t> TreeDepths(const std::vector<std::uint64_t>& weights) {
  const std::size_t n = weights.size();
  std::vector<std::uint32_t> parent(2 * n - 1, 0);
  // (weight, node): the node number breaks ties, so the tree (and the file) is deterministic.
  using Item = std::pair<std::uint64_t, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::uint32_t i = 0; i < n; ++i) queue.emplace(weights[i], i);
  std::uint32_t next = static_cast<std::uint32_t>(n);
  while (queue.size() > 1) {
    const Item a = queue.top();
    queue.pop();
    const Item b = queue.top();
    queue.pop();
    parent[a.second] = parent[b.second] = next;
    queue.emplace(a.first + b.first, next++);
  }
  // Parents are numbered after their children, so one backward pass gives every depth.
  std::vector<std::uint32_t> depth(2 * n - 1, 0);
  for (std::size_t i = 2 * n - 1; i-- > 0;) {
    if (i != 2 * n - 2) depth[i] = depth[parent[i]] + 1;
  }
  depth.resize(n);
  return depth;
}

}  // namespace

std::vector<HuffmanCode> HuffmanLengths(const std::vector<std::pair<std::uint32_t, std::uint64_t>>& counts) {
  std::vector<std::pair<std::uint32_t, std::uint64_t>> used;
  for (const auto& c : counts) {
    if (c.second > 0) used.push_back(c);
  }
  std::sort(used.begin(), used.end());
  for (std::size_t i = 1; i < used.size(); ++i) {
    if (used[i].first == used[i - 1].first) throw InternalError("HuffmanLengths: a symbol is counted twice");
  }
  std::vector<HuffmanCode> table(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) table[i].symbol = used[i].first;
  if (used.size() == 1) table[0].length = 1;
  if (used.size() <= 1) return table;
  if (used.size() > (std::size_t{1} << kMaxHuffmanLength)) throw InternalError("HuffmanLengths: alphabet too large");
  std::vector<std::uint64_t> weights(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) weights[i] = used[i].second;
  for (;;) {
    const std::vector<std::uint32_t> depth = TreeDepths(weights);
    if (*std::max_element(depth.begin(), depth.end()) <= kMaxHuffmanLength) {
      for (std::size_t i = 0; i < used.size(); ++i) table[i].length = static_cast<std::uint8_t>(depth[i]);
      return table;
    }
    // Too deep (very skewed counts): flatten the distribution and try again; each round at least
    // halves the ratio of the largest to the smallest weight, so this ends.
    for (auto& w : weights) w = (w + 1) / 2;
  }
}

}  // namespace btf::mlvq
