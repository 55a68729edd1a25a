#include "chassis/steering/power_assist.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"

namespace chassis::steering {
namespace {

HpasParameters Hpas() { return {kPi * 0.02 * 0.02, 90e5, 0.5, 6.0}; }

EpasParameters Epas() {
  EpasParameters e;
  e.gain = 8.0;
  e.deadband_torque = 0.5;
  e.max_assist_torque = 60.0;
  e.speed_factor = LinearTable({0.0, 50 / 3.6, 120 / 3.6}, {1.0, 0.5, 0.25});
  e.motor_reduction = 16.5;
  e.gear_efficiency = 0.85;
  e.motor_efficiency = 0.8;
  e.supply_voltage = 12.0;
  e.lock_to_lock_time = 2.0;
  return e;
}

TEST(Hpas, BoostCharacteristicShape) {
  const auto h = Hpas();
  EXPECT_EQ(BoostPressure(h, 0.4), 0.0);
  EXPECT_NEAR(BoostPressure(h, 0.5 + 0.5 * 5.5), 90e5 / 4.0, 1e-6);  // halfway: a quarter of p_max (parabola)
  EXPECT_EQ(BoostPressure(h, 10.0), 90e5);
  EXPECT_EQ(BoostPressure(h, -10.0), 90e5);
}

// The solution satisfies its own equation T_d + K A p(T_d) = T_m (to the bisection's 1e-12 relative).
TEST(Hpas, DriverTorqueSatisfiesTheBalance) {
  const auto h = Hpas();
  const double K = 0.0023;  // N m per N: a pinion of 4 mm radius at efficiency 0.87
  for (double tm : {0.3, 2.0, 20.0, 120.0}) {
    const auto r = SolveHpas(h, tm, K);
    EXPECT_NEAR(r.driver_torque + K * h.piston_area * BoostPressure(h, r.driver_torque), tm, 1e-9 * tm);
    EXPECT_LE(r.driver_torque, tm);
    EXPECT_NEAR(r.assist_force, (tm - r.driver_torque) / K, 1e-9);
  }
  EXPECT_NEAR(SolveHpas(h, 0.3, K).driver_torque, 0.3, 1e-12);  // below the valve threshold
}

// EPAS map pieces: inside the deadband, the linear piece T_d = (T_m + G T_db) / (1 + G), and saturation.
TEST(Epas, AssistMapPieces) {
  const auto e = Epas();
  EXPECT_EQ(AssistTorque(e, 0.4, 0.0), 0.0);
  EXPECT_NEAR(AssistTorque(e, 2.5, 0.0), 16.0, 1e-12);
  EXPECT_NEAR(AssistTorque(e, 2.5, 50 / 3.6), 8.0, 1e-12);
  EXPECT_NEAR(AssistTorque(e, -2.5, 0.0), -16.0, 1e-12);
  EXPECT_NEAR(AssistTorque(e, 100.0, 0.0), 60.0, 1e-12);
  const double K = 0.01;
  EXPECT_NEAR(SolveEpas(e, 0.4, K, 0.0).driver_torque, 0.4, 1e-15);
  EXPECT_NEAR(SolveEpas(e, 20.0, K, 0.0).driver_torque, (20.0 + 8.0 * 0.5) / 9.0, 1e-12);
  EXPECT_NEAR(SolveEpas(e, 100.0, K, 0.0).driver_torque, 40.0, 1e-12);  // saturated: 100 - 60
  for (double tm : {1.0, 10.0, 50.0, 90.0}) {
    const auto r = SolveEpas(e, tm, K, 20.0);
    EXPECT_NEAR(r.driver_torque + AssistTorque(e, r.driver_torque, 20.0), tm, 1e-9);
  }
}

// Motor sizing arithmetic: T_m = T_a / (n eta_g), omega = 2 pi N / t n, P = T omega, I = P / (eta_m V).
TEST(Epas, MotorSizing) {
  const auto e = Epas();
  const auto m = SizeEpasMotor(e, 33.66, 2.8, 4000.0, 0.15);
  EXPECT_NEAR(m.motor_torque, 33.66 / (16.5 * 0.85), 1e-12);
  EXPECT_NEAR(m.motor_speed, 2 * kPi * 2.8 / 2.0 * 16.5, 1e-12);
  EXPECT_NEAR(m.electrical_power, m.motor_torque * m.motor_speed / 0.8, 1e-9);
  EXPECT_NEAR(m.current, m.electrical_power / 12.0, 1e-12);
  EXPECT_NEAR(m.rack_power, 4000.0 * 0.15 / 2.0, 1e-12);
  EXPECT_TRUE(m.within_map);
  EXPECT_FALSE(SizeEpasMotor(e, 70.0, 2.8, 4000.0, 0.15).within_map);
}

}  // namespace
}  // namespace chassis::steering
