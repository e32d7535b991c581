// Loading: the chosen material of the file, everything format::ReadCodeBtf and UnpackCodebooks check,
// then what the Evaluator adds (float axes strictly increasing, one azimuth period, 32-bit offsets).
#include "model.h"

#include "btfcut/errors.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/ranges.h>

namespace btf::eval {

namespace {

std::vector<float> FloatAxis(const std::string& path, const char* field, const std::vector<double>& values) {
  std::vector<float> axis;
  axis.reserve(values.size());
  for (double v : values) axis.push_back(static_cast<float>(v));
  for (std::size_t i = 1; i < axis.size(); ++i) {
    // Double samples that collapse in float would give a zero-width interpolation interval.
    if (!(axis[i] > axis[i - 1])) {
      throw DataError(path, field, "samples are not strictly increasing in single precision");
    }
  }
  return axis;
}

// BtfAxisIndex's closed form needs its guess within one sample: every sample within 1 % of a step
// of s[0] + i h guarantees that with a wide margin for float rounding.
float InverseStep(const std::vector<float>& axis) {
  const std::size_t n = axis.size();
  if (n < 3) return 0.0f;
  const double step = (double(axis.back()) - double(axis.front())) / double(n - 1);
  if (!(step > 0)) return 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(double(axis[i]) - (double(axis.front()) + double(i) * step)) > 0.01 * step) return 0.0f;
  }
  return static_cast<float>(1.0 / step);
}

}  // namespace

Model LoadModel(const std::string& path, const std::string& materialName, std::uint32_t materialIndex) {
  Model m;
  m.path = path;
  {
    const format::CodeBtf file = format::ReadCodeBtf(path);
    for (std::size_t i = 0; i < file.MaterialCount(); ++i) m.materials.push_back(file.MaterialAt(i).name);
    if (!materialName.empty()) {
      const auto found = format::FindMaterial(file, materialName);
      if (!found) {
        throw UsageError(
            fmt::format("{}: no material '{}' (the file holds {})", path, materialName, fmt::join(m.materials, ", ")));
      }
      materialIndex = static_cast<std::uint32_t>(*found);
    } else if (materialIndex >= file.MaterialCount()) {
      throw UsageError(fmt::format("{}: no material {} (the file holds {}: 0..{})", path, materialIndex,
                                   file.MaterialCount(), file.MaterialCount() - 1));
    }
    m.materialIndex = materialIndex;
    m.code = format::SelectMaterial(file, materialIndex);
  }
  if (!m.code.factor) m.books = format::UnpackCodebooks(path, m.code);
  const auto& d = m.code.discretization;
  m.axes[0] = FloatAxis(path, "viewAzimuths", d.viewAzimuths);
  m.axes[1] = FloatAxis(path, "viewElevations", d.viewElevations);
  m.axes[2] = FloatAxis(path, "alphas", d.alphas);
  m.axes[3] = FloatAxis(path, "betas", d.betas);
  for (int k = 0; k < 4; ++k) {
    if (m.axes[k].empty()) throw DataError(path, mlvq::DimensionName(k), "no samples");
    m.counts[k] = static_cast<std::uint32_t>(m.axes[k].size());
    m.inverseSteps[k] = InverseStep(m.axes[k]);
    // BtfAxisIndex's fixed binary search covers 2^16 + 1 samples.
    if (m.inverseSteps[k] == 0.0f && m.counts[k] > 65537u) {
      throw DataError(path, mlvq::DimensionName(k), "more than 65537 non-uniform samples");
    }
  }
  if (m.axes[0].back() - m.axes[0].front() > 2 * std::numbers::pi_v<float> + 1e-5f) {
    throw DataError(path, "viewAzimuths", "samples span more than one period (2 pi)");
  }
  m.width = m.code.material.width;
  m.height = m.code.material.height;
  m.channels = m.code.material.Channels();
  if (m.width == 0 || m.height == 0 || m.channels == 0) {
    throw DataError(path, "material", "no texels or no channels");
  }
  if (m.code.factor) {
    factor::FactorAxes axes;
    axes.width = m.width;
    axes.height = m.height;
    for (int k = 0; k < 4; ++k) axes.axes[k] = m.axes[k];
    try {
      m.factor = std::make_shared<const factor::FactorDecoder>(m.code.factor->channels, m.code.factor->domain,
                                                               std::move(axes));
    } catch (const UsageError& e) {  // the reader has checked every size: a file the decoder refuses is bad data
      throw DataError(path, "factor code", e.what());
    }
    m.codebookBytes = m.factor->Bytes();
    return m;
  }
  if (m.books.size() != m.code.pipeline.nodes.size()) {
    throw DataError(path, "codebooks", "not one codebook slot per node");
  }
  for (const auto& book : m.books) {
    // The generated code addresses codebooks with 32-bit word offsets.
    if (book.words.size() >= std::numeric_limits<std::uint32_t>::max()) {
      throw DataError(path, "codebooks", "a codebook has more than 2^32 words");
    }
    m.codebookBytes += book.words.size() * sizeof(std::uint32_t);
  }
  m.steps = mlvq::ComputeNodeSteps(m.code.pipeline, m.counts);
  return m;
}

Coords MakeCoords(const Model& m, float x, float y, float viewAzimuth, float viewElevation, float alpha, float beta,
                  int interpolation, int wrap) {
  const int nearest = interpolation == BTF_INTERP_NEAREST;
  Coords c;
  // The branchy reference forms: on one query at a time they beat the branch-free ones the
  // kernels use, and give the same taps (tests/components/evaluator/fast_math_test.cpp).
  c.x = shared::BtfTexelTaps(x, m.width, wrap, interpolation == BTF_INTERP_FULL);
  c.y = shared::BtfTexelTaps(y, m.height, wrap, interpolation == BTF_INTERP_FULL);
  const float values[4] = {viewAzimuth, viewElevation, alpha, beta};
  for (int k = 0; k < 4; ++k) {
    c.d[k] = shared::BtfAxisTaps(m.axes[k].data(), m.counts[k], values[k], k == 0, nearest);
  }
  return c;
}

}  // namespace btf::eval
