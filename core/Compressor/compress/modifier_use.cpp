// The modifiers' share of tokens, from the nodes' statistics (NodeStats::modified).
#include "compress/modifier_use.h"

#include "btfcut/log.h"

namespace btf::compress {

void LogModifierUse(const Pipeline& pipeline) {
  for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
    const mlvq::NodeLayout& node = pipeline.Layout().nodes[i];
    if (!node.HasSymmetry()) continue;
    const NodeStats& s = pipeline.GetNode(i).Stats();
    log::Info("node '{}' modifiers{}{}: {} of {} tokens rotated or mirrored ({:.1f} %)", node.id,
              node.rotate ? " rotate" : "", node.mirror ? " mirror" : "", s.modified, s.tasks,
              s.tasks ? 100.0 * static_cast<double>(s.modified) / static_cast<double>(s.tasks) : 0.0);
  }
}

nlohmann::json ModifierUseJson(const Pipeline& pipeline) {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
    const mlvq::NodeLayout& node = pipeline.Layout().nodes[i];
    if (!node.HasSymmetry()) continue;
    const NodeStats& s = pipeline.GetNode(i).Stats();
    nodes.push_back({{"node", node.id},
                     {"rotate", node.rotate},
                     {"mirror", node.mirror},
                     {"tokens", s.tasks},
                     {"modified", s.modified}});
  }
  return nodes;
}

}  // namespace btf::compress
