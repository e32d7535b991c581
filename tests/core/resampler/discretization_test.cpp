// The Onion-Slices grid and its queries: counts, end points, the azimuth seam, and the documented
// treatments of grid points outside the measurement.
#include "resample/discretization.h"
#include "resample/query_set.h"

#include "analytic_btf.h"
#include "btfcut/errors.h"
#include "btfcut/geometry/onion_slices.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf::resample {
namespace {

constexpr double kDeg = geometry::kPi / 180.0;

TEST(Discretization, DefaultIsTheThesisGrid) {
  const format::OnionDiscretization grid = MakeDiscretization({});
  EXPECT_EQ(grid.ValuesPerChannel(), 13552u);
  ASSERT_EQ(grid.viewAzimuths.size(), 16u);
  EXPECT_EQ(grid.viewAzimuths.front(), 0.0);
  EXPECT_NEAR(grid.viewAzimuths.back(), 337.5 * kDeg, 1e-12);  // 360 is the same as 0: not repeated
  ASSERT_EQ(grid.viewElevations.size(), 7u);
  EXPECT_EQ(grid.viewElevations.front(), 0.0);
  EXPECT_NEAR(grid.viewElevations[1], 15 * kDeg, 1e-12);  // on the UBO2003 rings
  EXPECT_EQ(grid.viewElevations.back(), geometry::kHalfPi);
  ASSERT_EQ(grid.alphas.size(), 11u);
  EXPECT_EQ(grid.alphas.front(), -geometry::kHalfPi);
  EXPECT_EQ(grid.alphas.back(), geometry::kHalfPi);
  EXPECT_NEAR(grid.alphas[5], 0.0, 1e-15);
  EXPECT_EQ(grid.betas, grid.alphas);
  for (const auto* list : {&grid.viewAzimuths, &grid.viewElevations, &grid.alphas, &grid.betas})
    for (std::size_t i = 1; i < list->size(); ++i) EXPECT_LT((*list)[i - 1], (*list)[i]);
}

TEST(Discretization, SingleValuesAndBadParameters) {
  const format::OnionDiscretization grid = MakeDiscretization({1, 1, 1, 1});
  EXPECT_EQ(grid.viewElevations, std::vector<double>{0.0});
  EXPECT_EQ(grid.alphas, std::vector<double>{0.0});
  EXPECT_THROW(MakeDiscretization({0, 7, 11, 11}), Error);
  DiscretizationParams tooWide;
  tooWide.maxAlpha = 2.0;
  EXPECT_THROW(MakeDiscretization(tooWide), Error);
}

TEST(Queries, LightsNeverBelowTheHorizonAndOutsideTreatments) {
  format::TempBtfHeader header;
  header.views = test::Ubo81();
  header.lights = test::Ubo81();
  const MeasuredRange range = MeasuredRange::Of(header);
  EXPECT_NEAR(range.maxViewElevation, 75 * kDeg, 1e-12);
  const format::OnionDiscretization grid = MakeDiscretization({});
  const SampleSpace space;

  const QuerySet extrapolated =
      MakeQueries(grid, range, {OutsideTreatment::kExtrapolate, OutsideTreatment::kExtrapolate}, space);
  ASSERT_EQ(extrapolated.Size(), 13552u);
  EXPECT_EQ(extrapolated.viewOutside, 16u * 11 * 11);  // the 90 degree view row
  EXPECT_GT(extrapolated.lightOutside, 0u);
  for (const Feature& f : extrapolated.features) {
    EXPECT_GE(f[5], -1e-15);  // light z: never below the horizon inside |alpha|, |beta| <= 90 deg
    EXPECT_NEAR(f[3] * f[3] + f[4] * f[4] + f[5] * f[5], 1.0, 1e-12);
  }
  for (std::uint8_t z : extrapolated.zero) EXPECT_EQ(z, 0);

  const QuerySet clamped = MakeQueries(grid, range, {}, space);
  EXPECT_EQ(clamped.viewOutside, extrapolated.viewOutside);
  for (const Feature& f : clamped.features) {
    EXPECT_GE(f[2], std::cos(75 * kDeg) - 1e-12);  // view elevation <= 75 deg
    EXPECT_GE(f[5], std::cos(75 * kDeg) - 1e-12);  // light elevation <= 75 deg
  }
  // Clamping keeps the light's azimuth: the alpha = 0, beta = +90 deg light lies along the view azimuth.
  const std::size_t q = ((3 * 7 + 2) * 11 + 5) * 11 + 10;  // thetaV = 67.5 deg, phiV = 30, alpha = 0, beta = 90
  const geometry::Spherical light =
      geometry::CartesianToSpherical({clamped.features[q][3], clamped.features[q][4], clamped.features[q][5]});
  EXPECT_NEAR(light.elevation, 75 * kDeg, 1e-12);
  EXPECT_NEAR(light.azimuth, 67.5 * kDeg, 1e-12);

  const QuerySet zeroed = MakeQueries(grid, range, {OutsideTreatment::kZero, OutsideTreatment::kZero}, space);
  std::size_t zeros = 0;
  for (std::uint8_t z : zeroed.zero) zeros += z;
  EXPECT_GE(zeros, zeroed.viewOutside);
  EXPECT_LE(zeros, zeroed.viewOutside + zeroed.lightOutside);
}

}  // namespace
}  // namespace btf::resample
