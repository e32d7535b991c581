// Internal to the Compressor: the maker of each node type, one per nodes/*.cpp, for the factory
// table (node_factory.cpp); the classes stay private to their files.
#pragma once

#include "compress/node.h"

#include <type_traits>

namespace btf::compress {

// Each has NodeMaker's signature (compress/node.h), declared through its function type.
using NodeMakerFunction = std::remove_pointer_t<NodeMaker>;
NodeMakerFunction MakeFindOrSaveNode, MakeFindOrPassNode, MakeFindOrSplitNode, MakeLookupNode, MakeSplitChannelsNode,
    MakeTransformNode;

// Restores a codebook from a snapshot (CompareNode and Lookup): the row width must be the layout's.
void LoadCodebook(const std::string& path, const mlvq::NodeLayout& node, const format::StateBtfNode& state,
                  mlvq::Codebook& codebook);

}  // namespace btf::compress
