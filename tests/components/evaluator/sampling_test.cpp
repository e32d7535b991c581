// Importance sampling of the light direction: a chi-square test of the samples against the
// density the distribution reports, the density integrating to one, and the density being
// proportional to the luminance of the nearest-neighbour BTF.
#include "fixtures.h"

#include "btfcut/evaluator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace btf {
namespace {

eval::Material& Material() {
  static eval::Material m = [] {
    eval::Options o;
    o.backend = eval::Backend::kCpu;
    return eval::Material::Load(test::CompressedFile("hfm10", test::Hfm10Pipeline(0.95)).codePath, o);
  }();
  return m;
}

// Upper-tail probability of chi-square with k degrees of freedom (Wilson-Hilferty).
double ChiSquareP(double x, double k) {
  const double z = (std::cbrt(x / k) - (1 - 2 / (9 * k))) / std::sqrt(2 / (9 * k));
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

struct Point {
  float x, y, viewAzimuth, viewElevation;
};
const Point kPoints[] = {{0.3f, 0.6f, 1.0f, 0.5f}, {0.9f, 0.1f, 4.0f, 1.2f}, {0.55f, 0.55f, 0.0f, 0.0f}};

TEST(Sampling, ChiSquareOfSamplesAgainstTheDensity) {
  constexpr int kCos = 10, kPhi = 20, kSub = 16;
  constexpr int kSamples = 200000;
  const double pi = std::numbers::pi;
  for (const Point& p : kPoints) {
    const eval::LightDistribution d = Material().LightDistributionAt(p.x, p.y, p.viewAzimuth, p.viewElevation);
    ASSERT_GT(d.Total(), 0.0);
    // Expected probability of each (cos elevation, azimuth) bin by midpoint quadrature of the pdf.
    std::vector<double> expected(kCos * kPhi, 0.0);
    double integral = 0;
    for (int i = 0; i < kCos * kSub; ++i) {
      const double cosTheta = (i + 0.5) / (kCos * kSub), sinTheta = std::sqrt(1 - cosTheta * cosTheta);
      for (int j = 0; j < kPhi * kSub; ++j) {
        const double phi = 2 * pi * (j + 0.5) / (kPhi * kSub);
        const float dir[3] = {float(std::cos(phi) * sinTheta), float(std::sin(phi) * sinTheta), float(cosTheta)};
        const double mass = d.Pdf(dir) * (1.0 / (kCos * kSub)) * (2 * pi / (kPhi * kSub));
        expected[(i / kSub) * kPhi + j / kSub] += mass;
        integral += mass;
      }
    }
    EXPECT_NEAR(integral, 1.0, 0.01);
    std::vector<double> observed(expected.size(), 0.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::size_t pdfMismatches = 0;
    for (int s = 0; s < kSamples; ++s) {
      const eval::LightSample ls = d.Sample(u(rng), u(rng));
      ASSERT_GE(ls.direction[2], 0.0f);
      ASSERT_NEAR(std::hypot(ls.direction[0], ls.direction[1], ls.direction[2]), 1.0f, 1e-5f);
      if (std::abs(d.Pdf(ls.direction) - ls.pdf) > 1e-4f * ls.pdf) ++pdfMismatches;
      double phi = std::atan2(ls.direction[1], ls.direction[0]);
      if (phi < 0) phi += 2 * pi;
      const int i = std::min(kCos - 1, int(ls.direction[2] * kCos));
      const int j = std::min(kPhi - 1, int(phi / (2 * pi) * kPhi));
      observed[i * kPhi + j] += 1;
    }
    // Directions on a cell edge may round into the neighbour: rare.
    EXPECT_LT(pdfMismatches, std::size_t{kSamples / 500});
    // Pool the bins expecting fewer than 5 samples.
    double chi2 = 0, pooledE = 0, pooledO = 0;
    int bins = 0;
    for (std::size_t b = 0; b < expected.size(); ++b) {
      const double e = expected[b] / integral * kSamples;
      if (e < 5) {
        pooledE += e;
        pooledO += observed[b];
        continue;
      }
      chi2 += (observed[b] - e) * (observed[b] - e) / e;
      ++bins;
    }
    if (pooledE >= 5) {
      chi2 += (pooledO - pooledE) * (pooledO - pooledE) / pooledE;
      ++bins;
    }
    const double pValue = ChiSquareP(chi2, bins - 1);
    EXPECT_GT(pValue, 1e-3) << "chi2 " << chi2 << " over " << bins << " bins";
  }
}

TEST(Sampling, DensityIsProportionalToTheNearestNeighbourLuminance) {
  eval::Material& m = Material();
  const Point p = kPoints[0];
  const eval::LightDistribution d = m.LightDistributionAt(p.x, p.y, p.viewAzimuth, p.viewElevation);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<double> ratios;
  for (int s = 0; s < 500; ++s) {
    const eval::LightSample ls = d.Sample(u(rng), u(rng));
    eval::CartesianQuery q;
    q.x = p.x;
    q.y = p.y;
    q.view[0] = std::cos(p.viewAzimuth) * std::sin(p.viewElevation);
    q.view[1] = std::sin(p.viewAzimuth) * std::sin(p.viewElevation);
    q.view[2] = std::cos(p.viewElevation);
    std::copy(ls.direction, ls.direction + 3, q.light);
    std::vector<float> v(3);
    m.EvaluateCpu(std::span<const eval::CartesianQuery>(&q, 1), v, {eval::Interpolation::kNearest, eval::Wrap::kTile});
    const double luminance = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
    ratios.push_back(ls.pdf / luminance);
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  std::size_t off = 0;
  for (double r : ratios) off += std::abs(r / median - 1) > 1e-3;
  EXPECT_LT(off, ratios.size() / 50) << "pdf / luminance should be one constant";
  EXPECT_NEAR(median * d.Total(), 1.0, 1e-3);
}

// The batched forms share a tabulation between queries at one texel and nearest view sample and
// rotate it to each query's own view azimuth: they must give what each query's own distribution
// gives, bit for bit (same table, same arithmetic).
TEST(Sampling, BatchedSamplesAndPdfsEqualPerQueryDistributions) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), s(-1.0f, 1.0f);
  std::vector<eval::CartesianQuery> queries(3000);
  std::vector<float> u1(queries.size()), u2(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    eval::CartesianQuery& q = queries[i];
    // A few texels and views, so that many queries share a table and every one differs slightly.
    q.x = 0.25f * float(i % 4) + 0.01f * u(rng);
    q.y = 0.5f + 0.01f * u(rng);
    q.view[0] = s(rng);
    q.view[1] = s(rng);
    q.view[2] = 0.2f + u(rng);
    q.light[0] = s(rng);
    q.light[1] = s(rng);
    q.light[2] = u(rng);
    u1[i] = u(rng);
    u2[i] = u(rng);
  }
  std::vector<eval::LightSample> samples(queries.size());
  std::vector<float> pdfs(queries.size());
  Material().SampleLights(queries, u1, u2, samples);
  Material().LightPdfs(queries, pdfs);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const eval::CartesianQuery& q = queries[i];
    const float azimuth = std::atan2(q.view[1], q.view[0]);
    const float elevation = std::atan2(std::hypot(q.view[0], q.view[1]), q.view[2]);
    const eval::LightDistribution d = Material().LightDistributionAt(
        q.x, q.y, azimuth < 0 ? azimuth + 2 * std::numbers::pi_v<float> : azimuth, elevation);
    const eval::LightSample one = d.Sample(u1[i], u2[i]);
    ASSERT_EQ(samples[i].pdf, one.pdf) << i;
    for (int c = 0; c < 3; ++c) ASSERT_EQ(samples[i].direction[c], one.direction[c]) << i;
    ASSERT_EQ(pdfs[i], d.Pdf(q.light)) << i;
  }
  std::vector<float> wrongSize(1);
  EXPECT_THROW(Material().LightPdfs(queries, wrongSize), eval::Error);
}

}  // namespace
}  // namespace btf
