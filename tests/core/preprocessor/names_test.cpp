// File and folder name parsing of the three layouts: what parses, what each rejection says.
// Names are the only source of the directions, so every malformed variant must be refused.
#include "preprocess/raw_btf_reader.h"

#include <gtest/gtest.h>

#include <numbers>

namespace btf::preprocess {
namespace {

TEST(PreprocessorNames, Ubo2003FileName) {
  std::string problem;
  const auto name = ParseImageName(Layout::kUbo2003, "00008 tl015 pl120 tv030 pv330.jpg", &problem);
  ASSERT_TRUE(name) << problem;
  EXPECT_EQ(name->light, (DegreeDirection{15, 120}));
  EXPECT_EQ(name->view, (DegreeDirection{30, 330}));
  EXPECT_TRUE(ParseImageName(Layout::kUbo2003, "1 tl0 pl0 tv0 pv0.JPEG", &problem)) << problem;
  EXPECT_TRUE(ParseImageName(Layout::kAtriumHdr, "00008 tl000 pl000 tv075 pv345.hdr", &problem)) << problem;
}

TEST(PreprocessorNames, UtiaFileName) {
  std::string problem;
  const auto name = ParseImageName(Layout::kUtia, "tl075_pl345_tv060_pv018.exr", &problem);
  ASSERT_TRUE(name) << problem;
  EXPECT_EQ(name->light, (DegreeDirection{75, 345}));
  EXPECT_EQ(name->view, (DegreeDirection{60, 18}));
  EXPECT_TRUE(ParseImageName(Layout::kUtia, "tl000_pl000_tv000_pv000.png", &problem)) << problem;
}

TEST(PreprocessorNames, RejectsMalformedNames) {
  const std::vector<std::pair<Layout, std::string>> bad = {
      {Layout::kUbo2003, "tl000 pl000 tv030 pv030.jpg"},         // no running number
      {Layout::kUbo2003, "00008 tl000 pl000 tv030 pv030.png"},   // wrong format for the layout
      {Layout::kUbo2003, "00008 tl000  pl000 tv030 pv030.jpg"},  // double space
      {Layout::kUbo2003, "00008 pl000 tl000 tv030 pv030.jpg"},   // tags swapped
      {Layout::kUbo2003, "00008 tl0x0 pl000 tv030 pv030.jpg"},   // not a number
      {Layout::kUbo2003, "00008 tl-15 pl000 tv030 pv030.jpg"},   // sign
      {Layout::kUbo2003, "00008 tl095 pl000 tv030 pv030.jpg"},   // elevation > 90
      {Layout::kUbo2003, "00008 tl045 pl360 tv030 pv030.jpg"},   // azimuth >= 360
      {Layout::kUbo2003, "00008_tl000_pl000_tv030_pv030.jpg"},   // UTIA separators
      {Layout::kUbo2003, "notes.jpg"},
      {Layout::kUtia, "tl000 pl000 tv030 pv030.png"},  // UBO separators
      {Layout::kUtia, "tl000_pl000_tv030.png"},        // view azimuth missing
      {Layout::kUtia, "tl000_pl000_tv030_pv030_x.png"},
      {Layout::kUtia, "tl000_pl000_tv030_pv030.jpg"},
      {Layout::kAtriumHdr, "00008 tl000 pl000 tv030 pv030.jpg"},
  };
  for (const auto& [layout, name] : bad) {
    std::string problem;
    EXPECT_FALSE(ParseImageName(layout, name, &problem)) << ToString(layout) << " accepted '" << name << "'";
    EXPECT_FALSE(problem.empty()) << name;
  }
}

TEST(PreprocessorNames, ViewFolderName) {
  std::string problem;
  const auto view = ParseViewFolderName("tv075_pv345", &problem);
  ASSERT_TRUE(view) << problem;
  EXPECT_EQ(*view, (DegreeDirection{75, 345}));
  for (const std::string bad : {"tv075", "tv075_pv345_x", "pv345_tv075", "tv075-pv345", "misc", "tv91_pv000"}) {
    EXPECT_FALSE(ParseViewFolderName(bad, &problem)) << bad;
  }
}

TEST(PreprocessorNames, OrderIsElevationThenAzimuthAndRadiansFollowTheConvention) {
  EXPECT_LT((DegreeDirection{15, 300}), (DegreeDirection{30, 0}));
  EXPECT_LT((DegreeDirection{30, 0}), (DegreeDirection{30, 30}));
  const SphericalDirection d = DegreeDirection{90, 180}.Radians();
  EXPECT_DOUBLE_EQ(d.elevation, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(d.azimuth, std::numbers::pi);
}

}  // namespace
}  // namespace btf::preprocess
