// SplitChannels (6.3.5.6): the same tasks to every child, each child on its own channels, their
// tokens concatenated.
#include "compress/nodes/node_makers.h"

namespace btf::compress {
namespace {

class SplitChannelsNode final : public Node {
 public:
  using Node::Node;
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) override {
    stats_.tasks += tasks.size();
    const auto& children = Layout().children;
    std::vector<std::vector<std::uint32_t>> parts(children.size());
    for (std::size_t k = 0; k < children.size(); ++k) Child(k).Compress(tasks, parts[k]);
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      for (std::size_t k = 0; k < children.size(); ++k) {
        const std::size_t w = Child(k).TokenWords();
        tokens.insert(tokens.end(), parts[k].begin() + static_cast<std::ptrdiff_t>(i * w),
                      parts[k].begin() + static_cast<std::ptrdiff_t>((i + 1) * w));
      }
    }
  }
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override {
    const std::size_t width = TokenWords();
    std::size_t at = 0;
    for (std::size_t k = 0; k < Layout().children.size(); ++k) {
      const std::size_t w = Child(k).TokenWords();
      std::vector<std::uint32_t> part;
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        part.insert(part.end(), tokens.begin() + static_cast<std::ptrdiff_t>(i * width + at),
                    tokens.begin() + static_cast<std::ptrdiff_t>(i * width + at + w));
      }
      Child(k).Reconstruct(tasks, part, target);
      at += w;
    }
  }
};

}  // namespace

std::unique_ptr<Node> MakeSplitChannelsNode(PipelineState& state, std::uint32_t index, const NodeConfig*,
                                            CompareUnit*) {
  return std::make_unique<SplitChannelsNode>(state, index);
}

}  // namespace btf::compress
