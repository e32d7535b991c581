// FindOrPass (6.3.5.1): a compare node whose new entry is the child's token for the whole
// block.
#include "compress/nodes/node_makers.h"

namespace btf::compress {
namespace {

class FindOrPassNode final : public CompareNode {
 public:
  using CompareNode::CompareNode;

 protected:
  void CreateEntry(Task task) override {
    const Task one[1] = {task};
    Child(0).Compress(one, codebook_.words);
  }
  void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                       const ReconTarget& target) override {
    std::vector<std::uint32_t> childTokens;
    for (std::uint32_t r : rows) {
      const auto row = codebook_.Row(r);
      childTokens.insert(childTokens.end(), row.begin(), row.end());
    }
    Child(0).Reconstruct(tasks, childTokens, target);
  }
};

}  // namespace

std::unique_ptr<Node> MakeFindOrPassNode(PipelineState& state, std::uint32_t index, const NodeConfig* config,
                                         CompareUnit* unit) {
  return std::make_unique<FindOrPassNode>(state, index, *unit, config->settings);
}

}  // namespace btf::compress
