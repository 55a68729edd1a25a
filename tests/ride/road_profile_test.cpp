#include "chassis/ride/road_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/ride/road_classification.hpp"

namespace chassis::ride {
namespace {

TEST(RoadProfile, HeightAtInterpolatesAndHolds) {
  RoadProfile p{10.0, 0.5, {0.0, 1.0, 3.0}};
  EXPECT_NO_THROW(CheckRoadProfile(p));
  EXPECT_DOUBLE_EQ(ProfileLength(p), 1.0);
  EXPECT_DOUBLE_EQ(HeightAt(p, 10.25), 0.5);
  EXPECT_DOUBLE_EQ(HeightAt(p, 10.75), 2.0);
  EXPECT_DOUBLE_EQ(HeightAt(p, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(HeightAt(p, 99.0), 3.0);
}

TEST(RoadProfile, ResampleScatteredPoints) {
  // z = 2 x is reproduced exactly by linear interpolation at any spacing.
  const std::vector<double> x{1.0, 1.3, 1.35, 2.0, 3.1}, z{2.0, 2.6, 2.7, 4.0, 6.2};
  const RoadProfile p = ResampleProfile(x, z, 0.1);
  EXPECT_DOUBLE_EQ(p.start, 1.0);
  for (std::size_t i = 0; i < p.heights.size(); ++i)
    EXPECT_NEAR(p.heights[i], 2.0 * std::min(SampleDistance(p, i), 3.1), 1e-12);
  EXPECT_THROW(ResampleProfile({1.0, 1.0}, {0.0, 0.0}), InputError);
  EXPECT_THROW(ResampleProfile({1.0}, {0.0}), InputError);
  EXPECT_THROW(ResampleProfile({0.0, 1.0}, {0.0, std::nan("")}), InputError);
}

TEST(RoadProfile, ChecksAndStatistics) {
  EXPECT_THROW(CheckRoadProfile(RoadProfile{0.0, 0.0, {0.0, 1.0}}), InputError);
  EXPECT_THROW(CheckRoadProfile(RoadProfile{0.0, 0.1, {0.0}}), InputError);
  EXPECT_THROW(FlatRoad(-1.0, 0.1), InputError);
  EXPECT_THROW(FlatRoad(1e9, 0.001), InputError);
  const auto s = Statistics(RoadProfile{0.0, 1.0, {1.0, -1.0, 1.0, -1.0}});
  EXPECT_DOUBLE_EQ(s.mean, 0.0);
  EXPECT_DOUBLE_EQ(s.rms, 1.0);
}

TEST(RoadProfile, ClassifyingATooShortProfileSaysWhatItNeeds) {
  EXPECT_THROW(ClassifyProfile(FlatRoad(50.0, 0.05)), InputError);  // no roughness
  try {
    ClassifyProfile(RoadProfile{0.0, 0.05, std::vector<double>(40, 0.01)});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("classify a longer profile"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::ride
