// Cell manager and queue: stage sizes, the three orders, every texel exactly once across stages.
#include "compress/cells.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>

#include <set>

namespace btf::compress {
namespace {

StageConfig Stage(StageConfig::Amount amount, double value, TexelOrder order) {
  StageConfig s;
  s.amount = amount;
  s.fraction = value;
  s.count = static_cast<std::uint64_t>(value);
  s.order = order;
  return s;
}

TEST(Cells, HaltonIsTheRadicalInverse) {
  EXPECT_DOUBLE_EQ(RadicalInverse(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(RadicalInverse(2, 2), 0.25);
  EXPECT_DOUBLE_EQ(RadicalInverse(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(RadicalInverse(1, 3), 1.0 / 3);
  EXPECT_DOUBLE_EQ(RadicalInverse(4, 3), 1.0 / 3 + 1.0 / 9);
}

TEST(Cells, StagesOfTheThesisCoverEveryTexelOnce) {
  CellManager cells(64, 48);
  CellQueue queue;
  std::multiset<std::uint64_t> seen;
  const auto a = queue.Fill(cells, Stage(StageConfig::Amount::kFraction, 0.0125, TexelOrder::kHalton));
  const auto b = queue.Fill(cells, Stage(StageConfig::Amount::kFraction, 0.04, TexelOrder::kHalton));
  const auto c = queue.Fill(cells, Stage(StageConfig::Amount::kRest, 0, TexelOrder::kSequential));
  EXPECT_EQ(a.size(), 39u);   // ceil(0.0125 * 3072) = 39 (38.4)
  EXPECT_EQ(b.size(), 123u);  // ceil(0.04 * 3072) = 123 (122.88)
  EXPECT_EQ(a.size() + b.size() + c.size(), 3072u);
  for (const auto* q : {&a, &b, &c}) seen.insert(q->begin(), q->end());
  for (std::uint64_t t = 0; t < 3072; ++t) EXPECT_EQ(seen.count(t), 1u) << t;
  // Sequential order is row by row.
  EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
  for (std::uint64_t t : a) cells.MarkProcessed(t);
  EXPECT_THROW(cells.MarkProcessed(a[0]), InternalError);  // never twice
}

TEST(Cells, HaltonSpreadsAndRandomIsSeeded) {
  CellManager cells(16, 16);
  CellQueue queue;
  const auto first = queue.Fill(cells, Stage(StageConfig::Amount::kCount, 16, TexelOrder::kHalton));
  std::set<std::uint64_t> rows;
  for (std::uint64_t t : first) rows.insert(t / 16);
  EXPECT_GE(rows.size(), 10u);  // 16 Halton points fall in most rows, unlike a sequential start
  CellManager c1(16, 16), c2(16, 16);
  CellQueue q1, q2;
  auto s = Stage(StageConfig::Amount::kCount, 50, TexelOrder::kRandom);
  s.seed = 9;
  EXPECT_EQ(q1.Fill(c1, s), q2.Fill(c2, s));
  EXPECT_EQ(StageTexels(Stage(StageConfig::Amount::kCount, 5000, TexelOrder::kSequential), 256), 5000u);
  EXPECT_EQ(queue.Fill(cells, Stage(StageConfig::Amount::kCount, 5000, TexelOrder::kSequential)).size(), 256u - 16u);
}

}  // namespace
}  // namespace btf::compress
