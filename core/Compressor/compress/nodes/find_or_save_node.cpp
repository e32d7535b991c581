// FindOrSave (6.3.5.2): the terminal compare node; a new entry is the raw block of the centre
// texel, stored as float words.
#include "compress/nodes/node_makers.h"

namespace btf::compress {
namespace {

using mlvq::FloatToWord;
using mlvq::WordToFloat;

class FindOrSaveNode final : public CompareNode {
 public:
  using CompareNode::CompareNode;

 protected:
  void CreateEntry(Task task) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t samples = state_.BlockSamples(node.depth);
    const Window& w = state_.window;
    for (std::uint64_t s = 0; s < samples; ++s) {
      const float* x = w.At(node.plane, w.centre, task.offset + s) + node.channelFirst;
      for (std::uint32_t c = 0; c < node.channelCount; ++c) codebook_.words.push_back(FloatToWord(x[c]));
    }
  }
  void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                       const ReconTarget& target) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t samples = state_.BlockSamples(node.depth);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto row = codebook_.Row(rows[i]);
      for (std::uint64_t s = 0; s < samples; ++s) {
        float* v = target.At(tasks[i].slot, tasks[i].offset + s) + node.channelFirst;
        for (std::uint32_t c = 0; c < node.channelCount; ++c) v[c] = WordToFloat(row[s * node.channelCount + c]);
      }
    }
  }
};

}  // namespace

std::unique_ptr<Node> MakeFindOrSaveNode(PipelineState& state, std::uint32_t index, const NodeConfig* config,
                                         CompareUnit* unit) {
  return std::make_unique<FindOrSaveNode>(state, index, *unit, config->settings);
}

}  // namespace btf::compress
