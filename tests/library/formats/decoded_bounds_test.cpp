// The load-time bound on decoded magnitudes (mlvq/decoded_bounds.h): it holds for every value the
// golden codeBTFs decode to, and a codeBTF whose finite values or scales would overflow an
// evaluation (written with valid checksums) is refused naming the node (found by fuzz_code_btf:
// a stored 4.7e37 interpolated with a zero weight gave the NaN the Evaluator returned).
#include "btfcut/mlvq/decoded_bounds.h"
#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf {
namespace {

const std::string kGolden = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/";

std::uint32_t NodeNamed(const format::CodeBtf& code, const std::string& id) {
  for (std::uint32_t n = 0; n < code.pipeline.nodes.size(); ++n) {
    if (code.pipeline.nodes[n].id == id) return n;
  }
  ADD_FAILURE() << "no node " << id;
  return 0;
}

// `code` with node n's codebook replaced by `book` (stored raw, so the value is kept exactly).
format::CodeBtf WithCodebook(format::CodeBtf code, std::uint32_t n, const mlvq::Codebook& book) {
  mlvq::PackOptions raw;
  raw.quantizeFloats = false;
  for (auto& s : code.codebooks) {
    if (s.node == n) s.codebook = mlvq::Pack(book, code.pipeline.nodes[n], raw);
  }
  return code;
}

std::string RefusalOf(const std::string& path) {
  const format::CodeBtf code = format::ReadCodeBtf(path);  // the header and checksums are fine
  try {
    format::UnpackCodebooks(path, code);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(DecodedBounds, EveryDecodedValueOfTheGoldenFilesLiesWithinTheBound) {
  for (const char* name : {"ldr_hfm10.codeBTF", "hdr_hfm10.codeBTF"}) {
    SCOPED_TRACE(name);
    const format::CodeBtf code = format::ReadCodeBtf(kGolden + name);
    const auto books = format::UnpackCodebooks(kGolden + name, code);
    const auto bounds = mlvq::DecodedBounds(code, books);
    ASSERT_EQ(bounds[0].size(), code.material.Channels());
    mlvq::TexelDecoder decoder(code, kGolden + name);
    const std::vector<float> values = decoder.DecodeAllTexels();
    const std::size_t channels = code.material.Channels();
    std::vector<double> largest(channels, 0.0);
    for (std::size_t i = 0; i < values.size(); ++i) {
      largest[i % channels] = std::max(largest[i % channels], std::fabs(static_cast<double>(values[i])));
    }
    for (std::size_t c = 0; c < channels; ++c) {
      // A bound, so never below what decodes (1e-6 relative: the decoder works in float).
      EXPECT_GE(bounds[0][c] * (1 + 1e-6), largest[c]) << "channel " << c;
      EXPECT_GT(largest[c], 0.0);
      EXPECT_LT(bounds[0][c], mlvq::kMaxDecodedMagnitude);
    }
    EXPECT_FALSE(mlvq::CheckDecodedBounds(code, books).has_value());
  }
}

TEST(DecodedBounds, AHugeStoredValueIsRefusedNamingItsNode) {
  test::TempDir dir;
  const std::string golden = kGolden + "ldr_hfm10.codeBTF";
  const format::CodeBtf code = format::ReadCodeBtf(golden);
  auto books = format::UnpackCodebooks(golden, code);
  const std::uint32_t leaf = NodeNamed(code, "I1");
  ASSERT_EQ(code.pipeline.nodes[leaf].type, mlvq::NodeType::kFindOrSave);
  // Finite (the per-value check lets it through) but 1e8 of them would not be.
  books[leaf].words[3] = mlvq::FloatToWord(4.7e37f);
  const std::string path = dir.File("huge_value.codeBTF");
  format::WriteCodeBtf(path, WithCodebook(code, leaf, books[leaf]));
  const std::string why = RefusalOf(path);
  EXPECT_NE(why.find("codebook of node 'I1'"), std::string::npos) << why;
  EXPECT_NE(why.find("up to 4.7e+37"), std::string::npos) << why;
  EXPECT_THROW(mlvq::TexelDecoder(format::ReadCodeBtf(path), path), DataError);
}

TEST(DecodedBounds, ScalesMultiplyAlongTheChainAndOnlyTheirProductIsRefused) {
  test::TempDir dir;
  const std::string golden = kGolden + "hdr_hfm10.codeBTF";
  const format::CodeBtf code = format::ReadCodeBtf(golden);
  const auto books = format::UnpackCodebooks(golden, code);
  // Materials' rows carry P4's token: [index, scale]; P4's rows carry P3's tokens.
  const std::uint32_t p4 = NodeNamed(code, "P4"), p3 = NodeNamed(code, "P3");
  ASSERT_TRUE(code.pipeline.nodes[p4].scaling && code.pipeline.nodes[p3].scaling);
  const auto setScales = [&](std::uint32_t holder, std::uint32_t scaled, float value) {
    mlvq::Codebook b = books[holder];
    const auto& entry = code.pipeline.nodes[holder].entry;
    for (std::uint64_t r = 0; r < b.Rows(); ++r) {
      for (std::size_t c = 0; c < entry.size(); ++c) {
        if (entry[c].kind == mlvq::FieldKind::kScale && entry[c].node == scaled)
          b.words[r * entry.size() + c] = mlvq::FloatToWord(value);
      }
    }
    return b;
  };
  // 1e14 on P3's tokens alone: large, but the values stay far below the limit.
  format::CodeBtf once = WithCodebook(code, p4, setScales(p4, p3, 1e14f));
  const std::string fine = dir.File("scaled_once.codeBTF");
  format::WriteCodeBtf(fine, once);
  EXPECT_EQ(RefusalOf(fine), "");
  // The same on P4's tokens too: 1e28 times values near 1 passes 1e30 only through the product.
  const std::string both = dir.File("scaled_twice.codeBTF");
  format::WriteCodeBtf(both, WithCodebook(once, 0, setScales(0, p4, 1e14f)));
  const std::string why = RefusalOf(both);
  EXPECT_NE(why.find("codebook of node 'P4'"), std::string::npos) << why;
  EXPECT_NE(why.find("scaling coefficients reach 1e+14"), std::string::npos) << why;
}

}  // namespace
}  // namespace btf
