// The centroid steps: each walks every texel's token tree as the reference decoder does
// (mlvq::TexelDecoder), carrying the gain of the scales above and each plane's target downwards
// and the decoded blocks upwards, and sums per parameter sum(w g t d) and sum(w g^2 d^2).
#include "compress/leaf_refinement.h"

#include "compress/texel_groups.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace btf::compress {
namespace {

// Numerators and denominators per word of one codebook (leaf values, or scale words).
struct Sums {
  std::vector<double> numerator;
  std::vector<double> denominator;
};

// Where a token's words live: the codebook (node index, or nodes + material for a root) and the
// word offset of its first word there.
struct Holder {
  std::uint32_t book = 0;
  std::uint64_t at = 0;
};

class Walker {
 public:
  // step: kLeaves sums the leaf rows, otherwise the scale words of node `scaled`'s tokens.
  Walker(const mlvq::PipelineLayout& layout, const std::uint32_t (&counts)[mlvq::kDimensions],
         std::span<const mlvq::Codebook* const> books, bool leaves, std::uint32_t scaled, std::vector<Sums>& sums)
      : layout_(layout), books_(books), leaves_(leaves), scaled_(scaled), sums_(sums) {
    for (std::uint32_t d = 0; d < mlvq::kDimensions; ++d) counts_[d] = counts[d];
    const std::uint64_t samples = mlvq::BlockSamples(counts_, 0);
    targets_.resize(layout.planes);
    decoded_.resize(layout.planes);
    for (const auto& n : layout.nodes) {
      targets_[n.plane].resize(samples * n.planeChannels);
      decoded_[n.plane].resize(samples * n.planeChannels);
    }
    // Targets are read by the leaves in the leaf step and by the scaled node in a scale step, so a
    // transform above neither need not carry them down (e.g. YCbCr below M in M's, P3's and P4's
    // steps); decoded blocks only by the scaled node, so nothing outside its subtree is decoded
    // (nothing at all in the leaf step). Together about half of the refinement's work.
    wantsTargets_.assign(layout.nodes.size(), leaves_);
    wantsDecoded_.assign(layout.nodes.size(), 0);
    if (!leaves_) Mark(0, false);
  }

  // The input texel ([sample][channel] of plane 0) and its root token (row `texel` of root `book`).
  void Texel(std::span<const float> input, std::uint32_t book, std::uint64_t texel) {
    std::copy(input.begin(), input.end(), targets_[0].begin());
    const mlvq::Codebook& root = *books_[book];
    Walk(0, root.Row(texel), {book, texel * root.columns}, 0, 1.0, 1.0);
  }
  double objective = 0;  // sum of w (t - g v)^2 over the leaves (leaf step)

 private:
  // Marks the scaled node and its ancestors as wanting targets, it and its descendants as wanting
  // decoded blocks; returns whether `index` is the scaled node or an ancestor of it.
  bool Mark(std::uint32_t index, bool belowScaled) {
    const bool scaled = index == scaled_;
    wantsDecoded_[index] = belowScaled || scaled;
    bool wants = scaled;
    for (const std::uint32_t child : layout_.nodes[index].children) wants = Mark(child, belowScaled || scaled) || wants;
    wantsTargets_[index] = wants;
    return wants;
  }
  void Walk(std::uint32_t index, std::span<const std::uint32_t> token, Holder holder, std::uint64_t offset, double gain,
            double weight) {
    if (!wantsTargets_[index] && !wantsDecoded_[index]) return;  // a branch this step does not read
    const mlvq::NodeLayout& node = layout_.nodes[index];
    const double scale = node.scaling ? static_cast<double>(mlvq::WordToFloat(token[1])) : 1.0;
    switch (node.type) {
      case mlvq::NodeType::kMaterials:
        Walk(node.children[0], token, holder, offset, gain, weight);
        return;
      case mlvq::NodeType::kFindOrPass:
      case mlvq::NodeType::kLookup: {
        const mlvq::Codebook& book = *books_[index];
        Walk(node.children[0], book.Row(token[0]), {index, std::uint64_t{token[0]} * book.columns}, offset,
             gain * scale, weight);
        break;
      }
      case mlvq::NodeType::kFindOrSplit: {
        const mlvq::Codebook& book = *books_[index];
        const auto row = book.Row(token[0]);
        const std::size_t width = layout_.nodes[node.children[0]].token.size();
        const std::uint64_t sub = mlvq::BlockSamples(counts_, node.depth + 1);
        for (std::uint32_t i = 0; i < counts_[node.depth]; ++i) {
          Walk(node.children[0], row.subspan(i * width, width),
               {index, std::uint64_t{token[0]} * book.columns + i * width}, offset + i * sub, gain * scale, weight);
        }
        break;
      }
      case mlvq::NodeType::kFindOrSave:
        Leaf(index, node, token[0], offset, gain * scale, weight);
        break;
      case mlvq::NodeType::kSplitChannels: {
        std::size_t at = 0;
        for (std::uint32_t child : node.children) {
          const std::size_t width = layout_.nodes[child].token.size();
          Walk(child, token.subspan(at, width), {holder.book, holder.at + at}, offset, gain, weight);
          at += width;
        }
        return;
      }
      case mlvq::NodeType::kTransform:
        TransformBlock(index, node, token, holder, offset, gain, weight);
        return;
    }
    // The node's block is decoded (its own scale not yet applied): the scale step's sums, then
    // the scale as the decoder applies it.
    if (!wantsDecoded_[index]) return;
    const std::uint64_t block = mlvq::BlockSamples(counts_, node.depth);
    std::vector<float>& plane = decoded_[node.plane];
    if (!leaves_ && index == scaled_ && node.scaling && weight != 0.0 && gain != 0.0) {
      const std::vector<float>& target = targets_[node.plane];
      double td = 0, dd = 0;
      for (std::uint64_t s = offset; s < offset + block; ++s) {
        for (std::uint32_t c = 0; c < node.channelCount; ++c) {
          const std::uint64_t k = s * node.planeChannels + node.channelFirst + c;
          td += static_cast<double>(target[k]) * static_cast<double>(plane[k]);
          dd += static_cast<double>(plane[k]) * static_cast<double>(plane[k]);
        }
      }
      Sums& sums = sums_[holder.book];
      sums.numerator[holder.at + 1] += weight * gain * td;
      sums.denominator[holder.at + 1] += weight * gain * gain * dd;
    }
    if (!node.scaling) return;
    const auto factor = static_cast<float>(scale);
    if (node.channelFirst == 0 && node.channelCount == node.planeChannels) {
      // The whole plane's samples back to back: one loop the compiler vectorises (a loop per
      // sample over three channels was a fifth of the refinement).
      float* from = plane.data() + offset * node.planeChannels;
      for (float* v = from; v != from + block * node.planeChannels; ++v) *v *= factor;
      return;
    }
    for (std::uint64_t s = offset; s < offset + block; ++s) {
      for (std::uint32_t c = 0; c < node.channelCount; ++c)
        plane[s * node.planeChannels + node.channelFirst + c] *= factor;
    }
  }

  void TransformBlock(std::uint32_t index, const mlvq::NodeLayout& node, std::span<const std::uint32_t> token,
                      Holder holder, std::uint64_t offset, double gain, double weight) {
    // The child's target: the forward transform of what this block must decode to before the
    // gain above is applied. A zero gain decodes to black whatever the child holds: weight 0.
    const std::uint64_t block = mlvq::BlockSamples(counts_, node.depth);
    const bool linear = node.transform != BTF_TRANSFORM_LOGLUV;
    if (!linear && leaves_) return;  // nothing below LogLuv is refined (see below)
    const double inverseGain = gain != 0.0 ? 1.0 / gain : 0.0;
    if (wantsTargets_[node.children[0]]) {
      for (std::uint64_t s = offset; s < offset + block; ++s) {
        const float* in = &targets_[node.plane][s * node.planeChannels + node.channelFirst];
        float* out = &targets_[node.outputPlane][s * node.outputChannels];
        Forward(node, in, inverseGain, out);
      }
    }
    // After LogLuv the stored values are log luminance and chromaticity: a least-squares mean of L
    // over blocks with shadows (L = 0 is 64 stops below the rest) is far from every one of them in
    // linear terms (measured on the grazing hard case: relative RMSE 0.127 -> worse). The compare
    // units judge linear luminance there (range="auto"), so those planes are left as the search made
    // them: weight 0.
    const double below = gain == 0.0 || !linear ? 0.0 : weight * gain * gain;
    Walk(node.children[0], token, holder, offset, 1.0, below);
    if (!wantsDecoded_[index]) return;  // nothing above reads this block (always so in the leaf step)
    for (std::uint64_t s = offset; s < offset + block; ++s) {
      float* target = &decoded_[node.plane][s * node.planeChannels + node.channelFirst];
      const float* in = &decoded_[node.outputPlane][s * node.outputChannels];
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        for (std::uint32_t c = 0; c < node.channelCount; ++c) target[c] = in[c];
        continue;
      }
      const auto v = shared::BtfApplyTransform(node.transform, 1, shared::BtfMakeColor3(in[0], in[1], in[2]));
      target[0] = v.c0;
      target[1] = v.c1;
      target[2] = v.c2;
    }
  }

  static void Forward(const mlvq::NodeLayout& node, const float* in, double inverseGain, float* out) {
    if (node.transform == BTF_TRANSFORM_IDENTITY) {
      for (std::uint32_t c = 0; c < node.channelCount; ++c)
        out[c] = static_cast<float>(static_cast<double>(in[c]) * inverseGain);
      return;
    }
    const auto v =
        shared::BtfApplyTransform(node.transform, 0,
                                  shared::BtfMakeColor3(static_cast<float>(static_cast<double>(in[0]) * inverseGain),
                                                        static_cast<float>(static_cast<double>(in[1]) * inverseGain),
                                                        static_cast<float>(static_cast<double>(in[2]) * inverseGain)));
    out[0] = v.c0;
    out[1] = v.c1;
    out[2] = v.c2;
  }

  void Leaf(std::uint32_t index, const mlvq::NodeLayout& node, std::uint32_t row, std::uint64_t offset, double gain,
            double weight) {
    const std::uint64_t block = mlvq::BlockSamples(counts_, node.depth);
    const mlvq::Codebook& book = *books_[index];
    const auto values = book.Row(row);
    std::vector<float>& plane = decoded_[node.plane];
    if (wantsDecoded_[index]) {
      for (std::uint64_t s = 0; s < block; ++s) {
        for (std::uint32_t c = 0; c < node.channelCount; ++c)
          plane[(offset + s) * node.planeChannels + node.channelFirst + c] =
              mlvq::WordToFloat(values[s * node.channelCount + c]);
      }
    }
    if (!leaves_ || weight == 0.0 || gain == 0.0) return;
    Sums& sums = sums_[index];
    double* numerator = &sums.numerator[std::uint64_t{row} * book.columns];
    const std::vector<float>& target = targets_[node.plane];
    for (std::uint64_t s = 0; s < block; ++s) {
      for (std::uint32_t c = 0; c < node.channelCount; ++c) {
        const double t = target[(offset + s) * node.planeChannels + node.channelFirst + c];
        numerator[s * node.channelCount + c] += weight * gain * t;
        const double e = t - gain * static_cast<double>(mlvq::WordToFloat(values[s * node.channelCount + c]));
        objective += weight * e * e;
      }
    }
    sums.denominator[std::uint64_t{row} * book.columns] += weight * gain * gain;
  }

  const mlvq::PipelineLayout& layout_;
  std::uint32_t counts_[mlvq::kDimensions] = {};
  std::span<const mlvq::Codebook* const> books_;  // nodes, then one root per material
  bool leaves_;
  std::uint32_t scaled_;
  std::vector<Sums>& sums_;
  std::vector<std::vector<float>> targets_;  // per plane: what the texel must decode to there
  std::vector<std::vector<float>> decoded_;  // per plane: what it decodes to
  std::vector<char> wantsTargets_;           // per node: whether it or a node below it reads targets
  std::vector<char> wantsDecoded_;           // per node: whether its decoded block is read
};

// The fields of a holder's rows: a node's entry, or for a root the token of the root's child.
const std::vector<mlvq::Field>& RowFields(const mlvq::PipelineLayout& layout, std::size_t book) {
  return book < layout.nodes.size() ? layout.nodes[book].entry : layout.nodes[0].entry;
}

// Whether column `column` of a holder's rows is a scale word of node `scaled`'s tokens.
bool IsScaleWord(std::uint32_t scaled, const std::vector<mlvq::Field>& fields, std::size_t column) {
  const mlvq::Field& f = fields[column % fields.size()];
  return f.kind == mlvq::FieldKind::kScale && f.node == scaled;
}

bool HoldsScalesOf(std::uint32_t scaled, const std::vector<mlvq::Field>& fields) {
  for (std::size_t c = 0; c < fields.size(); ++c) {
    if (IsScaleWord(scaled, fields, c)) return true;
  }
  return false;
}

// One pass over every input: sums for the leaves, or for node `scaled`'s scale words. The texels
// in kTexelGroups groups on the process's threads, each group with sums of its own, added in group
// order (texel_groups.h): the refined codebooks do not depend on the thread count.
std::vector<Sums> Accumulate(const mlvq::PipelineLayout& layout, const std::uint32_t (&counts)[mlvq::kDimensions],
                             std::span<const RefinementInput> inputs, std::span<const mlvq::Codebook* const> books,
                             bool leaves, std::uint32_t scaled, double& objective) {
  const auto emptySums = [&] {
    std::vector<Sums> sums(books.size());
    for (std::size_t b = 0; b < books.size(); ++b) {
      if (!books[b]) continue;
      const bool wanted = leaves ? (b < layout.nodes.size() && layout.nodes[b].type == mlvq::NodeType::kFindOrSave)
                                 : HoldsScalesOf(scaled, RowFields(layout, b));
      if (!wanted) continue;
      sums[b].numerator.assign(books[b]->words.size(), 0.0);
      sums[b].denominator.assign(books[b]->words.size(), 0.0);
    }
    return sums;
  };
  std::vector<std::vector<Sums>> groupSums(kTexelGroups);
  std::vector<double> groupObjective(kTexelGroups, 0.0);
  for (std::size_t m = 0; m < inputs.size(); ++m) {
    const RefinementInput& in = inputs[m];
    SharedTexelReader reader(*in.reader, in.held);
    const std::uint64_t texels = reader.Header().material.TexelCount();
    if (in.root->Rows() != texels) throw InternalError("RefineCodebooks: one root token per texel");
    const auto root = static_cast<std::uint32_t>(layout.nodes.size() + m);
    ForTexelGroups([&](std::size_t firstGroup, std::size_t lastGroup) {
      for (std::size_t g = firstGroup; g < lastGroup; ++g) {
        if (groupSums[g].empty()) groupSums[g] = emptySums();
        Walker walker(layout, counts, books, leaves, scaled, groupSums[g]);
        reader.Visit(TexelGroup(texels, g),
                     [&](std::uint64_t t, std::span<const float> texel) { walker.Texel(texel, root, t); });
        groupObjective[g] += walker.objective;
      }
    });
  }
  std::vector<Sums> sums = std::move(groupSums[0]);
  objective = groupObjective[0];
  for (std::size_t g = 1; g < kTexelGroups; ++g) {
    for (std::size_t b = 0; b < sums.size(); ++b) {
      for (std::size_t w = 0; w < sums[b].numerator.size(); ++w) {
        sums[b].numerator[w] += groupSums[g][b].numerator[w];
        sums[b].denominator[w] += groupSums[g][b].denominator[w];
      }
    }
    groupSums[g].clear();
    objective += groupObjective[g];
  }
  return sums;
}

}  // namespace

RefinementResult RefineCodebooks(const mlvq::PipelineLayout& layout, const std::uint32_t (&counts)[mlvq::kDimensions],
                                 std::span<const RefinementInput> inputs, std::span<const mlvq::Codebook* const> books,
                                 RefineMode mode) {
  RefinementResult result;
  if (mode == RefineMode::kOff) return result;
  for (const auto& node : layout.nodes) {
    if (node.HasSymmetry()) return result;
  }
  const std::size_t nodes = layout.nodes.size();
  if (books.size() != nodes) throw InternalError("RefineCodebooks: one codebook per node");
  // Working copies of every codebook a step changes; `current` is what the walks read.
  std::vector<mlvq::Codebook> work(nodes + inputs.size());
  std::vector<const mlvq::Codebook*> current(nodes + inputs.size(), nullptr);
  for (std::size_t i = 1; i < nodes; ++i) current[i] = books[i];
  for (std::size_t m = 0; m < inputs.size(); ++m) current[nodes + m] = inputs[m].root;
  const auto writable = [&](std::size_t b) -> mlvq::Codebook& {
    if (current[b] != &work[b]) {
      work[b] = *current[b];
      current[b] = &work[b];
    }
    return work[b];
  };

  // Step 1: the leaf rows.
  {
    RefinementStep step{"leaves"};
    std::vector<Sums> sums = Accumulate(layout, counts, inputs, current, true, 0, step.objectiveBefore);
    for (std::size_t i = 0; i < nodes; ++i) {
      if (layout.nodes[i].type != mlvq::NodeType::kFindOrSave) continue;
      mlvq::Codebook& book = writable(i);
      for (std::uint64_t r = 0; r < book.Rows(); ++r) {
        const double d = sums[i].denominator[r * book.columns];
        // Rows nothing decodes to, or only through vanishing gains, keep their values: no data
        // says what they should be, and dividing by ~0 would be noise (or NaN).
        if (!(d > 1e-30)) {
          ++step.unused;
          continue;
        }
        ++step.refined;
        for (std::uint32_t c = 0; c < book.columns; ++c) {
          const double v = sums[i].numerator[r * book.columns + c] / d;
          if (std::isfinite(v)) book.words[r * book.columns + c] = mlvq::FloatToWord(static_cast<float>(v));
        }
      }
    }
    result.steps.push_back(step);
  }

  // Step 2: the scales, deepest scaled node first (its gains multiply everything above it less).
  if (mode == RefineMode::kLeavesAndScales) {
    std::vector<std::uint32_t> scaled;
    for (std::uint32_t i = 1; i < nodes; ++i) {
      if (layout.nodes[i].scaling) scaled.push_back(i);
    }
    std::stable_sort(scaled.begin(), scaled.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return layout.nodes[a].depth > layout.nodes[b].depth; });
    for (std::uint32_t node : scaled) {
      RefinementStep step{fmt::format("scales of {}", layout.nodes[node].id)};
      double unusedObjective = 0;
      std::vector<Sums> sums = Accumulate(layout, counts, inputs, current, false, node, unusedObjective);
      for (std::size_t b = 0; b < current.size(); ++b) {
        if (!current[b] || sums[b].denominator.empty()) continue;
        const std::vector<mlvq::Field>& fields = RowFields(layout, b);
        mlvq::Codebook& book = writable(b);
        for (std::size_t w = 0; w < book.words.size(); ++w) {
          if (!IsScaleWord(node, fields, w % book.columns)) continue;
          const double d = sums[b].denominator[w];
          if (!(d > 1e-30)) {
            ++step.unused;
            continue;
          }
          const double s = std::max(0.0, sums[b].numerator[w] / d);
          if (!std::isfinite(s)) continue;
          book.words[w] = mlvq::FloatToWord(static_cast<float>(s));
          ++step.refined;
        }
      }
      result.steps.push_back(step);
    }
  }

  result.books.resize(nodes);
  for (std::size_t i = 1; i < nodes; ++i) {
    if (current[i] == &work[i]) result.books[i] = std::move(work[i]);
  }
  result.roots.resize(inputs.size());
  for (std::size_t m = 0; m < inputs.size(); ++m) {
    if (current[nodes + m] == &work[nodes + m]) result.roots[m] = std::move(work[nodes + m]);
  }
  result.applied = true;
  return result;
}

}  // namespace btf::compress
