#include "chassis/core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::units {
namespace {

using D = Dimension;

// Expected factors are the exact definitions (NIST SP 811 appendix B); 1e-12 relative covers one rounding of the
// decimal literals.
void ExpectFactor(const char* text, D d, double si) {
  EXPECT_NEAR(ParseQuantity(text, d), si, 1e-12 * std::abs(si)) << text;
}

TEST(Units, ExactConversionFactors) {
  ExpectFactor("1450 kg", D::kMass, 1450.0);
  ExpectFactor("1 t", D::kMass, 1000.0);
  ExpectFactor("500 g", D::kMass, 0.5);
  ExpectFactor("1 lb", D::kMass, 0.45359237);
  ExpectFactor("2.6 m", D::kLength, 2.6);
  ExpectFactor("550 mm", D::kLength, 0.55);
  ExpectFactor("55 cm", D::kLength, 0.55);
  ExpectFactor("1 km", D::kLength, 1000.0);
  ExpectFactor("1 in", D::kLength, 0.0254);
  ExpectFactor("1 ft", D::kLength, 0.3048);
  ExpectFactor("1 min", D::kTime, 60.0);
  ExpectFactor("1 h", D::kTime, 3600.0);
  ExpectFactor("0.3 s", D::kTime, 0.3);
  ExpectFactor("36 km/h", D::kSpeed, 10.0);
  ExpectFactor("1 mph", D::kSpeed, 0.44704);
  ExpectFactor("1 m/s", D::kSpeed, 1.0);
  ExpectFactor("1 g", D::kAcceleration, 9.80665);
  ExpectFactor("0.3g", D::kAcceleration, 0.3 * 9.80665);
  ExpectFactor("2 m/s^2", D::kAcceleration, 2.0);
  ExpectFactor("2 kN", D::kForce, 2000.0);
  ExpectFactor("200 N m", D::kTorque, 200.0);
  ExpectFactor("200 Nm", D::kTorque, 200.0);
  ExpectFactor("200 N*m", D::kTorque, 200.0);
  ExpectFactor("1 kN m", D::kTorque, 1000.0);
  ExpectFactor("1 kW", D::kPower, 1000.0);
  ExpectFactor("1 PS", D::kPower, 735.49875);
  ExpectFactor("1 hp", D::kPower, 745.69987158227022);
  ExpectFactor("60 rpm", D::kAngularSpeed, 2.0 * kPi);
  ExpectFactor("1 Hz", D::kAngularSpeed, 2.0 * kPi);
  ExpectFactor("1 rad/s", D::kAngularSpeed, 1.0);
  ExpectFactor("180 deg", D::kAngle, kPi);
  ExpectFactor("1 rad", D::kAngle, 1.0);
  ExpectFactor("1.225 kg/m^3", D::kDensity, 1.225);
  ExpectFactor("2.2 m^2", D::kArea, 2.2);
  ExpectFactor("1.1 kg m^2", D::kMomentOfInertia, 1.1);
  ExpectFactor("30 N/mm", D::kStiffness, 30000.0);
  ExpectFactor("22 kN/m", D::kStiffness, 22000.0);
  ExpectFactor("1500 N s/m", D::kDamping, 1500.0);
  ExpectFactor("2.2 bar", D::kPressure, 220000.0);
  ExpectFactor("1 psi", D::kPressure, 6894.757293168361);
  ExpectFactor("1 kPa", D::kPressure, 1000.0);
  ExpectFactor("2.5 l", D::kVolume, 2.5e-3);
  ExpectFactor("2.5 L", D::kVolume, 2.5e-3);
  ExpectFactor("500 cm^3", D::kVolume, 5e-4);
  ExpectFactor("500 cm³", D::kVolume, 5e-4);
  ExpectFactor("0.003 m^3", D::kVolume, 0.003);
  ExpectFactor("12%", D::kDimensionless, 0.12);
  ExpectFactor("0.9", D::kDimensionless, 0.9);
  // The derived dimensions of the results (exact factors: degrees are pi/180, g is 9.80665 m/s^2 by definition).
  ExpectFactor("2 deg/mm", D::kAnglePerLength, 2.0 * kPi / 180.0 * 1e3);
  ExpectFactor("3.5 deg/g", D::kAnglePerAcceleration, 3.5 * kPi / 180.0 / kStandardGravity);
  ExpectFactor("1e6 mm^4", D::kSecondMomentOfArea, 1e-6);
  ExpectFactor("12 cm^4", D::kSecondMomentOfArea, 12e-8);
  ExpectFactor("5 mm^3", D::kVolume, 5e-9);
  ExpectFactor("3 kJ", D::kEnergy, 3000.0);
  ExpectFactor("25 kJ/kg", D::kSpecificEnergy, 25000.0);
  ExpectFactor("413 rayl", D::kAcousticImpedance, 413.0);
  ExpectFactor("2e-6 m^3", D::kRoadPsd, 2e-6);
  ExpectFactor("0.1 cycles/m", D::kSpatialFrequency, 0.1);
  ExpectFactor("0.5 1/s", D::kInverseTime, 0.5);
  ExpectFactor("7.8 kg/m", D::kLinearDensity, 7.8);
  ExpectFactor("0.25 deg/kN", D::kAnglePerForce, 0.25 * kPi / 180.0 / 1e3);
  ExpectFactor("0.5 g/deg", D::kAccelerationPerAngle, 0.5 * kStandardGravity / (kPi / 180.0));
  ExpectFactor("12 N m/g", D::kTorquePerAcceleration, 12.0 / kStandardGravity);
  ExpectFactor("40 A", D::kCurrent, 40.0);
  // A decimal point in an exponent stays one (it is not the '.' of a product such as "N.m").
  ExpectFactor("0.8 m/s^1.75", D::kVibrationDose, 0.8);
  EXPECT_EQ(KeySuffix("m/s^1.75"), "m_per_s1.75");
}

TEST(Units, DerivedUnitsGiveTheKeySuffixesOfTheJsonContract) {
  // A display unit names the JSON key's suffix (report model): these are the suffixes earlier releases wrote.
  EXPECT_EQ(KeySuffix("deg/mm"), "deg_per_mm");
  EXPECT_EQ(KeySuffix("m^3"), "m3");
  EXPECT_EQ(KeySuffix("cycles/m"), "cycles_per_m");
  EXPECT_EQ(KeySuffix("m^2/Hz"), "m2_per_Hz");
  EXPECT_EQ(KeySuffix("mm^4"), "mm4");
}

TEST(Units, SpellingsOfCompoundUnitsAgree) {
  EXPECT_DOUBLE_EQ(ParseQuantity("1 kg m^2", D::kMomentOfInertia), ParseQuantity("1 kg·m²", D::kMomentOfInertia));
  EXPECT_DOUBLE_EQ(ParseQuantity("5 N.m", D::kTorque), 5.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("  5   N   m ", D::kTorque), 5.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("3 N / mm", D::kStiffness), 3000.0);
}

TEST(Units, FromSiInvertsToSi) {
  EXPECT_NEAR(FromSi(ParseQuantity("123.4 km/h", D::kSpeed), "km/h", D::kSpeed), 123.4, 1e-12);
  EXPECT_NEAR(FromSi(kPi / 2, "deg", D::kAngle), 90.0, 1e-12);
}

// The key contract of docs/conventions.md: the JSON keys of the earlier commands (top_speed_kmh, grade_pct,
// acceleration_m_s2, drive_torque_per_wheel_Nm, front_axle_cornering_stiffness_N_per_rad) and of the structures
// issue (torsional_stiffness_Nm_per_deg) follow from their display units.
TEST(Units, KeySuffixNamesTheDisplayUnit) {
  EXPECT_EQ(KeySuffix("km/h"), "kmh");
  EXPECT_EQ(KeySuffix("%"), "pct");
  EXPECT_EQ(KeySuffix("m/s^2"), "m_s2");
  EXPECT_EQ(KeySuffix("m/s\xc2\xb2"), "m_s2");  // the superscript spelling normalises first
  EXPECT_EQ(KeySuffix("N m"), "Nm");
  EXPECT_EQ(KeySuffix("N*m"), "Nm");
  EXPECT_EQ(KeySuffix("N/rad"), "N_per_rad");
  EXPECT_EQ(KeySuffix("N m/deg"), "Nm_per_deg");
  EXPECT_EQ(KeySuffix("m^2"), "m2");
  EXPECT_EQ(KeySuffix("deg"), "deg");
  EXPECT_EQ(KeySuffix(""), "");
}

TEST(Units, BareNumberForDimensionalQuantityNamesTheUnits) {
  try {
    ParseQuantity("1450", D::kMass);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "\"1450\" has no unit; give a mass in kg, g, t or lb, e.g. \"1450 kg\"");
  }
}

TEST(Units, WrongDimensionSaysWhatTheUnitIs) {
  try {
    ParseQuantity("1450 m", D::kMass);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unit \"m\" is a unit of length; give a mass in kg, g, t or lb");
  }
}

TEST(Units, UnknownUnitSuggestsTheClosest) {
  try {
    ParseQuantity("120 kmh", D::kSpeed);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'km/h'?"), std::string::npos) << e.what();
  }
}

TEST(Units, MalformedNumbersAreRejected) {
  for (const char* bad : {"", "kg", "abc kg", "inf kg", "nan kg", "0x10 kg", "  ", "1e999 kg"})
    EXPECT_THROW(ParseQuantity(bad, D::kMass), InputError) << bad;
}

TEST(Units, GradeForms) {
  // tan(theta) = 0.10 for 10 %; "1 in 83.333" is the book's free-wheel slope of 0.6875 deg (section 1.3.3).
  EXPECT_NEAR(ParseGrade("10%"), std::atan(0.10), 1e-15);
  EXPECT_NEAR(ParseGrade("1 in 12"), std::atan(1.0 / 12.0), 1e-15);
  EXPECT_NEAR(ParseGrade("5 deg"), 5.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(ParseGrade("-4%"), -std::atan(0.04), 1e-15);
  EXPECT_NEAR(ParseGrade("1 in 83.333") * 180.0 / kPi, 0.6875, 5e-5);
  EXPECT_THROW(ParseGrade("10"), InputError);
  EXPECT_THROW(ParseGrade("1 in 0"), InputError);
  EXPECT_THROW(ParseGrade("95 deg"), InputError);
  EXPECT_THROW(ParseGrade("10 kg"), InputError);
}

}  // namespace
}  // namespace chassis::units
