// The RBF solve's stability cases (singular Gram matrices, queries on samples, epsilon far off,
// k above the distinct samples) and its accuracy on a smooth function; never NaN or Inf.
#include "resample/rbf_solver.h"

#include "analytic_btf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace btf::resample {
namespace {

double Uniform(std::mt19937& engine) { return static_cast<double>(engine() >> 8) / 16777216.0; }

struct System {
  std::vector<Feature> centers;
  std::vector<std::uint32_t> order;
  std::vector<double> weights;
  RbfStatus Solve(const Feature& query, const RbfParams& params) {
    order.resize(centers.size());
    std::iota(order.begin(), order.end(), 0u);
    weights.assign(centers.size(), -1.0);
    return SolveRbfWeights(centers, order.data(), centers.size(), query, params, weights.data());
  }
  double Sum() const { return std::accumulate(weights.begin(), weights.end(), 0.0); }
  bool Finite() const {
    for (double w : weights)
      if (!std::isfinite(w)) return false;
    return true;
  }
};

// A smooth function of the sample space: the analytic BTF of texel 0, channel 0.
double Truth(const Feature& f) {
  const geometry::Spherical view = geometry::CartesianToSpherical({f[0], f[1], f[2]});
  const geometry::Spherical light = geometry::CartesianToSpherical({f[3], f[4], f[5]});
  return test::AnalyticValue(view, light, 0, 0);
}

Feature Near(const Feature& base, double radius, std::mt19937& engine) {
  const geometry::Spherical view = geometry::CartesianToSpherical({base[0], base[1], base[2]});
  const geometry::Spherical light = geometry::CartesianToSpherical({base[3], base[4], base[5]});
  return Embed({}, {view.elevation + radius * (Uniform(engine) - 0.5), view.azimuth + radius * (Uniform(engine) - 0.5)},
               {light.elevation + radius * (Uniform(engine) - 0.5), light.azimuth + radius * (Uniform(engine) - 0.5)});
}

const Feature kBase = Embed({}, {0.6, 1.0}, {0.5, 2.5});

TEST(RbfSolver, QueryExactlyOnASampleTakesItsValue) {
  std::mt19937 engine(1);
  System s;
  for (int i = 0; i < 8; ++i) s.centers.push_back(Near(kBase, 0.3, engine));
  EXPECT_EQ(s.Solve(s.centers[5], {}), RbfStatus::kExact);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(s.weights[i], i == 5 ? 1.0 : 0.0);
}

TEST(RbfSolver, InterpolatesASmoothFunctionAndReproducesConstants) {
  std::mt19937 engine(2);
  for (int trial = 0; trial < 50; ++trial) {
    System s;
    for (int i = 0; i < 16; ++i) s.centers.push_back(Near(kBase, 0.4, engine));
    const Feature query = Near(kBase, 0.1, engine);
    ASSERT_NE(s.Solve(query, {}), RbfStatus::kFallback);
    EXPECT_NEAR(s.Sum(), 1.0, 1e-12);  // normalized: a constant comes out exactly
    double value = 0;
    for (int i = 0; i < 16; ++i) value += s.weights[i] * Truth(s.centers[i]);
    EXPECT_NEAR(value, Truth(query), 0.02 * Truth(query));  // 16 scattered samples, radius 0.4
  }
}

TEST(RbfSolver, NearDuplicateSamplesStayFiniteAndAccurate) {
  std::mt19937 engine(3);
  System s;
  for (int i = 0; i < 7; ++i) s.centers.push_back(Near(kBase, 0.3, engine));
  Feature twin = s.centers[2];
  twin[0] += 1e-11;  // a near duplicate: the Gram matrix is singular to working precision
  s.centers.push_back(twin);
  const Feature query = Near(kBase, 0.1, engine);
  const RbfStatus status = s.Solve(query, {});
  EXPECT_EQ(status, RbfStatus::kRegularized);
  ASSERT_TRUE(s.Finite());
  double value = 0;
  for (int i = 0; i < 8; ++i) value += s.weights[i] * Truth(s.centers[i]);
  EXPECT_NEAR(value, Truth(query), 0.02 * Truth(query));
  // The twins share their weight; what is left of their 1e-11 difference, magnified by the
  // regularized system (1 / lambda = 1e7), stays small against the weights themselves.
  EXPECT_NEAR(s.weights[2], s.weights[7], 1e-3);
}

TEST(RbfSolver, EpsilonFarTooSmallGivesABoundedAverage) {
  std::mt19937 engine(4);
  System s;
  for (int i = 0; i < 8; ++i) s.centers.push_back(Near(kBase, 0.3, engine));
  RbfParams params;
  params.adaptive = false;
  params.epsilon = 1e-9;  // every Gram entry is 1 to double precision
  const RbfStatus status = s.Solve(Near(kBase, 0.1, engine), params);
  EXPECT_TRUE(status == RbfStatus::kRegularized || status == RbfStatus::kFallback);
  ASSERT_TRUE(s.Finite());
  EXPECT_NEAR(s.Sum(), 1.0, 1e-9);
  for (double w : s.weights) EXPECT_LE(std::abs(w), 1.0 + 1e-6);
}

TEST(RbfSolver, EpsilonFarTooLargeFallsBackToTheNearestSample) {
  std::mt19937 engine(5);
  System s;
  for (int i = 0; i < 8; ++i) s.centers.push_back(Near(kBase, 0.3, engine));
  RbfParams params;
  params.adaptive = false;
  params.epsilon = 1e9;  // the query sees no center: exp underflows to 0
  Feature query = s.centers[3];
  query[5] += 1e-4;
  EXPECT_EQ(s.Solve(query, params), RbfStatus::kFallback);
  ASSERT_TRUE(s.Finite());
  for (int i = 0; i < 8; ++i) EXPECT_EQ(s.weights[i], i == 3 ? 1.0 : 0.0);
  // Without normalization too: never NaN, and the same nearest-sample answer.
  params.normalize = false;
  EXPECT_EQ(s.Solve(query, params), RbfStatus::kFallback);
  EXPECT_EQ(s.weights[3], 1.0);
}

TEST(RbfSolver, KAboveTheDistinctSamples) {
  std::mt19937 engine(6);
  System s;
  std::vector<Feature> distinct;
  for (int i = 0; i < 3; ++i) distinct.push_back(Near(kBase, 0.3, engine));
  for (int copy = 0; copy < 4; ++copy)
    for (const Feature& f : distinct) s.centers.push_back(f);  // k = 12 over 3 distinct samples
  const RbfStatus status = s.Solve(Near(kBase, 0.1, engine), {});
  EXPECT_EQ(status, RbfStatus::kRegularized);
  ASSERT_TRUE(s.Finite());
  EXPECT_NEAR(s.Sum(), 1.0, 1e-12);
  for (int i = 0; i < 3; ++i)
    for (int copy = 1; copy < 4; ++copy) EXPECT_NEAR(s.weights[copy * 3 + i], s.weights[i], 1e-6);
}

TEST(RbfSolver, NeverNaNOrInfOnRandomDegenerateSystems) {
  std::mt19937 engine(8);
  RbfStatusCounts counts;
  for (int trial = 0; trial < 3000; ++trial) {
    System s;
    const int k = 1 + static_cast<int>(engine() % 32);
    for (int i = 0; i < k; ++i) {
      if (i > 0 && engine() % 4 == 0) {
        s.centers.push_back(s.centers[engine() % i]);  // exact duplicates
      } else {
        s.centers.push_back(Near(kBase, std::pow(10.0, -8.0 * Uniform(engine)), engine));
      }
    }
    RbfParams params;
    params.adaptive = engine() % 2 == 0;
    params.epsilon = std::pow(10.0, 16.0 * Uniform(engine) - 8.0);
    params.normalize = engine() % 3 != 0;
    params.regularization = engine() % 2 ? 0.0 : 1e-10;
    const Feature query = engine() % 5 == 0 ? s.centers[0] : Near(kBase, 0.2, engine);
    const RbfStatus status = s.Solve(query, params);
    counts.Add(status);
    ASSERT_TRUE(s.Finite()) << "trial " << trial;
    if (params.normalize || status == RbfStatus::kFallback || status == RbfStatus::kExact) {
      EXPECT_NEAR(s.Sum(), 1.0, 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(counts.regularized.load(), 0u);
  EXPECT_GT(counts.fallback.load(), 0u);
  counts.Log("rbf-solver-test");  // logs each unusual kind once, with its count
}

}  // namespace
}  // namespace btf::resample
