// Materials (6.3.5.5): the automatic root, one token per texel, one stacked root codebook per
// material of a set.
#include "compress/node.h"

#include "btfcut/errors.h"

#include <algorithm>

namespace btf::compress {

MaterialsNode::MaterialsNode(PipelineState& state, std::uint64_t texels) : Node(state, 0) {
  codebook_.columns = static_cast<std::uint32_t>(Layout().entry.size());
  SetMaterials({texels});
}

void MaterialsNode::SetMaterials(const std::vector<std::uint64_t>& texels) {
  offsets_.assign(1, 0);
  for (std::uint64_t t : texels) offsets_.push_back(offsets_.back() + t);
  current_ = 0;
  codebook_.words.assign(offsets_.back() * codebook_.columns, 0);
  written_.assign(offsets_.back(), 0);
}

mlvq::Codebook MaterialsNode::MaterialCodebook(std::size_t material) const {
  mlvq::Codebook book;
  book.columns = codebook_.columns;
  const auto first = static_cast<std::ptrdiff_t>(offsets_.at(material) * codebook_.columns);
  const auto last = static_cast<std::ptrdiff_t>(offsets_.at(material + 1) * codebook_.columns);
  book.words.assign(codebook_.words.begin() + first, codebook_.words.begin() + last);
  return book;
}

void MaterialsNode::Compress(std::span<const Task>, std::vector<std::uint32_t>&) {
  throw InternalError("Materials is the root: use CompressTexel");
}

void MaterialsNode::CompressTexel(std::uint64_t texel) {
  std::vector<std::uint32_t> tokens;
  const Task whole[1] = {{0}};
  Child(0).Compress(whole, tokens);
  if (tokens.size() != codebook_.columns)
    throw InternalError("Materials: the child returned a token of the wrong size");
  const std::uint64_t row = RowOf(texel);
  std::copy(tokens.begin(), tokens.end(),
            codebook_.words.begin() + static_cast<std::ptrdiff_t>(row * codebook_.columns));
  ++written_.at(row);
  ++stats_.tasks;
}

void MaterialsNode::Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                                const ReconTarget& target) {
  std::vector<std::uint32_t> childTokens;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto row = codebook_.Row(RowOf(tokens[i]));
    childTokens.insert(childTokens.end(), row.begin(), row.end());
  }
  Child(0).Reconstruct(tasks, childTokens, target);
}

void MaterialsNode::SaveState(format::StateBtfNode& state) const {
  state.columns = codebook_.columns;
  state.words = codebook_.words;
  state.extra = written_;
}

void MaterialsNode::LoadState(const std::string& path, const format::StateBtfNode& state) {
  if (state.words.size() != codebook_.words.size() || state.extra.size() != written_.size() ||
      state.columns != codebook_.columns) {
    throw DataError(path, "node 'Materials'", "the state is for a material of another size");
  }
  for (std::uint32_t w : state.extra) {
    if (w > 1) throw DataError(path, "node 'Materials'", "a texel was compressed more than once");
  }
  codebook_.words = state.words;
  written_ = state.extra;
}

}  // namespace btf::compress
