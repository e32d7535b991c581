// k nearest measured samples of every query in the 6D sample space (FLANN, exact k-d tree search).
// Computed once per run: references and queries are the same for every texel.
#pragma once

#include "resample/sample_space.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace btf::resample {

struct Neighbours {
  std::size_t k = 0;                   // per query; min(requested k, number of references)
  std::vector<std::uint32_t> indices;  // queries * k reference indices, nearest first
  const std::uint32_t* Of(std::size_t query) const { return indices.data() + query * k; }
};

// Exact search (a single k-d tree, unlimited checks). A requested k above the number of references
// is reduced to it and logged once. Throws btf::Error for no references or k == 0.
Neighbours FindNeighbours(std::span<const Feature> references, std::span<const Feature> queries, std::size_t k,
                          unsigned threads);

}  // namespace btf::resample
