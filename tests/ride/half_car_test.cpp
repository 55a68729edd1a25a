#include "chassis/ride/half_car.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/ride/half_car_response.hpp"
#include "chassis/ride/quarter_car_response.hpp"

namespace chassis::ride {
namespace {

HalfCarParameters Car() { return HalfCarParameters{}; }

TEST(HalfCar, PitchBounceRootsSolveTheDeterminant) {
  // The closed-form roots make (alpha - w^2)(gamma - w^2) - beta^2 / k^2 vanish, and the nodes are where the mode's
  // motion z + x theta is zero: (alpha - w^2) Z + beta Theta = 0 gives x = beta / (alpha - w^2).
  const HalfCarParameters p = Car();
  const PitchBounce r = AnalysePitchBounce(p);
  const double kf = r.front_ride_rate, kr = r.rear_ride_rate, m = p.sprung_mass, a = p.cg_to_front, b = p.cg_to_rear;
  const double k2 = p.pitch_inertia / m;
  const double alpha = (kf + kr) / m, beta = (kf * a - kr * b) / m, gamma = (kf * a * a + kr * b * b) / (m * k2);
  for (const auto* md : {&r.lower, &r.upper}) {
    const double w2 = std::pow(2 * kPi * md->frequency, 2);
    EXPECT_NEAR((alpha - w2) * (gamma - w2) - beta * beta / k2, 0.0, 1e-9 * alpha * gamma);
    EXPECT_NEAR(md->node, beta / (alpha - w2), 1e-9);
  }
  EXPECT_EQ(r.lower.name, "bounce");
  EXPECT_FALSE(r.lower.node_in_wheelbase);
  EXPECT_EQ(r.upper.name, "pitch");
  EXPECT_TRUE(r.upper.node_in_wheelbase);
}

TEST(HalfCar, DynamicIndexOnePutsTheNodesOnTheAxles) {
  // DI = k^2 / (a b) = 1 decouples front and rear: each end bounces on its own spring, the other end's axle is the
  // node, and the frequencies are the uncoupled front and rear ones (identity of the closed form, 1e-9).
  HalfCarParameters p = Car();
  p.pitch_inertia = p.sprung_mass * p.cg_to_front * p.cg_to_rear;
  const PitchBounce r = AnalysePitchBounce(p);
  EXPECT_NEAR(r.dynamic_index, 1.0, 1e-12);
  const double nodes[2] = {r.lower.node, r.upper.node};
  EXPECT_NEAR(std::min(nodes[0], nodes[1]), -p.cg_to_rear, 1e-9);
  EXPECT_NEAR(std::max(nodes[0], nodes[1]), p.cg_to_front, 1e-9);
  const double fs[2] = {r.lower.frequency, r.upper.frequency};
  EXPECT_NEAR(std::min(fs[0], fs[1]), std::min(r.front_frequency, r.rear_frequency), 1e-9);
  EXPECT_NEAR(std::max(fs[0], fs[1]), std::max(r.front_frequency, r.rear_frequency), 1e-9);
}

TEST(HalfCar, SymmetricCarHasPureHeaveAndPitch) {
  HalfCarParameters p = Car();
  p.cg_to_front = p.cg_to_rear = 1.3;
  p.rear_spring = p.front_spring;
  p.rear_tyre = p.front_tyre;
  const PitchBounce r = AnalysePitchBounce(p);
  // beta = 0: heave sqrt((K_f + K_r) / M), pitch sqrt((K_f a^2 + K_r b^2) / I), nodes at infinity and the CG.
  const double k = r.front_ride_rate;
  EXPECT_NEAR(r.bounce_frequency, std::sqrt(2 * k / p.sprung_mass) / (2 * kPi), 1e-12);
  EXPECT_NEAR(r.pitch_frequency, std::sqrt(2 * k * 1.3 * 1.3 / p.pitch_inertia) / (2 * kPi), 1e-12);
}

TEST(HalfCar, FourDofModesTendToThePitchBounceOnes) {
  // Second method: the 8x8 state-matrix eigenvalues (Eigen) of the 4-DOF car with light wheels (0.5 kg), rigid
  // tyres (1e9 N/m) and no damping tend to the 2-DOF ride-rate frequencies (the wheel hop goes to kHz); 1e-3.
  HalfCarParameters p = Car();
  p.front_damping = p.rear_damping = 0.0;
  p.front_unsprung_mass = p.rear_unsprung_mass = 0.5;
  p.front_tyre = p.rear_tyre = 1e9;
  const PitchBounce r = AnalysePitchBounce(p);
  const auto modes = HalfCarModes(p);
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_NEAR(modes[0].natural_frequency, r.lower.frequency, 1e-3 * r.lower.frequency);
  EXPECT_NEAR(modes[1].natural_frequency, r.upper.frequency, 1e-3 * r.upper.frequency);
  EXPECT_GT(modes[2].natural_frequency, 100.0);
  EXPECT_EQ(modes[0].dominant, "heave");
  EXPECT_EQ(modes[1].dominant, "pitch");
}

TEST(HalfCar, OlleyCriteria) {
  // A car laid out to Olley's rules: front ride rate 35 % below the rear, dynamic index 0.95: bounce 0.99 Hz with
  // its node 1.55 m behind the CG (behind the rear axle), pitch 1.22 Hz about a node 1.03 m ahead of the CG.
  HalfCarParameters p = Car();
  p.sprung_mass = 1200.0;
  p.pitch_inertia = 0.95 * 1200.0 * 1.2 * 1.4;
  p.front_spring = 0.65 * 34e3;
  p.rear_spring = 34e3;
  PitchBounce r = AnalysePitchBounce(p, 1.1);
  ASSERT_EQ(r.olley.size(), 4u);
  for (const auto& c : r.olley) EXPECT_TRUE(c.pass) << c.criterion << ": " << c.detail;
  // Stiff, front-heavy springing breaks the first and third.
  p.front_spring = 90e3;
  p.rear_spring = 60e3;
  r = AnalysePitchBounce(p);
  ASSERT_EQ(r.olley.size(), 3u);
  EXPECT_FALSE(r.olley[0].pass);
  EXPECT_FALSE(r.olley[2].pass);
}

TEST(HalfCar, WheelbaseFilteringCancelsHeaveAndPitch) {
  // A symmetric car: the front and rear inputs, a wheelbase apart, cancel in heave at f = v / (2L) (the rear is in
  // antiphase) and in pitch at f = v / L (in phase). Identities of the linear model, 1e-10.
  HalfCarParameters p = Car();
  p.cg_to_front = p.cg_to_rear = 1.3;
  p.rear_spring = p.front_spring;
  p.rear_tyre = p.front_tyre;
  p.rear_damping = p.front_damping;
  p.rear_unsprung_mass = p.front_unsprung_mass;
  const double v = 20.0, L = 2.6;
  const HalfCarFrf h = HalfCarResponse(p, v, v / (2 * L));
  EXPECT_LT(std::abs(h.heave), 1e-10);
  EXPECT_NEAR(h.heave_filter, 0.0, 1e-12);
  const HalfCarFrf q = HalfCarResponse(p, v, v / L);
  EXPECT_LT(std::abs(q.pitch), 1e-10);
  // Low frequency: the car follows the road, heave -> 1, pitch -> 0.
  const HalfCarFrf low = HalfCarResponse(p, v, 1e-4);
  EXPECT_NEAR(std::abs(low.heave), 1.0, 1e-5);
  EXPECT_LT(std::abs(low.pitch), 1e-4);
}

TEST(HalfCar, DecoupledHalfCarIsTwoQuarterCars) {
  // Second method: with DI = 1 the ends are independent, so the front axle of the half car is a quarter car of
  // sprung mass M b / L (the same road, no delay needed) and the rear one of M a / L. The spectral r.m.s. of the front
  // tyre load and of the vertical acceleration above the front axle equal the quarter car's (per axle) within the
  // integration error, 0.2 % (different grids).
  HalfCarParameters p = Car();
  p.pitch_inertia = p.sprung_mass * p.cg_to_front * p.cg_to_rear;
  const RoadSpectrum road = IsoRoadSpectrum(RoadClass::kC);
  HalfCarRmsOptions o;
  o.front_seat = p.cg_to_front;
  o.rear_seat = -p.cg_to_rear;
  const HalfCarRms h = HalfCarSpectralRms(p, road, o);
  const double L = p.cg_to_front + p.cg_to_rear;
  const QuarterCarParameters front{p.sprung_mass * p.cg_to_rear / L, p.front_unsprung_mass, p.front_spring,
                                   p.front_tyre, p.front_damping, 0.0};
  const QuarterCarParameters rear{p.sprung_mass * p.cg_to_front / L, p.rear_unsprung_mass, p.rear_spring, p.rear_tyre,
                                  p.rear_damping, 0.0};
  SpectralOptions so;
  so.speed = o.speed;
  const QuarterCarRms qf = SpectralRms(front, road, so), qr = SpectralRms(rear, road, so);
  EXPECT_NEAR(h.front_tyre_load, qf.dynamic_tyre_load, 2e-3 * qf.dynamic_tyre_load);
  EXPECT_NEAR(h.rear_tyre_load, qr.dynamic_tyre_load, 2e-3 * qr.dynamic_tyre_load);
  EXPECT_NEAR(h.front_seat_acceleration, qf.body_acceleration, 2e-3 * qf.body_acceleration);
  EXPECT_NEAR(h.front_seat_weighted, qf.weighted_acceleration, 2e-3 * qf.weighted_acceleration);
  EXPECT_NEAR(h.rear_travel, qr.suspension_travel, 2e-3 * qr.suspension_travel);
}

TEST(HalfCar, BadInput) {
  HalfCarParameters p = Car();
  p.front_spring = -1.0;
  EXPECT_THROW(AnalysePitchBounce(p), InputError);
  EXPECT_THROW(HalfCarResponse(Car(), 0.0, 1.0), InputError);
  p = Car();
  p.rear_damping = 0.0;
  EXPECT_THROW(HalfCarSpectralRms(p, IsoRoadSpectrum(RoadClass::kC)), InputError);
}

}  // namespace
}  // namespace chassis::ride
