#include "chassis/ride/road_events.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

TEST(RoadEvents, BumpIsARaisedCosine) {
  const RoadEvent bump{RoadEventKind::kBump, 10.0, 2.0, 0.08, 0.0, 0.0};
  EXPECT_EQ(EventHeight(bump, 9.9), 0.0);
  EXPECT_NEAR(EventHeight(bump, 10.0), 0.0, 1e-15);
  EXPECT_NEAR(EventHeight(bump, 11.0), 0.08, 1e-15);  // crest at mid-length
  EXPECT_NEAR(EventHeight(bump, 10.5), 0.04, 1e-15);  // (1 - cos(pi/2)) / 2 = 1/2
  EXPECT_EQ(EventHeight(bump, 12.1), 0.0);
}

TEST(RoadEvents, PotholeAndKerb) {
  const RoadEvent hole{RoadEventKind::kPothole, 5.0, 1.0, 0.06, 0.1, 0.0};
  EXPECT_NEAR(EventHeight(hole, 5.5), -0.06, 1e-15);   // flat bottom
  EXPECT_NEAR(EventHeight(hole, 5.05), -0.03, 1e-15);  // half way down the raised-cosine edge
  EXPECT_EQ(EventHeight(hole, 6.2), 0.0);
  const RoadEvent sharp{RoadEventKind::kPothole, 5.0, 1.0, 0.06, 0.0, 0.0};
  EXPECT_NEAR(EventHeight(sharp, 5.0001), -0.06, 1e-15);
  const RoadEvent kerb{RoadEventKind::kKerb, 3.0, 0.0, 0.1, 0.0, 0.0};
  EXPECT_EQ(EventHeight(kerb, 2.999), 0.0);
  EXPECT_EQ(EventHeight(kerb, 3.0), 0.1);
  EXPECT_EQ(EventHeight(kerb, 100.0), 0.1);  // the step is held
  const RoadEvent ramp{RoadEventKind::kKerb, 3.0, 0.0, -0.1, 0.2, 0.0};
  EXPECT_NEAR(EventHeight(ramp, 3.1), -0.05, 1e-15);
}

TEST(RoadEvents, CobblesRepeatAtTheirPitch) {
  const RoadEvent cobbles{RoadEventKind::kCobbles, 0.0, 10.0, 0.02, 0.0, 0.15};
  for (double x = 0.01; x < 9.5; x += 0.37) EXPECT_NEAR(EventHeight(cobbles, x), EventHeight(cobbles, x + 0.15), 1e-12);
  EXPECT_NEAR(EventHeight(cobbles, 0.075), 0.02, 1e-15);  // crest of the first cobble
  EXPECT_NEAR(EventHeight(cobbles, 0.15), 0.0, 1e-15);
}

TEST(RoadEvents, WithEventsAddsToTheSamples) {
  const RoadProfile flat = FlatRoad(20.0, 0.01);
  const RoadProfile p = WithEvents(flat, {{RoadEventKind::kBump, 10.0, 2.0, 0.08, 0.0, 0.0},
                                          {RoadEventKind::kKerb, 15.0, 0.0, 0.1, 0.0, 0.0}});
  EXPECT_NEAR(HeightAt(p, 11.0), 0.08, 1e-12);
  EXPECT_NEAR(HeightAt(p, 18.0), 0.1, 1e-12);
  EXPECT_NEAR(HeightAt(p, 5.0), 0.0, 1e-15);
}

TEST(RoadEvents, BadEventsAreInputErrors) {
  EXPECT_EQ(ParseRoadEventKind("pothole"), RoadEventKind::kPothole);
  try {
    ParseRoadEventKind("bumb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown road event 'bumb' (did you mean 'bump'?): give one of bump, pothole, kerb, cobbles");
  }
  EXPECT_THROW(CheckRoadEvent({RoadEventKind::kBump, 0.0, -1.0, 0.05, 0.0, 0.0}), InputError);
  EXPECT_THROW(CheckRoadEvent({RoadEventKind::kBump, 0.0, 1.0, 2.0, 0.0, 0.0}), InputError);
  EXPECT_THROW(CheckRoadEvent({RoadEventKind::kPothole, 0.0, 1.0, 0.05, 0.6, 0.0}), InputError);
  EXPECT_THROW(CheckRoadEvent({RoadEventKind::kCobbles, 0.0, 1.0, 0.05, 0.0, 0.0}), InputError);
}

}  // namespace
}  // namespace chassis::ride
