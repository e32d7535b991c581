// The Reshaper's two paths: a budget small enough to force several bands must give the very
// bytes of the in-memory transpose; the plan respects the budget; a hopeless budget is refused.
#include "test_sets.h"

#include "btfcut/errors.h"
#include "synth/material.h"

#include <gtest/gtest.h>

namespace btf::preprocess::test {
namespace {

PreprocessResult RunWithBudget(const fs::path& in, const fs::path& out, std::uint64_t budget, unsigned threads,
                               Layout layout = Layout::kUbo2003) {
  PreprocessorConfig config = MakeConfig(layout, in, out);
  config.reshape.memoryBudget = budget;
  config.reshape.decodeThreads = threads;
  return RunPreprocessor(config, nullptr);
}

TEST(PreprocessorReshaper, OutOfCoreBandsGiveTheBytesOfTheInMemoryPath) {
  const fs::path dir = FreshDir();
  WriteSet(TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg), dir / "in");
  const PreprocessResult inMemory = RunWithBudget(dir / "in", dir / "a.tempBTF", 64 << 20, 2);
  ASSERT_TRUE(inMemory.reshape.plan.inMemory);
  EXPECT_EQ(inMemory.reshape.plan.bands, 1u);
  const std::vector<std::byte> expected = ReadAll(dir / "a.tempBTF");
  ASSERT_FALSE(expected.empty());

  // 20 images of 8x8x3 bytes: 480 bytes per band row. These budgets leave room for 1 to 3 rows
  // per band: 8, 4 and 3 bands, the last one uneven (rows 3, 3, 2). One thread and two.
  for (const std::uint64_t budget : {std::uint64_t{1536}, std::uint64_t{2048}, std::uint64_t{2560}}) {
    for (const unsigned threads : {1u, 2u}) {
      const fs::path file = dir / fmt::format("b{}-{}.tempBTF", budget, threads);
      const PreprocessResult banded = RunWithBudget(dir / "in", file, budget, threads);
      const ReshapePlan& plan = banded.reshape.plan;
      EXPECT_FALSE(plan.inMemory);
      EXPECT_GE(plan.bands, 3u) << "budget " << budget;
      EXPECT_LE(plan.plannedBytes + plan.reservedBytes, budget);
      EXPECT_EQ(banded.reshape.scratchBytes, 20u * 8 * 8 * 3);
      EXPECT_EQ(ReadAll(file), expected) << "budget " << budget << ", " << threads << " threads";
    }
  }
  // The scratch band file is unlinked at once: nothing is left in the scratch folder.
  EXPECT_TRUE(FilesUnder(dir / "scratch").empty());
}

TEST(PreprocessorReshaper, HalfFloatRecordsAreIdenticalOutOfCore) {
  const fs::path dir = FreshDir();
  WriteSet(TinyMaterial(synth::Layout::kUtia, synth::ImageFormat::kExr), dir / "in");
  RunWithBudget(dir / "in", dir / "a.tempBTF", 64 << 20, 2, Layout::kUtia);
  const PreprocessResult banded = RunWithBudget(dir / "in", dir / "b.tempBTF", 8192, 2, Layout::kUtia);
  EXPECT_GE(banded.reshape.plan.bands, 2u);
  EXPECT_EQ(ReadAll(dir / "b.tempBTF"), ReadAll(dir / "a.tempBTF"));
}

TEST(PreprocessorReshaper, PlanStaysWithinTheBudget) {
  ImageGeometry geometry;
  geometry.width = geometry.height = 256;
  geometry.channels = 3;
  geometry.bytesPerSample = 1;
  geometry.imageCount = 6561;
  ReshapeOptions options;
  options.memoryBudget = std::uint64_t{1} << 30;
  options.countProcessMemory = false;
  const ReshapePlan plan = PlanReshape(geometry, 0, options);
  EXPECT_FALSE(plan.inMemory);  // 1.29 GB of samples
  EXPECT_EQ(plan.bands, 2u);
  EXPECT_LE(plan.plannedBytes + plan.reservedBytes, options.memoryBudget);
  options.memoryBudget = std::uint64_t{2} << 30;
  EXPECT_TRUE(PlanReshape(geometry, 0, options).inMemory);
  options.memoryBudget = std::uint64_t{256} << 20;
  const ReshapePlan small = PlanReshape(geometry, 0, options);
  EXPECT_GE(small.bands, 6u);
  EXPECT_LE(small.plannedBytes + small.reservedBytes, options.memoryBudget);
  // Counting 130 MiB the process holds leaves less for the bands, still within the budget.
  options.countProcessMemory = true;
  const ReshapePlan counted = PlanReshape(geometry, 0, options, 130 << 20);
  EXPECT_GT(counted.bands, small.bands);
  EXPECT_LE(counted.plannedBytes + counted.reservedBytes, options.memoryBudget);
  EXPECT_THROW(PlanReshape(geometry, 0, options, 250 << 20), Error);
}

TEST(PreprocessorReshaper, BudgetBelowOneRowPerBandIsAnError) {
  ImageGeometry geometry;
  geometry.width = geometry.height = 256;
  geometry.channels = 3;
  geometry.imageCount = 6561;
  ReshapeOptions options;
  options.memoryBudget = 4 << 20;  // one row of every image alone is 5 MiB
  options.countProcessMemory = false;
  EXPECT_THROW(PlanReshape(geometry, 0, options), Error);
}

}  // namespace
}  // namespace btf::preprocess::test
