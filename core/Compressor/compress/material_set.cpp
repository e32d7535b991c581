// Opening and checking a set of materials: everything a shared pipeline relies on must be equal,
// so a mismatch fails before any work, naming both files.
#include "compress/material_set.h"

#include "btfcut/errors.h"

#include <fmt/format.h>

namespace btf::compress {

namespace {

void CheckFits(const MaterialInput& first, const MaterialInput& other) {
  const auto& a = first.Header();
  const auto& b = other.Header();
  const auto differs = [&](const char* field, const std::string& mine, const std::string& theirs) {
    throw DataError(other.path, field,
                    fmt::format("{} here, {} in {} (material 0): the materials of one codeBTF share the pipeline and "
                                "codebooks, so they need the same discretization, channel count and dynamic range",
                                mine, theirs, first.path));
  };
  using Axis = std::vector<double> format::OnionDiscretization::*;
  const std::pair<const char*, Axis> axes[] = {{"viewAzimuths", &format::OnionDiscretization::viewAzimuths},
                                               {"viewElevations", &format::OnionDiscretization::viewElevations},
                                               {"alphas", &format::OnionDiscretization::alphas},
                                               {"betas", &format::OnionDiscretization::betas}};
  for (const auto& [field, axis] : axes) {
    const auto& mine = b.discretization.*axis;
    const auto& ref = a.discretization.*axis;
    if (mine.size() != ref.size()) {
      differs(field, fmt::format("{} samples", mine.size()), fmt::format("{} samples", ref.size()));
    }
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (mine[i] != ref[i])
        differs(field, fmt::format("sample {} = {:.17g}", i, mine[i]), fmt::format("{:.17g}", ref[i]));
    }
  }
  if (b.material.Channels() != a.material.Channels()) {
    differs("channels", fmt::format("{} channels", b.material.Channels()), fmt::format("{}", a.material.Channels()));
  }
  if (b.material.dynamicRange != a.material.dynamicRange) {
    const auto range = [](DynamicRange r) { return std::string(r == DynamicRange::kHdr ? "HDR" : "LDR"); };
    differs("dynamic range", range(b.material.dynamicRange), range(a.material.dynamicRange));
  }
}

}  // namespace

std::vector<MaterialInput> OpenMaterials(const CompressorConfig& config) {
  std::vector<MaterialInput> inputs;
  for (const MaterialSource& source : config.materials) {
    MaterialInput in;
    in.path = source.path;
    in.reader = std::make_unique<format::OnionBtfReader>(source.path);
    in.name = source.name.empty() ? in.Header().material.name : source.name;
    if (!inputs.empty()) CheckFits(inputs.front(), in);
    for (const MaterialInput& other : inputs) {
      if (other.name == in.name) {
        throw DataError(
            in.path, "material name",
            fmt::format("'{}' is also the name of {}: name them in <Material name=\"..\">", in.name, other.path));
      }
    }
    inputs.push_back(std::move(in));
  }
  return inputs;
}

std::vector<MaterialInfo> MaterialInfos(const std::vector<MaterialInput>& inputs) {
  std::vector<MaterialInfo> infos;
  for (const MaterialInput& in : inputs) {
    infos.push_back(in.Header().material);
    infos.back().name = in.name;
  }
  return infos;
}

}  // namespace btf::compress
