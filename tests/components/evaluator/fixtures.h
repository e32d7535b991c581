// Shared helpers of the Evaluator tests: codeBTFs made by the real compressor from the synthetic
// onionBTFs of tests/core/compressor, cached per process (compression and PoCL builds are slow).
#pragma once

#include "btfcut/evaluator.h"
#include "btfcut/formats/code_btf.h"
#include "core/compressor/test_data.h"

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace btf::test {

inline constexpr std::uint32_t kEvalCounts[4] = {4, 3, 5, 5};

struct Compressed {
  std::string onionPath, codePath;
  SyntheticOnion onion;
};

// Compresses a synthetic size x size onionBTF with `pipeline` (a <Pipeline> element) in one stage
// on the CPU backend; `key` names the files in a per-process folder that outlives the tests.
const Compressed& CompressedFile(const std::string& key, const std::string& pipeline, std::uint32_t size = 8,
                                 std::uint32_t channels = 3, bool hdr = false, const std::string& extraBody = {});

// The pipelines of the issue: default/validation (thesis Fig. 7.1) and the four split layouts
// (luminance and chrominance separated after 0, 1, 2 or 3 FindOrSplit levels).
std::string SplitLayoutPipeline(int splitsBeforeSeparation);

// The query hitting sample (texel tx, ty; thetaV a, phiV e, alpha al, beta b) exactly.
eval::Query SampleQuery(const format::CodeBtf& code, std::uint32_t tx, std::uint32_t ty, std::uint32_t a,
                        std::uint32_t e, std::uint32_t al, std::uint32_t b);

// The OpenCL path against the C++ path on PoCL at `q` (gtest expectations). Stated tolerance:
// 1e-5 absolute + 1e-4 relative (built-in atan2/sin/cos of OpenCL C may differ by a few ulp,
// LogLuv's exp2 amplifies); nearest may flip at exact ties of a coordinate between two samples:
// at most 0.1 % of values.
void ExpectPathsAgree(eval::Material& m, const std::vector<eval::Query>& q, eval::Interpolation mode, eval::Wrap wrap,
                      bool cartesian);

// The OpenCL kernels built for 1 query per work-item (the GPU form, every node function inlined),
// and for kCpuQueriesPerWorkItem (calls and loops over the queries) on `path`: every mode, the
// spherical, Cartesian and image kernels, at counts that are not a multiple of it and below it. Tolerance none: the
// same float operations on each query in the same order (no contraction), only their grouping differs, so the floats
// must be equal bit for bit.
void ExpectQueriesPerWorkItemGiveTheSameBits(const std::string& path);

// The batched C++ path against the one-query reference (Options::cpuReferencePath) on `path`:
// every mode, wrap and input form, `count` random queries on 2 threads against 1 (so that batches
// end short of 64 and thread chunks split them). Tolerance none: the same float operations in the
// same order (the build enables no FMA contraction), so the floats must be equal bit for bit.
void ExpectBatchedPathEqualsReference(const std::string& path, std::size_t count = 10007, std::uint32_t seed = 7);
// The same for these queries (spherical, and each converted to Cartesian); also that no value is NaN.
void ExpectBatchedPathEqualsReference(const std::string& path, const std::vector<eval::Query>& spherical,
                                      const std::vector<eval::CartesianQuery>& cartesian);
// The decode reference's two operations agree: mlvq::PointDecoder at the taps of every grid sample
// of every texel (weights 0, in every interpolation mode) gives mlvq::TexelDecoder's value for it,
// exactly. Returns the number of values compared.
std::uint64_t ExpectPointDecoderEqualsTexelDecoder(const std::string& path);

std::vector<eval::Query> RandomQueries(std::size_t n, std::uint32_t seed, float spread = 1.0f);
std::vector<eval::CartesianQuery> ToCartesian(const std::vector<eval::Query>& q);

// |a - b| <= absolute + relative * |b| for every element; returns the number of violations
// and the worst relative error seen.
struct Comparison {
  std::size_t violations = 0;
  double worst = 0;
};
Comparison Compare(const std::vector<float>& a, const std::vector<float>& b, double absolute, double relative);

}  // namespace btf::test
