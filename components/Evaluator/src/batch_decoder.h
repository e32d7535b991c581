// The fast C++ path: a batch of queries walks the pipeline together, one visit of the tree at a
// time. The visits an evaluation makes depend only on the pipeline and the interpolation mode
// (4D on the bundled pipeline: Materials, P4, 2 P3, 4 M, ... 16 leaves), so they are planned once
// at load; every visit then runs as a loop over the batch. Token loads of different queries are
// independent and in flight together, and each visit prefetches the rows its children read, so a
// random batch waits on the memory once per level rather than once per row (docs/evaluator.md,
// "The limit"). Same taps, operations and order as mlvq::PointDecoder, the one-query decode reference: the
// results are equal bit for bit (tests/components/evaluator/batch_decoder_test.cpp).
#pragma once

#include "model.h"

#include <array>
#include <cstdint>
#include <vector>

namespace btf::eval {

class BatchDecoder {
 public:
  static constexpr std::size_t kBatch = 64;

  // interpolation: BTF_INTERP_*; the plan is made for that mode only.
  BatchDecoder(const Model& model, int interpolation);

  // Per-thread working memory of Evaluate (allocate once, reuse for every batch).
  struct Scratch {
    std::vector<const std::uint32_t*> tokens;  // visit-major: kBatch token pointers per visit
    std::vector<const std::uint32_t*> rows;    // visit-major: the row of its codebook each token selects
    std::vector<Coords> coords;                // slot-major: kBatch coordinates per slot
    std::vector<float> values;                 // per visit: its channels x kBatch, channel-major
  };
  Scratch MakeScratch() const;

  // Where the next batch's coordinates go (kBatch of them; the root's slot, written in place).
  static Coords* Queries(Scratch& scratch) { return scratch.coords.data(); }
  // The first n <= kBatch queries of Queries(scratch); out: n x channels floats, query-major.
  void Evaluate(std::size_t n, float* out, Scratch& scratch) const;

 private:
  // How a visit finds its token (the words its node's decoding starts from).
  enum class Source : std::uint8_t {
    kNone,    // the root: Materials has no token
    kTexel,   // Materials' row of texel corner `tap` (0: x0 y0, 1: x1 y0, 2: x0 y1, 3: x1 y1)
    kRow,     // FindOrPass / Lookup parent: the parent's whole row
    kSplit,   // FindOrSplit parent: the child token at the parent's lower (tap 0) or upper tap
    kOffset,  // SplitChannels parent: the parent's token from word `offset` on
    kSame,    // Transform parent: the parent's token
  };
  struct Visit {
    std::uint32_t node = 0;
    std::int32_t parent = -1;
    Source source = Source::kNone;
    std::uint32_t tap = 0;
    std::uint32_t offset = 0;
    std::uint32_t slot = 0;               // coordinates slot (a node with symmetry maps its parent's)
    int mode = 0;                         // BTF_INTERP_* of this visit (nearest below a LogLuv blend)
    bool corner = false;                  // a LogLuv Transform's child at corner `tap` (mlvq::CornerTaps)
    std::uint32_t value = 0;              // first float of its value block in Scratch::values
    std::vector<std::uint32_t> children;  // visit indices, in the reference's order
  };

  // valueAt >= 0: the visit writes its values there (its parent's block), else into a block of its own.
  // mode: the interpolation of this subtree; corner: the visit reads its parent's taps collapsed
  // onto corner `tap` of the dimensions below the parent (a LogLuv Transform's blend).
  std::uint32_t Plan(std::uint32_t node, std::int32_t parent, Source source, std::uint32_t tap, std::uint32_t offset,
                     std::int64_t valueAt, int mode, bool corner = false);
  void FindTokens(const Visit& v, std::uint32_t index, std::size_t n, Scratch& s) const;
  void Combine(const Visit& v, std::uint32_t index, std::size_t n, Scratch& s) const;
  void LeafValues(const Visit& v, std::uint32_t index, std::size_t n, Scratch& s) const;

  const Model& model_;
  std::vector<Visit> visits_;  // pre-order: every parent before its children
  std::uint32_t slots_ = 1;
  std::uint32_t valueFloats_ = 0;
};

}  // namespace btf::eval
