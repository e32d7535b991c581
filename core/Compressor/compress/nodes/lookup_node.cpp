// Lookup (6.3.5.4): transparent on the way down, stores every child token on the way up; no
// compare unit, so every token gets a row of its own.
#include "compress/nodes/node_makers.h"

namespace btf::compress {
namespace {

class LookupNode final : public Node {
 public:
  LookupNode(PipelineState& state, std::uint32_t index) : Node(state, index) {
    codebook_.columns = static_cast<std::uint32_t>(Layout().entry.size());
  }
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) override {
    stats_.tasks += tasks.size();
    std::vector<std::uint32_t> childTokens;
    Child(0).Compress(tasks, childTokens);            // compression forward: the tasks as they are
    for (std::size_t i = 0; i < tasks.size(); ++i) {  // compression return: one row per token
      tokens.push_back(static_cast<std::uint32_t>(codebook_.Rows()));
      codebook_.words.insert(codebook_.words.end(),
                             childTokens.begin() + static_cast<std::ptrdiff_t>(i * codebook_.columns),
                             childTokens.begin() + static_cast<std::ptrdiff_t>((i + 1) * codebook_.columns));
      ++stats_.created;
    }
  }
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override {
    std::vector<std::uint32_t> childTokens;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto row = codebook_.Row(tokens[i]);
      childTokens.insert(childTokens.end(), row.begin(), row.end());
    }
    Child(0).Reconstruct(tasks, childTokens, target);
  }
  const mlvq::Codebook* GetCodebook() const override { return &codebook_; }
  void SaveState(format::StateBtfNode& state) const override {
    state.columns = codebook_.columns;
    state.words = codebook_.words;
  }
  void LoadState(const std::string& path, const format::StateBtfNode& state) override {
    LoadCodebook(path, Layout(), state, codebook_);
  }

 private:
  mlvq::Codebook codebook_;
};

}  // namespace

std::unique_ptr<Node> MakeLookupNode(PipelineState& state, std::uint32_t index, const NodeConfig*, CompareUnit*) {
  return std::make_unique<LookupNode>(state, index);
}

}  // namespace btf::compress
