// The factory table of the node types: one line per type. A new type is one file in nodes/,
// its maker in node_makers.h and its line here (Materials is created by the Pipeline itself).
#include "compress/nodes/node_makers.h"

namespace btf::compress {

NodeMaker FindNodeType(mlvq::NodeType type) {
  using mlvq::NodeType;
  switch (type) {
    case NodeType::kFindOrSave:
      return &MakeFindOrSaveNode;
    case NodeType::kFindOrPass:
      return &MakeFindOrPassNode;
    case NodeType::kFindOrSplit:
      return &MakeFindOrSplitNode;
    case NodeType::kLookup:
      return &MakeLookupNode;
    case NodeType::kSplitChannels:
      return &MakeSplitChannelsNode;
    case NodeType::kTransform:
      return &MakeTransformNode;
    case NodeType::kMaterials:
      return nullptr;
  }
  return nullptr;
}

}  // namespace btf::compress
