// FindOrSplit (6.3.5.3): a compare node whose new entry is the child's tokens of the n
// sub-blocks along the dimension of its depth (thetaV, phiV, alpha, beta in that order).
#include "compress/nodes/node_makers.h"

namespace btf::compress {
namespace {

class FindOrSplitNode final : public CompareNode {
 public:
  using CompareNode::CompareNode;

 protected:
  void CreateEntry(Task task) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t sub = state_.BlockSamples(node.depth + 1);
    std::vector<Task> subTasks(state_.counts[node.depth]);
    for (std::uint32_t i = 0; i < subTasks.size(); ++i)
      subTasks[i].offset = static_cast<std::uint32_t>(task.offset + i * sub);
    Child(0).Compress(subTasks, codebook_.words);
  }
  void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                       const ReconTarget& target) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t sub = state_.BlockSamples(node.depth + 1);
    const std::uint32_t n = state_.counts[node.depth];
    std::vector<ReconTask> childTasks;
    std::vector<std::uint32_t> childTokens;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto row = codebook_.Row(rows[i]);
      childTokens.insert(childTokens.end(), row.begin(), row.end());
      for (std::uint32_t j = 0; j < n; ++j)
        childTasks.push_back({tasks[i].slot, static_cast<std::uint32_t>(tasks[i].offset + j * sub)});
    }
    Child(0).Reconstruct(childTasks, childTokens, target);
  }
};

}  // namespace

std::unique_ptr<Node> MakeFindOrSplitNode(PipelineState& state, std::uint32_t index, const NodeConfig* config,
                                          CompareUnit* unit) {
  return std::make_unique<FindOrSplitNode>(state, index, *unit, config->settings);
}

}  // namespace btf::compress
