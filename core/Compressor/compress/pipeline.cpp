// Pipeline assembly: ids -> indices, layout derivation with errors reported at the config's
// file:line, node creation through the factory tables.
#include "compress/pipeline.h"

#include "compress/compare_range.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/symmetry.h"
#include "common/color_transforms.h"

#include <map>
#include <set>
#include <tuple>

namespace btf::compress {

Pipeline::Pipeline(const PipelineConfig& config, const format::OnionBtfHeader& header, Backend& backend) {
  state_.backend = &backend;
  const auto& d = header.discretization;
  state_.counts[0] = static_cast<std::uint32_t>(d.viewAzimuths.size());
  state_.counts[1] = static_cast<std::uint32_t>(d.viewElevations.size());
  state_.counts[2] = static_cast<std::uint32_t>(d.alphas.size());
  state_.counts[3] = static_cast<std::uint32_t>(d.betas.size());

  // Compare units by id.
  std::map<std::string, std::size_t> unitIndex;
  for (const CompareUnitConfig& u : config.compareUnits) {
    const CompareUnitMaker* maker = FindCompareUnitType(u.type);
    if (!maker) {
      std::string known;
      for (const auto& t : CompareUnitTypes()) known += (known.empty() ? "" : ", ") + t;
      u.where.Fail(fmt::format("unknown compare unit type '{}' (known: {})", u.type, known));
    }
    if (!unitIndex.emplace(u.id, units_.size()).second)
      u.where.Fail(fmt::format("compare unit id '{}' is used twice", u.id));
    units_.push_back((*maker)(u, backend));
  }

  // Nodes: index 0 is the automatic Materials root, then the configured nodes in order.
  std::map<std::string, std::uint32_t> nodeIndex;
  for (std::size_t i = 0; i < config.nodes.size(); ++i) {
    const NodeConfig& n = config.nodes[i];
    if (n.id == "Materials") n.where.Fail("the id 'Materials' is reserved for the automatic root");
    if (!nodeIndex.emplace(n.id, static_cast<std::uint32_t>(i + 1)).second)
      n.where.Fail(fmt::format("node id '{}' is used twice", n.id));
  }
  const auto resolve = [&](const std::string& id, const config::Node& where, const char* what) {
    const auto it = nodeIndex.find(id);
    if (it == nodeIndex.end()) where.Fail(fmt::format("{} '{}' names no <Node> of the pipeline", what, id));
    return it->second;
  };
  mlvq::PipelineLayout& layout = state_.layout;
  layout.nodes.resize(config.nodes.size() + 1);
  elements_.resize(layout.nodes.size());
  elements_[0] = config.where;
  layout.nodes[0].type = mlvq::NodeType::kMaterials;
  layout.nodes[0].id = "Materials";
  layout.nodes[0].children = {resolve(config.root, config.where, "the root")};
  std::vector<CompareUnit*> nodeUnits(layout.nodes.size(), nullptr);
  std::vector<const CompareUnitConfig*> nodeUnitConfigs(layout.nodes.size(), nullptr);
  for (std::size_t i = 0; i < config.nodes.size(); ++i) {
    const NodeConfig& n = config.nodes[i];
    mlvq::NodeLayout& l = layout.nodes[i + 1];
    elements_[i + 1] = n.where;
    l.type = n.type;
    l.id = n.id;
    for (const std::string& child : n.children) l.children.push_back(resolve(child, n.where, "child"));
    l.outputs = n.outputs;
    if (!n.compare.empty()) {
      const auto it = unitIndex.find(n.compare);
      if (it == unitIndex.end())
        n.where.Fail(fmt::format("compare unit '{}' is not defined in the pipeline", n.compare));
      nodeUnits[i + 1] = units_[it->second].get();
      nodeUnitConfigs[i + 1] = &config.compareUnits[it->second];
      l.scaling = nodeUnits[i + 1]->Scaling();
      usesWindow_ = usesWindow_ || nodeUnits[i + 1]->UsesWindow();
    }
    l.rotate = n.rotate;
    l.mirror = n.mirror;
    if (n.type == mlvq::NodeType::kTransform) {
      const bool hdr = header.material.dynamicRange == DynamicRange::kHdr;
      l.transform = n.transform == "ycbcr"    ? BTF_TRANSFORM_YCBCR
                    : n.transform == "logluv" ? BTF_TRANSFORM_LOGLUV
                    : n.transform == "auto"   ? (hdr ? BTF_TRANSFORM_LOGLUV : BTF_TRANSFORM_YCBCR)
                                              : BTF_TRANSFORM_IDENTITY;
    }
  }
  struct ErrorContext {
    const std::vector<config::Node>* elements;
    const mlvq::PipelineLayout* layout;
  } context{&elements_, &layout};
  mlvq::ResolvePipelineLayout(
      layout, state_.counts, header.material.Channels(),
      [](void* user, std::uint32_t node, const std::string& message) {
        const auto* c = static_cast<ErrorContext*>(user);
        const std::size_t at = node < c->elements->size() ? node : 0;
        (*c->elements)[at].Fail(fmt::format("node '{}': {}", c->layout->nodes[at].id, message));
      },
      &context);
  for (std::size_t i = 0; i < config.nodes.size(); ++i) {
    const std::string problem = mlvq::SymmetryGridProblem(layout.nodes[i + 1], d.viewAzimuths, d.alphas);
    if (!problem.empty())
      config.nodes[i].where.Fail(
          fmt::format("node '{}': the input's grid does not allow its modifiers: {}", config.nodes[i].id, problem));
  }

  // range="auto" (compare_range.h): a node whose values need another range than the configured
  // unit's 1 gets its own unit of that type and range, one per (unit, range). Every other node
  // keeps the unit as configured, shared as before, so LDR compressions are unchanged.
  std::map<std::tuple<const CompareUnitConfig*, double, CompareDomain>, CompareUnit*> autoUnits;
  for (std::size_t i = 1; i < layout.nodes.size(); ++i) {
    const CompareUnitConfig* u = nodeUnitConfigs[i];
    if (!u || u->range) continue;
    const CompareRange r = AutoCompareRange(layout, static_cast<std::uint32_t>(i));
    if (r == CompareRange{}) continue;
    CompareUnit*& unit = autoUnits[{u, r.range, r.domain}];
    if (!unit) {
      CompareUnitConfig resolved = *u;
      resolved.range = r.range;
      resolved.domain = r.domain;
      units_.push_back((*FindCompareUnitType(u->type))(resolved, backend));
      unit = units_.back().get();
    }
    nodeUnits[i] = unit;
  }

  // Memory and nodes.
  state_.window.planes.resize(layout.planes);
  defaults_.resize(layout.nodes.size());
  state_.nodes.resize(layout.nodes.size());
  auto materials = std::make_unique<MaterialsNode>(state_, header.material.TexelCount());
  materials_ = materials.get();
  state_.nodes[0] = std::move(materials);
  for (std::size_t i = 0; i < config.nodes.size(); ++i) {
    const NodeConfig& n = config.nodes[i];
    const NodeMaker maker = FindNodeType(n.type);
    if (!maker) n.where.Fail(fmt::format("node type {} cannot be created here", mlvq::ToString(n.type)));
    defaults_[i + 1] = n.settings;
    if (n.hdrThreshold && header.material.dynamicRange == DynamicRange::kHdr)
      defaults_[i + 1].threshold = *n.hdrThreshold;
    state_.nodes[i + 1] = maker(state_, static_cast<std::uint32_t>(i + 1), &n, nodeUnits[i + 1]);
  }
}

const NodeSettings* Pipeline::SettingsOf(std::uint32_t index) const {
  const auto* node = dynamic_cast<const CompareNode*>(state_.nodes.at(index).get());
  return node ? &node->Settings() : nullptr;
}

void Pipeline::ApplyStage(const StageConfig& stage) {
  std::vector<NodeSettings> settings = defaults_;
  if (stage.lock) {
    for (auto& s : settings) s.lock = *stage.lock;
  }
  if (stage.threshold) {
    for (auto& s : settings) s.threshold = *stage.threshold;
  }
  std::set<std::string> seen;
  for (const StageNodeOverride& o : stage.nodes) {
    std::uint32_t index = 0;
    for (std::uint32_t i = 1; i < state_.layout.nodes.size(); ++i) {
      if (state_.layout.nodes[i].id == o.id) index = i;
    }
    if (index == 0) o.where.Fail(fmt::format("stage '{}': no pipeline node has the id '{}'", stage.name, o.id));
    if (!dynamic_cast<CompareNode*>(state_.nodes[index].get())) {
      o.where.Fail(fmt::format("stage '{}': node '{}' is a {} node, which has no search settings", stage.name, o.id,
                               mlvq::ToString(state_.layout.nodes[index].type)));
    }
    if (!seen.insert(o.id).second)
      o.where.Fail(fmt::format("stage '{}': node '{}' is configured twice", stage.name, o.id));
    NodeSettings& s = settings[index];
    if (o.threshold) s.threshold = *o.threshold;
    if (o.search) s.search = *o.search;
    if (o.lock) s.lock = *o.lock;
    if (o.cache) s.cache = *o.cache;
    if (o.orderCache) s.orderCache = *o.orderCache;
  }
  for (std::uint32_t i = 1; i < state_.nodes.size(); ++i) state_.nodes[i]->ApplySettings(settings[i]);
}

void Pipeline::SaveState(format::StateBtf& state) const {
  state.nodes.assign(state_.nodes.size(), {});
  for (std::size_t i = 0; i < state_.nodes.size(); ++i) state_.nodes[i]->SaveState(state.nodes[i]);
}

void Pipeline::LoadState(const std::string& path, const format::StateBtf& state) {
  const auto& nodes = state_.layout.nodes;
  if (state.nodes.size() != nodes.size()) {
    throw DataError(path, "node count",
                    fmt::format("{} nodes in the state, {} in the pipeline", state.nodes.size(), nodes.size()));
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) state_.nodes[i]->LoadState(path, state.nodes[i]);
  // Indices must point at existing rows, or reconstruction would read outside a codebook.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const mlvq::Codebook* book = state_.nodes[i]->GetCodebook();
    if (!book) continue;
    for (std::size_t c = 0; c < nodes[i].entry.size(); ++c) {
      const mlvq::Field& f = nodes[i].entry[c];
      if (!mlvq::IsIntegerField(f.kind)) continue;
      // Modifier values index the node's variants: rotations below the view azimuths, mirror 0/1.
      const mlvq::Codebook* target = state_.nodes.at(f.node)->GetCodebook();
      const std::uint64_t rows = f.kind == mlvq::FieldKind::kRotation ? state_.counts[0]
                                 : f.kind == mlvq::FieldKind::kMirror ? 2
                                 : target                             ? target->Rows()
                                                                      : 0;
      for (std::uint64_t r = 0; r < book->Rows(); ++r) {
        // Materials rows of texels not compressed yet are still 0 and never read.
        if (i == 0 && !materials_->Written(r)) continue;
        if (book->words[r * book->columns + c] >= rows) {
          throw DataError(path, fmt::format("node '{}' row {}", nodes[i].id, r),
                          "index (or modifier) outside its target codebook (or range)");
        }
      }
    }
  }
}

void Pipeline::CompressTexel(std::uint64_t texel) { materials_->CompressTexel(texel); }

template <typename F>
void Pipeline::ForEachCompareNode(F&& f) const {
  for (const auto& node : state_.nodes) {
    if (auto* c = dynamic_cast<CompareNode*>(node.get())) f(*c);
  }
}

std::uint64_t Pipeline::CacheBytes() const {
  std::uint64_t bytes = 0;
  ForEachCompareNode([&](CompareNode& c) { bytes += c.CacheBytes(); });
  return bytes;
}

void Pipeline::FreezeCaches() {
  ForEachCompareNode([](CompareNode& c) { c.FreezeCache(); });
}

std::string Pipeline::DropLargestCache() {
  CompareNode* largest = nullptr;
  ForEachCompareNode([&](CompareNode& c) {
    if (c.CacheBytes() > 0 && (!largest || c.CacheBytes() > largest->CacheBytes())) largest = &c;
  });
  if (!largest) return {};
  largest->DropCache();
  return largest->Layout().id;
}

void Pipeline::DropCaches() {
  ForEachCompareNode([](CompareNode& c) { c.DropCache(); });
}

void Pipeline::ReconstructTexel(std::uint64_t texel, std::span<float> out) {
  const std::uint64_t samples = state_.BlockSamples(0);
  const std::uint32_t channels = state_.layout.nodes[0].planeChannels;
  if (out.size() != samples * channels) throw InternalError("ReconstructTexel: output size mismatch");
  const ReconTask task[1] = {{0, 0}};
  const std::uint32_t token[1] = {static_cast<std::uint32_t>(texel)};
  materials_->Reconstruct(task, token, ReconTarget{out.data(), 1, samples, channels});
}

}  // namespace btf::compress
