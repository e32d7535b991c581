// codeBTF: write/read round trip, every truncated prefix and every flipped byte fails cleanly,
// packing is exact for indices and within half a step for quantized floats, bad layouts rejected.
#include "btfcut/formats/code_btf.h"

#include "compress/compressor.h"
#include "btfcut/errors.h"
#include "btfcut/mlvq/texel_decoder.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace btf {
namespace {

std::vector<char> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void WriteBytes(const std::string& path, const std::vector<char>& bytes, std::size_t count) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(count));
}

// A small real codeBTF (the hfm10 pipeline on 4x4 texels, 2x2x3x3).
std::string MakeCodeBtf(const test::TempDir& dir, bool optimize) {
  const std::uint32_t counts[4] = {2, 2, 3, 3};
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 4, 4, counts);
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  const auto doc = test::CompressorDocument(
      test::Hfm10Pipeline(0.95) + "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>" +
          fmt::format("<CodeBTF><Options optimizeCodebooks=\"{}\"/></CodeBTF>", optimize ? "true" : "false"),
      args);
  compress::CpuBackend cpu;
  compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
  return dir.File("out.codeBTF");
}

TEST(CodeBtf, RoundTripIsExactAndRewritesTheSameBytes) {
  test::TempDir dir;
  for (bool optimize : {false, true}) {
    const std::string path = MakeCodeBtf(dir, optimize);
    const format::CodeBtf code = format::ReadCodeBtf(path);
    EXPECT_EQ(code.material.width, 4u);
    EXPECT_EQ(code.pipeline.nodes.size(), 10u);  // Materials + the 9 configured nodes
    EXPECT_EQ(code.codebooks.size(), 8u);        // all but SplitChannels and Transform
    EXPECT_EQ(format::CodeBtfFileBytes(code), std::filesystem::file_size(path));
    format::WriteCodeBtf(dir.File("again.codeBTF"), code);
    EXPECT_EQ(ReadBytes(path), ReadBytes(dir.File("again.codeBTF")));
    EXPECT_EQ(format::ReadCodeBtf(dir.File("again.codeBTF")), code);
    EXPECT_NO_THROW(format::UnpackCodebooks(path, code));
  }
}

TEST(CodeBtf, EveryTruncatedPrefixFailsCleanly) {
  test::TempDir dir;
  const std::string path = MakeCodeBtf(dir, true);
  const std::vector<char> bytes = ReadBytes(path);
  const std::string cut = dir.File("cut.codeBTF");
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    WriteBytes(cut, bytes, n);
    EXPECT_THROW(format::ReadCodeBtf(cut), Error) << "prefix of " << n << " of " << bytes.size() << " bytes";
  }
  WriteBytes(cut, bytes, bytes.size());
  EXPECT_NO_THROW(format::ReadCodeBtf(cut));
}

TEST(CodeBtf, EveryFlippedByteFailsCleanly) {
  test::TempDir dir;
  const std::string path = MakeCodeBtf(dir, true);
  std::vector<char> bytes = ReadBytes(path);
  const std::string bad = dir.File("bad.codeBTF");
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<char>(bytes[i] ^ 0x5A);
    WriteBytes(bad, bytes, bytes.size());
    EXPECT_THROW(format::ReadCodeBtf(bad), Error) << "byte " << i;
    bytes[i] = static_cast<char>(bytes[i] ^ 0x5A);
  }
  bytes.push_back('x');  // a trailing byte
  WriteBytes(bad, bytes, bytes.size());
  EXPECT_THROW(format::ReadCodeBtf(bad), DataError);
}

TEST(CodeBtf, PackingIsExactForIndicesAndWithinHalfAStepForFloats) {
  mlvq::NodeLayout node;
  node.type = mlvq::NodeType::kFindOrSplit;
  node.entry = {{mlvq::FieldKind::kIndex, 2}, {mlvq::FieldKind::kScale, 2}, {mlvq::FieldKind::kIndex, 2}, {mlvq::FieldKind::kScale, 2}};
  mlvq::Codebook book;
  book.columns = 4;
  std::mt19937 random(7);
  std::uniform_int_distribution<std::uint32_t> index(100, 1123);
  std::uniform_real_distribution<float> scale(0.25f, 4.0f);
  for (int r = 0; r < 50; ++r) {
    for (int c = 0; c < 2; ++c) {
      book.words.push_back(index(random));
      book.words.push_back(mlvq::FloatToWord(scale(random)));
    }
  }
  mlvq::PackOptions raw;
  raw.quantizeFloats = raw.packIndices = false;
  EXPECT_EQ(mlvq::Unpack(mlvq::Pack(book, node, raw)), book);
  const mlvq::PackedCodebook packed = mlvq::Pack(book, node, {});
  ASSERT_EQ(packed.groups.size(), 2u);  // index columns together, scale columns together
  EXPECT_EQ(packed.groups[0].bits, 10);  // 1023 distinct steps above the minimum 100
  EXPECT_EQ(packed.groups[1].bits, 8);
  EXPECT_EQ(packed.bits.size(), (50u * (2 * 10 + 2 * 8) + 7) / 8);
  const mlvq::Codebook back = mlvq::Unpack(packed);
  const float step = (packed.groups[1].maximum - packed.groups[1].minimum) / 255.0f;
  for (std::size_t i = 0; i < book.words.size(); ++i) {
    if (i % 2 == 0) {
      EXPECT_EQ(back.words[i], book.words[i]);
    } else {
      EXPECT_NEAR(mlvq::WordToFloat(back.words[i]), mlvq::WordToFloat(book.words[i]), step * 0.5f + 1e-6f);
    }
  }
}

TEST(CodeBtf, ConstantAndEmptyCodebooksPack) {
  mlvq::NodeLayout node;
  node.type = mlvq::NodeType::kFindOrSave;
  node.entry = {{mlvq::FieldKind::kValue, 0}};
  mlvq::Codebook book{1, {mlvq::FloatToWord(0.5f), mlvq::FloatToWord(0.5f)}};
  const auto packed = mlvq::Pack(book, node, {});
  EXPECT_EQ(packed.groups[0].bits, 0);  // constant: no bits at all
  EXPECT_TRUE(packed.bits.empty());
  EXPECT_EQ(mlvq::Unpack(packed), book);
  mlvq::Codebook empty{1, {}};
  EXPECT_EQ(mlvq::Unpack(mlvq::Pack(empty, node, {})).Rows(), 0u);
}

TEST(CodeBtf, InconsistentLayoutsAreRejected) {
  test::TempDir dir;
  format::CodeBtf code = format::ReadCodeBtf(MakeCodeBtf(dir, false));
  std::uint32_t counts[4];
  code.Counts(counts);
  auto broken = code.pipeline;
  broken.nodes[1].children[0] = 1;  // a cycle
  EXPECT_THROW(mlvq::ValidatePipelineLayout("x", broken, counts, 3), DataError);
  broken = code.pipeline;
  broken.nodes[1].depth = 2;  // a region that contradicts the structure
  EXPECT_THROW(mlvq::ValidatePipelineLayout("x", broken, counts, 3), DataError);
  EXPECT_NO_THROW(mlvq::ValidatePipelineLayout("x", code.pipeline, counts, 3));
  EXPECT_THROW(mlvq::ValidatePipelineLayout("x", code.pipeline, counts, 4), DataError);  // channel count
}

}  // namespace
}  // namespace btf
