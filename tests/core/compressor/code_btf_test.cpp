// codeBTF: write/read round trip, every truncated prefix and every flipped byte fails cleanly,
// packing is exact for indices and within half a step for quantized floats, bad layouts rejected.
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "compress/compressor.h"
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
std::string MakeCodeBtf(const test::TempDir& dir, bool optimize, const std::string& huffman = "auto") {
  const std::uint32_t counts[4] = {2, 2, 3, 3};
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 4, 4, counts);
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  const auto doc = test::CompressorDocument(
      test::Hfm10Pipeline(0.95) +
          "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>" +
          fmt::format("<CodeBTF><Options optimizeCodebooks=\"{}\" huffman=\"{}\"/></CodeBTF>",
                      optimize ? "true" : "false", huffman),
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
  for (const char* huffman : {"auto", "always"}) {
    const std::string path = MakeCodeBtf(dir, true, huffman);
    const std::vector<char> bytes = ReadBytes(path);
    const std::string cut = dir.File("cut.codeBTF");
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      WriteBytes(cut, bytes, n);
      EXPECT_THROW(format::ReadCodeBtf(cut), Error) << "prefix of " << n << " of " << bytes.size() << " bytes";
    }
    WriteBytes(cut, bytes, bytes.size());
    EXPECT_NO_THROW(format::UnpackCodebooks(cut, format::ReadCodeBtf(cut)));
  }
}

TEST(CodeBtf, EveryFlippedByteFailsCleanly) {
  test::TempDir dir;
  for (const char* huffman : {"auto", "always"}) {
    const std::string path = MakeCodeBtf(dir, true, huffman);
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
}

TEST(CodeBtf, PackingIsExactForIndicesAndWithinHalfAStepForFloats) {
  mlvq::NodeLayout node;
  node.type = mlvq::NodeType::kFindOrSplit;
  node.entry = {{mlvq::FieldKind::kIndex, 2},
                {mlvq::FieldKind::kScale, 2},
                {mlvq::FieldKind::kIndex, 2},
                {mlvq::FieldKind::kScale, 2}};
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
  ASSERT_EQ(packed.groups.size(), 2u);   // index columns together, scale columns together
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

TEST(Huffman, LengthsAreOptimalForAKnownDistribution) {
  // Counts 1, 1, 2, 4: the textbook tree has depths 3, 3, 2, 1 (a complete prefix code).
  const auto table = mlvq::HuffmanLengths({{7, 1}, {3, 1}, {9, 2}, {4, 4}, {5, 0}});
  ASSERT_EQ(table.size(), 4u);  // the zero count is left out
  EXPECT_EQ(table[0], (mlvq::HuffmanCode{3, 3}));
  EXPECT_EQ(table[1], (mlvq::HuffmanCode{4, 1}));
  EXPECT_EQ(table[2], (mlvq::HuffmanCode{7, 3}));
  EXPECT_EQ(table[3], (mlvq::HuffmanCode{9, 2}));
  EXPECT_FALSE(mlvq::CheckHuffmanTable(table));
  // Canonical: length 1 -> 0, length 2 -> 10, length 3 -> 110, 111 in symbol order.
  mlvq::HuffmanCoder coder(table);
  EXPECT_EQ(coder.Code(4), (std::pair<std::uint32_t, std::uint32_t>{0b0, 1}));
  EXPECT_EQ(coder.Code(9), (std::pair<std::uint32_t, std::uint32_t>{0b10, 2}));
  EXPECT_EQ(coder.Code(3), (std::pair<std::uint32_t, std::uint32_t>{0b110, 3}));
  EXPECT_EQ(coder.Code(7), (std::pair<std::uint32_t, std::uint32_t>{0b111, 3}));
  EXPECT_EQ(coder.Code(5).second, 0u);
}

TEST(Huffman, SkewedCountsStayWithinTheLengthLimit) {
  // Fibonacci counts make a Huffman tree as deep as the alphabet is large (40 here).
  std::vector<std::pair<std::uint32_t, std::uint64_t>> counts;
  std::uint64_t a = 1, b = 1;
  for (std::uint32_t s = 0; s < 40; ++s) {
    counts.emplace_back(s, a);
    const std::uint64_t next = a + b;
    a = b;
    b = next;
  }
  const auto table = mlvq::HuffmanLengths(counts);
  ASSERT_EQ(table.size(), 40u);
  for (const auto& h : table) EXPECT_LE(h.length, mlvq::kMaxHuffmanLength);
  EXPECT_FALSE(mlvq::CheckHuffmanTable(table));
  EXPECT_TRUE(mlvq::CheckHuffmanTable({{1, 1}, {2, 1}, {3, 1}}));  // Kraft sum 3/2: no prefix code
  EXPECT_TRUE(mlvq::CheckHuffmanTable({{2, 1}, {1, 1}}));          // unsorted
  EXPECT_TRUE(mlvq::CheckHuffmanTable({{1, 0}}));                  // zero length
}

// A FindOrSplit-like layout with one index group and one float group over `rows` rows: indices
// mostly 0 (skewed), scales uniform.
mlvq::Codebook SkewedBook(std::uint32_t rows, mlvq::NodeLayout& node) {
  node.type = mlvq::NodeType::kFindOrPass;
  node.entry = {{mlvq::FieldKind::kIndex, 2}, {mlvq::FieldKind::kScale, 2}};
  mlvq::Codebook book;
  book.columns = 2;
  std::mt19937 random(11);
  for (std::uint32_t r = 0; r < rows; ++r) {
    book.words.push_back(r % 16 == 0 ? 200 + r % 50 : 3);
    book.words.push_back(mlvq::FloatToWord(0.5f + static_cast<float>(random() % 1000) / 1000.0f));
  }
  return book;
}

TEST(Huffman, ChosenOnlyWhereSmallerAndDecodesExactly) {
  mlvq::NodeLayout node;
  const mlvq::Codebook book = SkewedBook(4000, node);
  mlvq::PackOptions options;
  const mlvq::PackedCodebook fixed = mlvq::Pack(book, node, options);
  options.huffman = mlvq::HuffmanMode::kWhenSmaller;
  const mlvq::PackedCodebook coded = mlvq::Pack(book, node, options);
  ASSERT_EQ(coded.groups.size(), 2u);
  EXPECT_FALSE(coded.groups[0].huffman.empty());  // skewed indices: Huffman pays
  EXPECT_TRUE(coded.groups[1].huffman.empty());   // uniform 8-bit scales: it would not
  const std::uint64_t table = coded.groups[0].huffman.size() * mlvq::kHuffmanEntryBytes;
  EXPECT_LT(coded.bits.size() + table, fixed.bits.size());
  EXPECT_TRUE(coded.Variable());
  EXPECT_EQ(mlvq::Unpack(coded), mlvq::Unpack(fixed));  // the same values, fewer bytes
}

TEST(Huffman, OneSymbolAlphabetAndEmptyCodebook) {
  mlvq::NodeLayout node;
  node.type = mlvq::NodeType::kFindOrPass;
  node.entry = {{mlvq::FieldKind::kIndex, 2}};
  mlvq::Codebook book{1, {5, 5, 5}};
  mlvq::PackOptions options;
  options.huffman = mlvq::HuffmanMode::kAlways;
  const mlvq::PackedCodebook one = mlvq::Pack(book, node, options);
  ASSERT_EQ(one.groups[0].huffman.size(), 1u);
  EXPECT_EQ(one.groups[0].huffman[0], (mlvq::HuffmanCode{0, 1}));  // one bit per row
  EXPECT_EQ(one.bits.size(), 1u);
  EXPECT_EQ(mlvq::Unpack(one), book);
  options.huffman = mlvq::HuffmanMode::kWhenSmaller;  // 0 fixed bits cannot be beaten
  EXPECT_TRUE(mlvq::Pack(book, node, options).groups[0].huffman.empty());
  options.huffman = mlvq::HuffmanMode::kAlways;
  const mlvq::Codebook empty{1, {}};
  const mlvq::PackedCodebook none = mlvq::Pack(empty, node, options);
  EXPECT_TRUE(none.groups[0].huffman.empty());
  EXPECT_TRUE(none.bits.empty());
  EXPECT_EQ(mlvq::Unpack(none).Rows(), 0u);
}

TEST(Huffman, BadStreamsThrowDataError) {
  mlvq::NodeLayout node;
  const mlvq::Codebook book = SkewedBook(300, node);
  mlvq::PackOptions options;
  options.huffman = mlvq::HuffmanMode::kAlways;
  const mlvq::PackedCodebook good = mlvq::Pack(book, node, options);
  ASSERT_TRUE(good.Variable());
  ASSERT_EQ(mlvq::Unpack(good), mlvq::Unpack(mlvq::Pack(book, node, {})));
  mlvq::PackedCodebook bad = good;
  bad.bits.pop_back();  // runs out
  EXPECT_THROW(mlvq::Unpack(bad), DataError);
  bad = good;
  bad.bits.push_back(std::byte{0});  // a byte over
  EXPECT_THROW(mlvq::Unpack(bad), DataError);
  bad = good;
  bad.groups[0].huffman[0].length = 0;  // not a code
  EXPECT_THROW(mlvq::Unpack(bad), DataError);
  // Every single-bit flip either fails or decodes to something else; none crashes.
  for (std::size_t i = 0; i < good.bits.size(); ++i) {
    for (int b = 0; b < 8; ++b) {
      bad = good;
      bad.bits[i] ^= std::byte{static_cast<unsigned char>(1u << b)};
      try {
        EXPECT_NE(mlvq::Unpack(bad), mlvq::Unpack(good));
      } catch (const DataError&) {
      }
    }
  }
}

TEST(CodeBtf, HuffmanFilesDecodeLikeFixedWidthOnes) {
  test::TempDir a, b;
  const std::string fixed = MakeCodeBtf(a, true, "off");
  const std::string coded = MakeCodeBtf(b, true, "always");
  const format::CodeBtf fixedCode = format::ReadCodeBtf(fixed), codedCode = format::ReadCodeBtf(coded);
  EXPECT_EQ(format::UnpackCodebooks(fixed, fixedCode), format::UnpackCodebooks(coded, codedCode));
  std::size_t groups = 0;
  for (const auto& s : codedCode.codebooks) {
    for (const auto& g : s.codebook.groups) groups += g.huffman.empty() ? 0 : 1;
  }
  EXPECT_GT(groups, 0u);
  format::WriteCodeBtf(b.File("again.codeBTF"), codedCode);
  EXPECT_EQ(ReadBytes(coded), ReadBytes(b.File("again.codeBTF")));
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
