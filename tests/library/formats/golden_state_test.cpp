// Frozen stateBTF files, one per version we read (golden/): each must keep reading as the state
// it was written from, and every truncated or corrupted copy must fail cleanly. Versions 2 and 3
// were written by the writers of their day (see golden/README.md); 4 by GoldenState.Regenerate.
#include "btfcut/formats/state_btf.h"
#include "support/corrupted_copies.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

namespace btf {
namespace {

const std::string kGoldenDir = BTFCUT_FORMATS_GOLDEN_DIR;

// What every golden stateBTF holds; versions before 3 have no shard record.
format::StateBtf ExpectedState(std::uint32_t version) {
  format::StateBtf s;
  s.fingerprint = "input = golden\nstage = 1\n";
  s.stage = 1;
  s.stageTexels = 7;
  s.texelsDone = 12;
  s.nodes = {{2, {1, 2, 3, 4}, {1, 0}}, {0, {}, {}}, {3, {9, 8, 7}, {}}};
  if (version >= 3) s.shard = {1, 3, "/data/in.onionBTF", {2, 0, 1}};
  return s;
}

std::string GoldenPath(std::uint32_t version) { return fmt::format("{}/state_v{}.stateBTF", kGoldenDir, version); }

class GoldenStateVersions : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(GoldenStateVersions, ReadsAsWrittenAndEveryDamagedCopyFails) {
  EXPECT_EQ(format::ReadStateBtf(GoldenPath(GetParam())), ExpectedState(GetParam()));
  test::TempDir dir;
  test::ExpectEveryTruncationAndFlipFails(test::Slurp(GoldenPath(GetParam())), dir.File("bad.stateBTF"),
                                          [](const std::string& bad) { format::ReadStateBtf(bad); });
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenStateVersions, ::testing::Values(2u, 3u, format::kStateBtfVersion));

TEST(GoldenState, TodaysWriterGivesTheFrozenBytes) {
  test::TempDir dir;
  format::WriteStateBtf(dir.File("s.stateBTF"), ExpectedState(format::kStateBtfVersion));
  EXPECT_EQ(test::Slurp(dir.File("s.stateBTF")), test::Slurp(GoldenPath(format::kStateBtfVersion)));
}

// Run by hand only (excluded from ctest), after a deliberate format change with a version bump.
TEST(GoldenState, Regenerate) {
  format::WriteStateBtf(GoldenPath(format::kStateBtfVersion), ExpectedState(format::kStateBtfVersion));
}

}  // namespace
}  // namespace btf
