// The container's defences: every truncated prefix, every flipped header byte and a flipped data
// byte must fail with a clear DataError; unfinished writes leave nothing behind.
#include "format_fixtures.h"
#include "support/temp_dir.h"

#include <filesystem>

namespace btf::format {
namespace {

std::string WriteSmallTempBtf(const test::TempDir& dir, const std::string& name) {
  const TempBtfHeader h = test::SmallTempHeader(SampleType::kU8, Transfer::kGamma);
  std::vector<std::byte> raw(h.TexelBytes() * h.material.TexelCount());
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<std::byte>(i * 37 % 251);
  TempBtfWriter writer(dir.File(name), h);
  writer.AppendRaw(raw);
  writer.Commit();
  return dir.File(name);
}

// Opens the file and reads every texel; returns the error message, or "" if everything worked.
std::string OpenAndReadAll(const std::string& path) {
  try {
    TempBtfReader reader(path);
    std::vector<std::byte> all(reader.Header().TexelBytes() * reader.Header().material.TexelCount());
    reader.ReadRaw(0, reader.Header().material.TexelCount(), all);
    return "";
  } catch (const DataError& e) {
    return e.what();
  }
}

TEST(TexelFile, EveryTruncatedPrefixFailsCleanly) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "whole.tempBTF");
  const std::vector<char> bytes = test::ReadAll(path);
  ASSERT_EQ(OpenAndReadAll(path), "");
  const std::string cut = dir.File("cut.tempBTF");
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    test::WriteAll(cut, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length)));
    const std::string error = OpenAndReadAll(cut);
    ASSERT_NE(error, "") << "a prefix of " << length << " of " << bytes.size() << " bytes was accepted";
    ASSERT_NE(error.find(cut), std::string::npos) << "the error must name the file: " << error;
  }
}

TEST(TexelFile, EveryCorruptedHeaderByteFailsCleanly) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "whole.tempBTF");
  const std::vector<char> bytes = test::ReadAll(path);
  std::uint32_t headerBytes;
  std::memcpy(&headerBytes, bytes.data() + 12, 4);
  const std::string bad = dir.File("bad.tempBTF");
  for (std::size_t i = 0; i < kPreambleBytes + headerBytes; ++i) {
    std::vector<char> copy = bytes;
    copy[i] = static_cast<char>(copy[i] ^ 0x5a);
    test::WriteAll(bad, copy);
    ASSERT_NE(OpenAndReadAll(bad), "") << "a flipped byte at offset " << i << " was accepted";
  }
}

TEST(TexelFile, ACorruptedDataByteIsCaughtByTheBlockChecksum) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "whole.tempBTF");
  std::vector<char> bytes = test::ReadAll(path);
  bytes[bytes.size() - 10] ^= 0x01;  // inside the last block
  test::WriteAll(path, bytes);
  TempBtfReader reader(path);  // the header is still fine
  std::vector<std::byte> texel(reader.Header().TexelBytes());
  EXPECT_NO_THROW(reader.ReadRaw(0, 1, texel)) << "the first block is intact";
  try {
    reader.Container().VerifyAll();
    FAIL() << "corrupt block accepted";
  } catch (const DataError& e) {
    EXPECT_EQ(e.Field(), "block 3");
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos);
  }
}

TEST(TexelFile, AHugeHeaderClaimIsRejectedWithoutAllocating) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "whole.tempBTF");
  std::vector<char> bytes = test::ReadAll(path);
  const std::uint32_t huge = 0xfffffff0u;
  std::memcpy(bytes.data() + 12, &huge, 4);
  test::WriteAll(path, bytes);
  try {
    TempBtfReader reader(path);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_EQ(e.Field(), "header size");
  }
}

TEST(TexelFile, TheWrongKindOfFileIsNamed) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "t.tempBTF");
  try {
    OnionBtfReader reader(path);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("is a tempBTF file, expected a onionBTF"), std::string::npos) << e.what();
  }
  EXPECT_EQ(DetectKind(path), Kind::kTempBtf);
  test::WriteAll(dir.File("junk"), std::vector<char>(100, 'x'));
  EXPECT_THROW(DetectKind(dir.File("junk")), DataError);
}

TEST(TexelFile, ANewerVersionIsRefusedByName) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "v.tempBTF");
  std::vector<char> bytes = test::ReadAll(path);
  const std::uint32_t version = kTempBtfVersion + 1;
  std::memcpy(bytes.data() + 8, &version, 4);
  test::WriteAll(path, bytes);
  try {
    TempBtfReader reader(path);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_EQ(e.Field(), "version");
  }
}

TEST(TexelFile, AnUncommittedWriterLeavesNoFileAndKeepsTheOldOne) {
  test::TempDir dir;
  const std::string path = WriteSmallTempBtf(dir, "keep.tempBTF");
  const std::vector<char> before = test::ReadAll(path);
  {
    TempBtfWriter writer(path, test::SmallTempHeader(SampleType::kF32));
    std::vector<std::byte> one(writer.Header().TexelBytes());
    writer.AppendRaw(one);
    // destroyed without Commit, as when an exception unwinds
  }
  EXPECT_EQ(test::ReadAll(path), before) << "the previous complete file must survive";
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.Path())) ++entries;
  EXPECT_EQ(entries, 1u) << "the temporary must be removed";
}

TEST(TexelFile, CommitRequiresEveryTexel) {
  test::TempDir dir;
  TempBtfWriter writer(dir.File("short.tempBTF"), test::SmallTempHeader(SampleType::kU8));
  std::vector<std::byte> one(writer.Header().TexelBytes());
  writer.AppendRaw(one);
  EXPECT_THROW(writer.Commit(), InternalError);
  EXPECT_FALSE(std::filesystem::exists(dir.File("short.tempBTF")));
}

}  // namespace
}  // namespace btf::format
