// The full-car ride model built from a vehicle file with [suspension] sections (ride/vehicle_ride.hpp).

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/io/vehicle_file.hpp"
#include "chassis/ride/full_car_simulation.hpp"
#include "chassis/ride/vehicle_ride.hpp"
#include "chassis/suspension/suspension_analysis.hpp"

namespace chassis::io {
namespace {

const std::string kHatchback = std::string(CHASSIS_SOURCE_DIR) + "/tests/cli/data/suspension_hatchback.toml";

TEST(RideVehicle, HatchbackBecomesASevenDofCar) {
  const VehicleFile f = LoadVehicleFile(kHatchback, {});
  ASSERT_TRUE(f.suspension.has_value());
  const ride::VehicleRide r = ride::FullCarFromVehicle(f.vehicle, *f.suspension);
  const auto& s = *f.suspension;
  // The sprung mass is the total less the four unsprung masses (identity).
  EXPECT_NEAR(r.car.sprung_mass, f.vehicle.mass.total - 2 * (s.front.unsprung_mass + s.rear.unsprung_mass), 1e-9);
  EXPECT_NEAR(r.car.cg_to_front + r.car.cg_to_rear, f.vehicle.dimensions.wheelbase, 1e-12);
  // Rates and bars from the suspension analysis.
  const auto analysis = suspension::AnalyseSuspension(f.vehicle, s);
  EXPECT_DOUBLE_EQ(r.car.front.wheel_rate, analysis.front.rates.wheel_rate);
  EXPECT_DOUBLE_EQ(r.car.rear.bar_roll_stiffness, analysis.rear.rates.bar_roll_stiffness);
  EXPECT_DOUBLE_EQ(r.car.front.tyre_rate, *s.front.tyre_rate);
  // The front damper (bilinear, in the strut) referred to the wheel: rates times MR^2.
  const double mr = analysis.front.rates.damper_motion_ratio.value_or(1.0);
  EXPECT_NEAR(r.car.front.damper.bump, s.front.damper->bump_coefficient * mr * mr, 1e-9);
  EXPECT_NEAR(r.car.front.damper.bump_knee, s.front.damper->knee_velocity / mr, 1e-12);
  // The estimated inertias and the linearised digressive rear damper are noted.
  bool inertia_note = false, damper_note = false;
  for (const auto& n : r.notes) {
    inertia_note |= n.find("pitch inertia estimated") != std::string::npos;
    damper_note |= n.find("suspension.rear.damper") != std::string::npos;
  }
  EXPECT_TRUE(inertia_note);
  EXPECT_TRUE(damper_note);
  // Its heave mode lies near the corner natural frequencies of the suspension analysis (within 15 %: pitch
  // coupling and the estimated inertia move it).
  const auto modes = ride::FullCarModes(r.car);
  const double fc = 0.5 * (*analysis.front.rates.natural_frequency + *analysis.rear.rates.natural_frequency);
  int heave = 0;
  for (const auto& m : modes) {
    if (m.dominant != "heave") continue;
    ++heave;
    EXPECT_NEAR(m.frequency, fc, 0.15 * fc);
  }
  EXPECT_EQ(heave, 1);
}

TEST(RideVehicle, RunsOnATwoTrackRoad) {
  const VehicleFile f = LoadVehicleFile(kHatchback, {});
  const ride::VehicleRide r = ride::FullCarFromVehicle(f.vehicle, *f.suspension, {1800.0, 450.0});
  EXPECT_DOUBLE_EQ(r.car.pitch_inertia, 1800.0);
  EXPECT_DOUBLE_EQ(r.car.roll_inertia, 450.0);
  ride::SynthesisOptions so;
  so.length = 1000.0;
  const auto road = ride::GenerateTwoTracks(ride::IsoRoadSpectrum(ride::RoadClass::kC), f.vehicle.dimensions.track_front, so);
  const ride::FullCarSimulation t = ride::SimulateFullCar(r.car, road);
  EXPECT_GT(t.seat_acceleration_rms, 0.1);
  EXPECT_LT(std::abs(t.energy_residual), 1e-5 * t.road_work);
}

TEST(RideVehicle, MissingTyreRateIsNamed) {
  VehicleFile f = LoadVehicleFile(kHatchback, {});
  f.suspension->rear.tyre_rate.reset();
  try {
    ride::FullCarFromVehicle(f.vehicle, *f.suspension);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("suspension.rear.tyre_rate is needed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::io
