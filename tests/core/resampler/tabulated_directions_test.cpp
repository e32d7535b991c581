// The Resampler from a tabulated direction set that is not made of 15-degree rings: Bonn's 151
// dome directions (UBO2014, btflib's table, azimuths as the Bonn reader hands them on), checked
// against the analytic truth near the pole, at grazing angles and in between.
#include "resample/resampler.h"

#include "analytic_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace btf::resample {
namespace {

constexpr double kDegree = geometry::kPi / 180.0;

// btflib's dome 1: ten rings, azimuths wrapped into [-180, 180) degrees by btflib and back into
// [0, 360) by our reader.
std::vector<SphericalDirection> Dome151() {
  const double rings[][3] = {{0, 1, 0},   {11, 6, 15},     {23.5, 12, 0}, {30, 12, 15},    {37.5, 12, 0},
                             {45, 18, 0}, {52.5, 18, 7.5}, {60, 24, 0},   {67.5, 24, 7.5}, {75, 24, 0}};
  std::vector<SphericalDirection> directions;
  for (const auto& ring : rings) {
    for (int i = 0; i < static_cast<int>(ring[1]); ++i) {
      const double azimuth = ring[2] + 360.0 * i / ring[1];
      directions.push_back({ring[0] * kDegree, geometry::WrapAzimuth(azimuth * kDegree)});
    }
  }
  return directions;
}

// Smooth diffuse-like part plus a glossy lobe around the mirror direction (exponent 8): curvature
// the interpolation has to follow, strongest where view and light are both near the normal.
float GlossyValue(const SphericalDirection& view, const SphericalDirection& light, std::uint64_t texel,
                  std::uint32_t channel) {
  const glm::dvec3 v = geometry::SphericalToCartesian(view);
  const glm::dvec3 l = geometry::SphericalToCartesian(light);
  const glm::dvec3 mirror{-l.x, -l.y, l.z};
  const double lobe = std::pow(std::max(0.0, mirror.x * v.x + mirror.y * v.y + mirror.z * v.z), 8.0);
  return test::AnalyticValue(view, light, texel, channel) + static_cast<float>(0.8 * lobe);
}

struct Band {
  double sumSquares = 0, sumTruth = 0, worst = 0;
  std::size_t count = 0;
  void Add(double error, double truth) {
    sumSquares += error * error;
    sumTruth += truth * truth;
    worst = std::max(worst, std::abs(error));
    ++count;
  }
  double RelativeRms() const { return std::sqrt(sumSquares / sumTruth); }
};

// Pole: view and light within 15 degrees of the normal; grazing: either above 60 (the set ends at
// 75, beyond which nothing is compared); middle: the rest.
struct Bands {
  Band pole, grazing, middle;
};

Bands Compare(const std::string& path, const test::AnalyticBtf& spec) {
  Bands bands;
  test::ForEachOnionValue(path, [&](const geometry::Spherical& view, const geometry::Spherical& light, std::uint64_t t,
                                    std::uint32_t c, float value) {
    if (view.elevation > 75 * kDegree + 1e-9 || light.elevation > 75 * kDegree + 1e-9) return;
    Band& band = (view.elevation <= 15 * kDegree && light.elevation <= 15 * kDegree)   ? bands.pole
                 : (view.elevation >= 60 * kDegree || light.elevation >= 60 * kDegree) ? bands.grazing
                                                                                       : bands.middle;
    const double truth = spec.value(view, light, t, c);
    band.Add(double{value} - truth, truth);
  });
  return bands;
}

Bands ResampleAndCompare(const test::TempDir& dir, const test::AnalyticBtf& spec, InterpolatorType type) {
  ResamplerConfig config;
  config.input = dir.File("in.tempBTF");
  config.output = dir.File("out.onionBTF");
  // 13 view elevations to 90 degrees and 25 x 25 onion slices: grid points fall close to the
  // pole and onto every band of the dome.
  config.discretization = {12, 13, 25, 25};
  config.interpolator.type = type;
  config.interpolator.k = type == InterpolatorType::kNearest ? 1 : 8;
  config.memoryBudget = 256ull << 20;
  RunResampler(config);
  const Bands bands = Compare(config.output, spec);
  for (const auto& [name, band] : {std::pair<const char*, const Band&>{"pole", bands.pole},
                                   {"grazing", bands.grazing},
                                   {"middle", bands.middle}}) {
    std::cout << "[151x151 " << (type == InterpolatorType::kNearest ? "nearest" : "rbf") << "] " << name << ": "
              << band.count << " values, relative RMS " << band.RelativeRms() << ", max |error| " << band.worst << "\n";
  }
  return bands;
}

TEST(ResamplerTabulated, Dome151AccuracyNearThePoleAndAtGrazingAngles) {
  test::TempDir dir;
  test::AnalyticBtf spec;
  spec.value = GlossyValue;
  spec.width = 2;
  spec.height = 1;
  spec.views = spec.lights = Dome151();
  test::WriteAnalyticBtf(dir.File("in.tempBTF"), spec);
  const Bands rbf = ResampleAndCompare(dir, spec, InterpolatorType::kRbfCpu);
  const Bands nearest = ResampleAndCompare(dir, spec, InterpolatorType::kNearest);
  for (const Band* band : {&rbf.pole, &rbf.grazing, &rbf.middle}) ASSERT_GT(band->count, 100u);
  // Thresholds about twice the figures measured (docs/formats.md, "Resampling from tabulated
  // directions"): a misread direction table or a seam at azimuth 0 / 2 pi would exceed them.
  EXPECT_LT(rbf.pole.RelativeRms(), 0.02);
  EXPECT_LT(rbf.middle.RelativeRms(), 0.02);
  EXPECT_LT(rbf.grazing.RelativeRms(), 0.02);
  EXPECT_LT(rbf.middle.RelativeRms(), nearest.middle.RelativeRms());
  EXPECT_LT(rbf.pole.RelativeRms(), nearest.pole.RelativeRms());
}

}  // namespace
}  // namespace btf::resample
