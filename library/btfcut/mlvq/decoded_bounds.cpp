// Bounds propagated the way TexelDecoder::Decode computes values: a FindOrSave block is its stored
// values times the node's scale, a chained node its child's block times its scale, SplitChannels the
// concatenation of its children, a Transform the inverse colour transform's worst case. In double,
// so the bound itself cannot overflow before it is compared.
#include "btfcut/mlvq/decoded_bounds.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace btf::mlvq {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The largest |scaling coefficient| any token hands each node (1 for nodes without scaling).
std::vector<double> LargestScales(const format::CodeBtf& code, const std::vector<Codebook>& books) {
  const auto& nodes = code.pipeline.nodes;
  std::vector<double> scale(nodes.size(), 0.0);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (!nodes[n].scaling) scale[n] = 1.0;
  }
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const auto& entry = nodes[n].entry;
    if (n >= books.size() || books[n].columns != entry.size()) continue;
    for (std::size_t c = 0; c < entry.size(); ++c) {
      if (entry[c].kind != FieldKind::kScale || entry[c].node >= nodes.size()) continue;
      double& largest = scale[entry[c].node];
      for (std::uint64_t r = 0; r < books[n].Rows(); ++r) {
        largest = std::max(largest, std::fabs(static_cast<double>(WordToFloat(books[n].words[r * entry.size() + c]))));
      }
    }
  }
  return scale;
}

double Largest(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

// |inverse colour transform| per output channel, given |input| per channel (3 channels).
std::vector<double> TransformBounds(std::uint32_t transform, const std::vector<double>& in) {
  if (transform == BTF_TRANSFORM_IDENTITY) return in;
  if (in.size() != 3) return std::vector<double>(3, kInfinity);
  if (transform == BTF_TRANSFORM_YCBCR) {
    // Affine (f(x) = M x + f(0)): |f(x)_i| <= sum_j |M_ij| |x_j| + |f(0)_i|, with M's columns read off
    // the transform itself (f(e_j) - f(0)), so that the bound follows any change to its coefficients.
    const auto f = [&](float c0, float c1, float c2) {
      const shared::BtfColor3 v = shared::BtfApplyTransform(transform, 1, shared::BtfMakeColor3(c0, c1, c2));
      return std::array<double, 3>{v.c0, v.c1, v.c2};
    };
    const std::array<double, 3> origin = f(0.0f, 0.0f, 0.0f);
    const std::array<std::array<double, 3>, 3> unit = {f(1.0f, 0.0f, 0.0f), f(0.0f, 1.0f, 0.0f), f(0.0f, 0.0f, 1.0f)};
    std::vector<double> out(3);
    for (std::size_t i = 0; i < 3; ++i) {
      out[i] = std::fabs(origin[i]);
      for (std::size_t j = 0; j < 3; ++j) out[i] += std::fabs(unit[j][i] - origin[i]) * in[j];
    }
    return out;
  }
  if (transform == BTF_TRANSFORM_LOGLUV) {
    // BtfLogLuvToRgb: luminance = exp2(256 L - 64); v' is used only above 1e-12 (else 9/19).
    const double exponent = 256.0 * in[0] - 64.0;
    const double luminance = exponent > 1000.0 ? kInfinity : std::exp2(exponent);
    const double u = std::max(in[1], 4.0 / 19.0), v = std::max(in[2], 9.0 / 19.0);
    const double perV = 1.0 / (4.0 * 1e-12);
    const double x = luminance * 9.0 * u * perV, z = luminance * (12.0 + 3.0 * u + 20.0 * v) * perV;
    const double m = std::max({x, z, luminance});
    return {(2.688025210 + 1.275210084 + 0.412815126) * m, (1.020980516 + 1.978303711 + 0.042676805) * m,
            (0.061974790 + 0.224789916 + 1.162815126) * m};
  }
  return std::vector<double>(in.size(), kInfinity);
}

class BoundsWalk {
 public:
  BoundsWalk(const format::CodeBtf& code, const std::vector<Codebook>& books)
      : nodes_(code.pipeline.nodes),
        books_(books),
        scale_(LargestScales(code, books)),
        bounds_(nodes_.size()),
        state_(nodes_.size(), kUnvisited) {}

  const std::vector<double>& Of(std::uint32_t n) {
    if (n >= nodes_.size()) throw InternalError("DecodedBounds: node out of range");
    if (state_[n] == kDone) return bounds_[n];
    if (state_[n] == kVisiting) throw InternalError("DecodedBounds: the pipeline has a cycle");
    state_[n] = kVisiting;
    bounds_[n] = Compute(n);
    state_[n] = kDone;
    finished_.push_back(n);
    return bounds_[n];
  }

  // Nodes in the order their bounds were completed: every child before its parent.
  const std::vector<std::uint32_t>& Finished() const { return finished_; }
  double Scale(std::uint32_t n) const { return scale_[n]; }

 private:
  enum State : std::uint8_t { kUnvisited, kVisiting, kDone };

  std::vector<double> Compute(std::uint32_t n) {
    const NodeLayout& node = nodes_[n];
    std::vector<double> out(node.channelCount, 0.0);
    const auto fromChild = [&](std::uint32_t child) {
      const std::vector<double>& b = Of(child);
      for (std::size_t c = 0; c < out.size(); ++c) out[c] = c < b.size() ? b[c] : Largest(b);
    };
    switch (node.type) {
      case NodeType::kMaterials:
      case NodeType::kFindOrPass:
      case NodeType::kLookup:
      case NodeType::kFindOrSplit:
        if (!node.children.empty()) fromChild(node.children[0]);
        break;
      case NodeType::kFindOrSave: {
        const Codebook& book = books_[n];
        const std::uint32_t channels = std::max<std::uint32_t>(node.channelCount, 1);
        for (std::size_t w = 0; w < book.words.size(); ++w) {
          const std::size_t column = book.columns == 0 ? 0 : w % book.columns;
          double& b = out[std::min<std::size_t>(column % channels, out.size() - 1)];
          b = std::max(b, std::fabs(static_cast<double>(WordToFloat(book.words[w]))));
        }
        break;
      }
      case NodeType::kSplitChannels: {
        std::size_t at = 0;
        for (std::uint32_t child : node.children) {
          for (double b : Of(child)) {
            if (at < out.size()) out[at++] = b;
          }
        }
        break;
      }
      case NodeType::kTransform:
        if (!node.children.empty()) {
          const std::vector<double> t = TransformBounds(node.transform, Of(node.children[0]));
          for (std::size_t c = 0; c < out.size(); ++c) out[c] = c < t.size() ? t[c] : Largest(t);
        }
        break;
    }
    for (double& b : out) b *= scale_[n];
    return out;
  }

  const std::vector<NodeLayout>& nodes_;
  const std::vector<Codebook>& books_;
  std::vector<double> scale_;
  std::vector<std::vector<double>> bounds_;
  std::vector<State> state_;
  std::vector<std::uint32_t> finished_;
};

}  // namespace

std::vector<std::vector<double>> DecodedBounds(const format::CodeBtf& code, const std::vector<Codebook>& books) {
  if (books.size() != code.pipeline.nodes.size()) throw InternalError("DecodedBounds: one codebook per node expected");
  BoundsWalk walk(code, books);
  std::vector<std::vector<double>> all(books.size());
  for (std::uint32_t n = 0; n < books.size(); ++n) all[n] = walk.Of(n);
  return all;
}

std::optional<DecodedBoundsProblem> CheckDecodedBounds(const format::CodeBtf& code,
                                                       const std::vector<Codebook>& books) {
  if (books.size() != code.pipeline.nodes.size())
    throw InternalError("CheckDecodedBounds: one codebook per node expected");
  BoundsWalk walk(code, books);
  walk.Of(0);
  // The first offender completed is the deepest on its path: where the corrupt value entered.
  for (std::uint32_t n : walk.Finished()) {
    const double largest = Largest(walk.Of(n));
    if (!(largest <= kMaxDecodedMagnitude)) {
      const NodeLayout& node = code.pipeline.nodes[n];
      const std::string scales =
          node.scaling ? fmt::format(" (its scaling coefficients reach {:.3g})", walk.Scale(n)) : "";
      return DecodedBoundsProblem{n, fmt::format("node '{}' can decode to values up to {:.3g}{}, beyond the {:.0e} an "
                                                 "evaluation keeps finite: the codebook is corrupt",
                                                 node.id, largest, scales, kMaxDecodedMagnitude)};
    }
  }
  return std::nullopt;
}

}  // namespace btf::mlvq
