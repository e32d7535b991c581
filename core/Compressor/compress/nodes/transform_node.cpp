// Transform (6.3.5.7): forward on the window (lazily, once per texel, every sample of its
// channels), backward on reconstructed blocks.
#include "compress/nodes/node_makers.h"

#include "common/color_transforms.h"

#include <algorithm>

namespace btf::compress {
namespace {

class TransformNode final : public Node {
 public:
  using Node::Node;
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) override {
    stats_.tasks += tasks.size();
    const mlvq::NodeLayout& node = Layout();
    Window& w = state_.window;
    Window::Plane& out = w.planes[node.outputPlane];
    if (out.generation != w.generation) {
      const Window::Plane& in = w.planes[node.plane];
      out.channels = node.outputChannels;
      out.data.resize(std::uint64_t{w.texels} * w.samples * out.channels);
      const std::uint64_t pixels = std::uint64_t{w.texels} * w.samples;
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        for (std::uint64_t p = 0; p < pixels; ++p) {
          std::copy_n(&in.data[p * in.channels + node.channelFirst], node.channelCount, &out.data[p * out.channels]);
        }
      } else {
        TransformInput t{in.data, pixels, in.channels, node.channelFirst, out.channels, 0, node.transform, false};
        state_.backend->Transform(t, out.data);
      }
      out.generation = w.generation;
    }
    Child(0).Compress(tasks, tokens);
  }
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t samples = state_.BlockSamples(node.depth);
    std::vector<float> temp(std::uint64_t{target.slots} * target.slotSamples * node.outputChannels, 0.0f);
    const ReconTarget childTarget{temp.data(), target.slots, target.slotSamples, node.outputChannels};
    Child(0).Reconstruct(tasks, tokens, childTarget);
    for (const ReconTask& task : tasks) {  // reconstruction return: back to the parent's space
      const float* src = childTarget.At(task.slot, task.offset);
      float* dst = target.At(task.slot, task.offset);
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        for (std::uint64_t s = 0; s < samples; ++s) {
          std::copy_n(src + s * node.outputChannels, node.channelCount,
                      dst + s * target.planeChannels + node.channelFirst);
        }
        continue;
      }
      TransformInput t{std::span<const float>(src, samples * node.outputChannels),
                       samples,
                       node.outputChannels,
                       0,
                       target.planeChannels,
                       node.channelFirst,
                       node.transform,
                       true};
      state_.backend->Transform(t, std::span<float>(dst, (samples - 1) * target.planeChannels + node.channelFirst + 3));
    }
  }
};

}  // namespace

std::unique_ptr<Node> MakeTransformNode(PipelineState& state, std::uint32_t index, const NodeConfig*, CompareUnit*) {
  return std::make_unique<TransformNode>(state, index);
}

}  // namespace btf::compress
