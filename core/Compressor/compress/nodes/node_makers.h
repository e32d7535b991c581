// Internal to the Compressor: the maker of each node type, one per nodes/*.cpp, for the factory
// table (node_factory.cpp); the classes stay private to their files.
#pragma once

#include "compress/node.h"

namespace btf::compress {

std::unique_ptr<Node> MakeFindOrSaveNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit);
std::unique_ptr<Node> MakeFindOrPassNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit);
std::unique_ptr<Node> MakeFindOrSplitNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit);
std::unique_ptr<Node> MakeLookupNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit);
std::unique_ptr<Node> MakeSplitChannelsNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit);
std::unique_ptr<Node> MakeTransformNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit);

// Restores a codebook from a snapshot (CompareNode and Lookup): the row width must be the layout's.
void LoadCodebook(const std::string& path, const mlvq::NodeLayout& node, const format::StateBtfNode& state,
                  mlvq::Codebook& codebook);

}  // namespace btf::compress
