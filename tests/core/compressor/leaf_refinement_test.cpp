// The refinement (compress/leaf_refinement.h): least-squares leaf rows and scales for the tokens as
// they are, so the decoded file gets closer to the input, each step helps, the indices (hence the
// file's structure and size) stay, and the result is deterministic.
#include "compress/compressor.h"

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

compress::CompressionResult CompressWith(const test::TempDir& dir, const char* refine, const std::string& output,
                                         const std::string& pipeline) {
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File(output)};
  const std::string body =
      pipeline + "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>" +
      fmt::format("<CodeBTF><Options refine=\"{}\"/></CodeBTF>", refine);
  const auto doc = test::CompressorDocument(body, args);
  compress::CpuBackend cpu;
  return compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
}

// The index words of every codebook: what the refinement must leave as it is.
std::vector<std::vector<std::uint32_t>> Indices(const format::CodeBtf& code, const std::vector<mlvq::Codebook>& books) {
  std::vector<std::vector<std::uint32_t>> out(books.size());
  for (std::size_t i = 0; i < books.size(); ++i) {
    const auto& fields = code.pipeline.nodes[i].entry;
    for (std::size_t w = 0; w < books[i].words.size() && !fields.empty(); ++w) {
      if (fields[w % books[i].columns].kind == mlvq::FieldKind::kIndex) out[i].push_back(books[i].words[w]);
    }
  }
  return out;
}

TEST(LeafRefinement, LowersTheErrorAndKeepsEveryIndex) {
  test::TempDir dir;
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, kCounts);
  // A loose threshold: many blocks share rows, so the first-match rows are far from their users.
  const std::string pipeline = test::BlockHfm10Pipeline(0.85);
  const auto plain = CompressWith(dir, "off", "plain.codeBTF", pipeline);
  const auto leaves = CompressWith(dir, "leaves", "leaves.codeBTF", pipeline);
  const auto all = CompressWith(dir, "all", "all.codeBTF", pipeline);
  ASSERT_TRUE(leaves.refinement.applied);
  ASSERT_TRUE(all.refinement.applied);
  ASSERT_EQ(leaves.refinement.steps.size(), 1u);
  EXPECT_GT(leaves.refinement.steps[0].refined, 0u);
  // leaves, then the scales of P1, M, P3, P4 (deepest first)
  ASSERT_EQ(all.refinement.steps.size(), 5u);
  for (const auto& step : all.refinement.steps) EXPECT_GT(step.refined, 0u) << step.what;
  // Each step is least squares for its parameters, so the error can only fall; the bounds ask for
  // a clear gain of each (5 %, far above what 8-bit quantisation of the new values takes back).
  EXPECT_LT(leaves.relativeRmse, 0.95 * plain.relativeRmse) << plain.relativeRmse << " -> " << leaves.relativeRmse;
  EXPECT_LT(all.relativeRmse, 0.95 * leaves.relativeRmse) << leaves.relativeRmse << " -> " << all.relativeRmse;
  // The indices stay: every codebook keeps its rows and its index words.
  const format::CodeBtf a = format::ReadCodeBtf(dir.File("plain.codeBTF"));
  const format::CodeBtf b = format::ReadCodeBtf(dir.File("all.codeBTF"));
  const auto booksA = format::UnpackCodebooks(dir.File("plain.codeBTF"), a);
  const auto booksB = format::UnpackCodebooks(dir.File("all.codeBTF"), b);
  ASSERT_EQ(booksA.size(), booksB.size());
  for (std::size_t i = 0; i < booksA.size(); ++i)
    EXPECT_EQ(booksA[i].Rows(), booksB[i].Rows()) << a.pipeline.nodes[i].id;
  EXPECT_EQ(Indices(a, booksA), Indices(b, booksB));
  // Same structure, same value bits: the size moves only where a column group's Huffman code
  // changes (refined scales spread wider than first-match ones: 2,804 -> 2,850 bytes measured on
  // this tiny file, 0.02 % on a 64 x 64 material); 3 % catches a structural change.
  EXPECT_NEAR(static_cast<double>(all.codeBtfBytes), static_cast<double>(plain.codeBtfBytes),
              0.03 * static_cast<double>(plain.codeBtfBytes));
}

TEST(LeafRefinement, IsDeterministic) {
  test::TempDir dir;
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, kCounts);
  const std::string pipeline = test::BlockHfm10Pipeline(0.85);
  CompressWith(dir, "all", "a.codeBTF", pipeline);
  CompressWith(dir, "all", "b.codeBTF", pipeline);
  EXPECT_EQ(test::Slurp(dir.File("a.codeBTF")), test::Slurp(dir.File("b.codeBTF")));
}

}  // namespace
}  // namespace btf
