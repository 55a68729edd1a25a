#include "chassis/suspension/load_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

// The book's worked example of Sect. 3.8 (p. 174): sprung mass 1280 kg, tracks 1.46 m, roll centres 0.07 m
// (front) and 0.32 m (rear), 54 % of the sprung mass on the front axle (b_s / L = 0.54), roll moment arm d =
// 0.365 m (so h_s = 0.07 + 0.25 * 0.46 + 0.365 = 0.55 m), total roll stiffness 28650 N m/rad, unsprung 140 kg
// at 0.28 m (front) and 180 kg at 0.30 m (rear), A_y = 0.6 g with g = 9.81. The front/rear split of the roll
// stiffness is not in the excerpt; 20000 / 8650 N m/rad is taken, and only the total elastic part is
// compared.
struct BookExample {
  SprungMass sprung{1280.0, 0.55, 0.46 * 2.6, 2.6};
  AxleRoll front{1.46, 0.07, 20000.0, 140.0, 0.28};
  AxleRoll rear{1.46, 0.32, 8650.0, 180.0, 0.30};
  LateralLoadTransferOptions options{true, 9.81};
};

TEST(LoadTransfer, BookExampleGeometricAndUnsprungParts) {
  const BookExample b;
  const LateralLoadTransfer t = AnalyseLateralLoadTransfer(b.sprung, b.front, b.rear, 0.6 * 9.81, b.options);
  EXPECT_NEAR(t.roll_moment_arm, 0.365, 1e-12);
  // Printed to the newton: +-0.5 N.
  EXPECT_NEAR(t.front.geometric, 195.0, 0.5);
  EXPECT_NEAR(t.rear.geometric, 760.0, 0.5);
  EXPECT_NEAR(t.front.unsprung, 158.0, 0.5);
  EXPECT_NEAR(t.rear.unsprung, 218.0, 0.5);
  // Book Eq. 3.18: k_phi = 0.0194 rad/(m s^-2) = 10.9 deg/g (printed to 3 digits).
  EXPECT_NEAR(t.roll_gradient, 0.0194, 0.00005);
  EXPECT_NEAR(t.roll_gradient * 9.81 * 180.0 / kPi, 10.9, 0.05);
  // The book's elastic parts, 1556 + 671 = 2227 N together; its rounded roll angle gives 1 % of slack.
  EXPECT_NEAR(t.front.elastic + t.rear.elastic, 2227.0, 0.01 * 2227.0);
}

// Property: the moments of the transfers balance the inertia and the displaced weight,
// sum dF T = m A_y h + m_s g d phi, for any roll stiffness split (identity of the method, 1e-9 relative).
TEST(LoadTransfer, PartsBalanceTheOverturningMoment) {
  const BookExample b;
  const double ay = 0.6 * 9.81;
  for (double split : {0.2, 0.5, 0.7, 0.9}) {
    AxleRoll f = b.front, r = b.rear;
    f.roll_stiffness = 28650.0 * split;
    r.roll_stiffness = 28650.0 * (1.0 - split);
    const LateralLoadTransfer t = AnalyseLateralLoadTransfer(b.sprung, f, r, ay, b.options);
    const double moment = t.front.total * f.track + t.rear.total * r.track;
    const double m = b.sprung.mass + f.unsprung_mass + r.unsprung_mass;
    const double mh = b.sprung.mass * b.sprung.cg_height + f.unsprung_mass * f.unsprung_cg_height +
                      r.unsprung_mass * r.unsprung_cg_height;
    EXPECT_NEAR(moment, ay * mh + b.sprung.mass * 9.81 * t.roll_moment_arm * t.roll_angle, 1e-9 * moment);
    EXPECT_GT(m, 0.0);
    // A stiffer front takes a larger share of the elastic transfer.
    EXPECT_NEAR(t.front.elastic / (t.front.elastic + t.rear.elastic), split, 1e-12);
  }
}

// A rigid vehicle (book chapter 1): with (nearly) infinite roll stiffness the three parts together are
// m A_y h / T for equal tracks. Roll stiffness 1e9 N m/rad leaves phi ~ 1e-6 rad: 1e-5 relative.
TEST(LoadTransfer, RigidVehicleGivesMAyHOverT) {
  const BookExample b;
  AxleRoll f = b.front, r = b.rear;
  f.roll_stiffness = 6e8;
  r.roll_stiffness = 4e8;
  const double ay = 0.7 * kStandardGravity;
  const LateralLoadTransfer t = AnalyseLateralLoadTransfer(b.sprung, f, r, ay);
  const double m = b.sprung.mass + f.unsprung_mass + r.unsprung_mass;
  const double h = (b.sprung.mass * b.sprung.cg_height + f.unsprung_mass * f.unsprung_cg_height +
                    r.unsprung_mass * r.unsprung_cg_height) /
                   m;
  EXPECT_NEAR(t.front.total + t.rear.total, m * ay * h / 1.46, 1e-5 * m * ay * h / 1.46);
  EXPECT_LT(std::abs(t.roll_angle), 1e-5);
}

// Zero lateral acceleration: no transfer, static loads that sum to the weight (1e-9).
TEST(LoadTransfer, NoAccelerationNoTransferAndLoadsSumToTheWeight) {
  const BookExample b;
  const LateralLoadTransfer t = AnalyseLateralLoadTransfer(b.sprung, b.front, b.rear, 0.0, b.options);
  EXPECT_EQ(t.front.total, 0.0);
  EXPECT_EQ(t.rear.total, 0.0);
  EXPECT_NEAR(2.0 * (t.front.static_wheel_load + t.rear.static_wheel_load), (1280.0 + 320.0) * 9.81, 1e-9);
}

TEST(LoadTransfer, WithoutTheCgShiftTheGradientIsTheSimpleRatio) {
  const BookExample b;
  LateralLoadTransferOptions o = b.options;
  o.roll_cg_shift = false;
  const LateralLoadTransfer t = AnalyseLateralLoadTransfer(b.sprung, b.front, b.rear, 1.0, o);
  EXPECT_NEAR(t.roll_gradient, 1280.0 * 0.365 / 28650.0, 1e-15);
}

TEST(LoadTransfer, SprungMassOfAVehicle) {
  mechanics::Vehicle v;
  v.mass.total = 1600.0;
  v.mass.cg_height = 0.52;
  v.mass.cg_to_front_axle = 1.1;
  v.dimensions.wheelbase = 2.6;
  const AxleRoll f{1.5, 0.05, 30000, 80.0, 0.30}, r{1.5, 0.1, 20000, 100.0, 0.31};
  const SprungMass s = SprungMassOf(v, f, r);
  EXPECT_NEAR(s.mass, 1420.0, 1e-12);
  // Moments about the front axle and the ground are kept (identities).
  EXPECT_NEAR(s.mass * s.cg_to_front_axle + 100.0 * 2.6, 1600.0 * 1.1, 1e-9);
  EXPECT_NEAR(s.mass * s.cg_height + 80.0 * 0.30 + 100.0 * 0.31, 1600.0 * 0.52, 1e-9);
  const AxleRoll heavy{1.5, 0.05, 30000, 900.0, 0.30};
  EXPECT_THROW(SprungMassOf(v, heavy, heavy), InputError);
}

TEST(LoadTransfer, TooSoftInRollIsAnInputError) {
  const BookExample b;
  AxleRoll f = b.front, r = b.rear;
  f.roll_stiffness = 2000.0;
  r.roll_stiffness = 2000.0;  // below m_s g d = 4583 N m/rad
  try {
    AnalyseLateralLoadTransfer(b.sprung, f, r, 5.0, b.options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the body would roll over on its springs"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(AnalyseLateralLoadTransfer(b.sprung, b.front, b.rear, -1.0), InputError);
}

}  // namespace
}  // namespace chassis::suspension
