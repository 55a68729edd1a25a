#include "chassis/ride/damping_study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/ride/quarter_car_simulation.hpp"
#include "chassis/ride/road_events.hpp"

namespace chassis::ride {
namespace {

const QuarterCarParameters kCar{317.5, 45.4, 22e3, 192e3, 1500.0, 0.0};

TEST(DampingStudy, OptimaMatchAFineGridAndComfortWantsLessDamping) {
  // Second method for the golden-section optima: a 400-point logarithmic grid of C_s (step 0.8 %); the optima agree
  // within two grid steps. The classic trade-off: the damping best for comfort is below the damping best for road
  // holding.
  const RoadSpectrum road = IsoRoadSpectrum(RoadClass::kC);
  const DampingStudy s = StudyDamping(kCar, road);
  ASSERT_EQ(s.points.size(), 16u);
  ASSERT_EQ(s.optima.size(), 1u);
  const DampingOptimum& o = s.optima[0];
  double best_comfort = 1e300, c_comfort = 0.0, best_tyre = 1e300, c_tyre = 0.0;
  for (int i = 0; i < 400; ++i) {
    QuarterCarParameters q = kCar;
    q.damping = 100.0 * std::pow(100.0, i / 399.0);  // 100 to 10000 N s/m
    const QuarterCarRms r = SpectralRms(q, road);
    if (r.weighted_acceleration < best_comfort) best_comfort = r.weighted_acceleration, c_comfort = q.damping;
    if (r.dynamic_tyre_load < best_tyre) best_tyre = r.dynamic_tyre_load, c_tyre = q.damping;
  }
  EXPECT_NEAR(o.comfort_damping, c_comfort, 0.016 * c_comfort);
  EXPECT_NEAR(o.road_holding_damping, c_tyre, 0.016 * c_tyre);
  EXPECT_LE(o.comfort_value, best_comfort * (1 + 1e-9));
  EXPECT_LE(o.road_holding_value, best_tyre * (1 + 1e-9));
  EXPECT_LT(o.comfort_damping, o.road_holding_damping);
}

TEST(DampingStudy, CarpetOverSpringRates) {
  // Softer springs give a better best comfort (the body frequency falls into the Wk trough near 1-2 Hz) and need
  // more working space at the same damping ratio.
  DampingStudyOptions o;
  o.spring_rates = {15e3, 22e3, 35e3};
  o.damper_rates = {800.0, 1500.0, 3000.0};
  const DampingStudy s = StudyDamping(kCar, IsoRoadSpectrum(RoadClass::kC), o);
  ASSERT_EQ(s.points.size(), 9u);
  ASSERT_EQ(s.optima.size(), 3u);
  EXPECT_LT(s.optima[0].comfort_value, s.optima[1].comfort_value);
  EXPECT_LT(s.optima[1].comfort_value, s.optima[2].comfort_value);
  EXPECT_EQ(s.points[4].spring_rate, 22e3);
  EXPECT_EQ(s.points[4].damper_rate, 1500.0);
  EXPECT_NEAR(s.points[4].weighted_acceleration, SpectralRms(kCar, IsoRoadSpectrum(RoadClass::kC)).weighted_acceleration,
              1e-12);
  EXPECT_THROW(StudyDamping(kCar, IsoRoadSpectrum(RoadClass::kC), DampingStudyOptions{{-1.0}, {}, {}}), InputError);
}

TEST(DampingStudy, WheelHopSpeedOnCobbles) {
  // v = f_hop p: 10.935 Hz x 0.15 m = 1.640 m/s. Second method in the time domain: over 40 m of 10 mm cobbles the
  // dynamic tyre load peaks, among speeds 3-9 km/h, within 10 % of that speed (the damped tyre-load resonance of
  // the coupled car lies close to the undamped wheel-hop frequency).
  const double v_hop = WheelHopSpeed(kCar, 0.15);
  EXPECT_NEAR(v_hop, UndampedModes(kCar).wheel_hop.frequency * 0.15, 1e-12);
  const RoadProfile road = WithEvents(FlatRoad(60.0, 0.005), {RoadEvent{RoadEventKind::kCobbles, 5.0, 40.0, 0.01, 0.0, 0.15}});
  double best = 0.0, v_best = 0.0;
  for (double kmh = 3.0; kmh <= 9.0; kmh += 0.25) {
    SimulationOptions o;
    o.speed = kmh / 3.6;
    o.lift_off = false;
    o.settle_time = 0.0;
    o.record = false;
    o.evaluate_comfort = false;
    o.duration = 45.0 / o.speed;
    const QuarterCarSimulation t = SimulateQuarterCar(kCar, road, o);
    if (t.dynamic_tyre_load_rms > best) best = t.dynamic_tyre_load_rms, v_best = o.speed;
  }
  EXPECT_NEAR(v_best, v_hop, 0.1 * v_hop);
  EXPECT_THROW(WheelHopSpeed(kCar, 0.0), InputError);
}

}  // namespace
}  // namespace chassis::ride
