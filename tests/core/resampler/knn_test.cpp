// kNN in the sample space against brute force, across the azimuth seam, and with k above the
// number of samples.
#include "resample/knn.h"

#include "analytic_btf.h"
#include "resample/query_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace btf::resample {
namespace {

double Distance(const Feature& a, const Feature& b) {
  double sum = 0;
  for (int d = 0; d < kFeatureDim; ++d) sum += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(sum);
}

TEST(Knn, MatchesBruteForce) {
  format::TempBtfHeader header;
  header.views = test::Ubo81();
  header.lights = test::Ubo81();
  const std::vector<Feature> references = MakeReferences(header, {});
  std::mt19937 engine(7);
  std::vector<Feature> queries;
  for (int i = 0; i < 200; ++i) {
    const double u = static_cast<double>(engine() >> 8) / 16777216.0;
    const double w = static_cast<double>(engine() >> 8) / 16777216.0;
    queries.push_back(Embed({}, {1.3 * u, 6.28 * w}, {1.3 * w, 6.28 * u}));
  }
  const Neighbours found = FindNeighbours(references, queries, 8, 2);
  ASSERT_EQ(found.k, 8u);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    std::vector<double> all;
    for (const Feature& r : references) all.push_back(Distance(r, queries[q]));
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < 8; ++i)
      EXPECT_NEAR(Distance(references[found.Of(q)[i]], queries[q]), all[i], 1e-5) << "query " << q << " rank " << i;
  }
}

TEST(Knn, AzimuthWrapsAround) {
  // Samples at azimuth 1 and 180 deg; a query at 359.5 deg is next to the 1 deg sample.
  const double deg = geometry::kPi / 180.0;
  std::vector<Feature> references = {Embed({}, {0.5, 1 * deg}, {0.5, 1 * deg}),
                                     Embed({}, {0.5, 180 * deg}, {0.5, 180 * deg}),
                                     Embed({}, {0.5, 300 * deg}, {0.5, 300 * deg})};
  const std::vector<Feature> queries = {Embed({}, {0.5, 359.5 * deg}, {0.5, 359.5 * deg})};
  const Neighbours found = FindNeighbours(references, queries, 1, 1);
  EXPECT_EQ(found.Of(0)[0], 0u);
}

TEST(Knn, KAboveSampleCountIsReduced) {
  const std::vector<Feature> references = {Embed({}, {0.1, 0}, {0.2, 0}), Embed({}, {0.3, 1}, {0.2, 2})};
  const Neighbours found = FindNeighbours(references, references, 16, 1);
  EXPECT_EQ(found.k, 2u);
  EXPECT_EQ(found.Of(0)[0], 0u);
  EXPECT_EQ(found.Of(1)[0], 1u);
}

}  // namespace
}  // namespace btf::resample
