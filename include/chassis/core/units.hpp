#pragma once
/// @file
/// The one unit table of Chassis. Quantities are SI inside the library; text with units ("1450 kg", "120 km/h",
/// "12 deg") is converted here, where it enters, and formatted here, where it leaves.

#include <string>
#include <string_view>
#include <vector>

namespace chassis::units {

/// Physical dimension of a quantity, which decides the SI unit it is stored in.
enum class Dimension {
  kDimensionless,     ///< 1 (a bare number, or "%")
  kMass,              ///< kg
  kLength,            ///< m
  kTime,              ///< s
  kSpeed,             ///< m/s
  kAcceleration,      ///< m/s^2
  kForce,             ///< N
  kTorque,            ///< N m
  kPower,             ///< W
  kAngularSpeed,      ///< rad/s (rotational speed: rpm, rad/s, Hz = rev/s)
  kAngle,             ///< rad
  kDensity,           ///< kg/m^3
  kArea,              ///< m^2
  kMomentOfInertia,   ///< kg m^2
  kStiffness,         ///< N/m
  kDamping,           ///< N s/m
  kPressure,          ///< Pa (also stress and elastic moduli)
  kFrequency,         ///< Hz (cycles per second, for vibration)
  kAngularStiffness,  ///< N m/rad
  kCorneringStiffness,  ///< N/rad
  kVoltage,           ///< V (electric supply voltage, e.g. of an EPAS motor)
  kVolume,            ///< m^3 (gas volume of an air spring: l, cm^3)
  kQuadraticDrag,     ///< N s^2/m^2 = kg/m (the v^2 coefficient of a road-load law)
  kAnglePerLength,    ///< rad/m (camber gain, bump steer: deg/mm)
  kAnglePerAcceleration,  ///< rad s^2/m (roll gradient, understeer gradient: deg/g)
  kAngularAcceleration,   ///< rad/s^2
  kInverseTime,       ///< 1/s (a rate or gain per second: yaw-rate gain)
  kSpatialFrequency,  ///< cycles/m (road wavenumber)
  kRoadPsd,           ///< m^3 = m^2/(cycles/m) (displacement spectral density of a road over wavenumber)
  kDisplacementPsd,   ///< m^2/Hz
  kAccelerationPsd,   ///< (m/s^2)^2/Hz
  kSecondMomentOfArea,    ///< m^4 (second moment of area, torsion constant)
  kLinearDensity,     ///< kg/m (mass per length of a section)
  kEnergy,            ///< J
  kSpecificEnergy,    ///< J/kg (energy absorbed per mass)
  kIntensity,         ///< W/m^2 (sound intensity)
  kAcousticImpedance,  ///< Pa s/m = rayl (characteristic impedance rho c)
  kAngularDamping,    ///< N m s/rad (torsional damping)
  kCurrent,           ///< A (electric current, e.g. of an EPAS motor)
  kAnglePerForce,     ///< rad/N (compliance steer: deg/kN)
  kAccelerationPerAngle,   ///< m/s^2/rad (lateral-acceleration gain: g/deg)
  kTorquePerAcceleration,  ///< N m s^2/m (steering-torque gradient: N m/g)
  kAccelerationPerLength,  ///< 1/s^2 (acceleration response per metre of road input)
  kVibrationDose,     ///< m/s^1.75 (vibration dose value, ISO 2631-1)
};

/// Name of a dimension for messages, e.g. "mass".
std::string_view DimensionName(Dimension d);

/// The SI unit symbol in which a dimension is stored, e.g. "kg".
std::string_view SiUnit(Dimension d);

/// Unit symbols accepted for a dimension, in the order they are listed in messages, e.g. {"kg", "g", "t"}.
std::vector<std::string> AcceptedUnits(Dimension d);

/// Factor that converts a value in `unit` to SI: value_SI = value * factor.
/// @param unit  a unit symbol of dimension `d` (spaces, '*' and '.' between factors are accepted: "N m", "N*m")
/// @throws chassis::InputError when the unit is unknown or of another dimension; the message lists the accepted units
double ToSiFactor(std::string_view unit, Dimension d);

/// Converts a value in SI to `unit`: value_in_unit = value_SI / ToSiFactor(unit).
/// @throws chassis::InputError as ToSiFactor
double FromSi(double value_si, std::string_view unit, Dimension d);

/// The suffix of a JSON key that holds a value in `unit`, so that every key names its unit (docs/conventions.md):
/// "km/h" -> "kmh", "%" -> "pct", "m/s^2" -> "m_s2", "m/s" -> "m_s", otherwise the unit without spaces and carets
/// and with "_per_" for the slash: "N m" -> "Nm", "m^2" -> "m2", "N/mm" -> "N_per_mm", "N m/deg" -> "Nm_per_deg".
/// A dimensionless number (empty unit) has no suffix.
std::string KeySuffix(std::string_view unit);

/// A number and its unit as split from text, before conversion.
struct QuantityText {
  double number = 0.0;  ///< the numeric part as written
  std::string unit;     ///< the unit part, trimmed; empty for a bare number
};

/// Splits "1450 kg", "0.3g", "-3 deg", "1.2e3 N" into number and unit.
/// @throws chassis::InputError when the text does not begin with a finite number
QuantityText SplitQuantity(std::string_view text);

/// Parses text with a unit into SI, e.g. ParseQuantity("120 km/h", kSpeed) = 33.333... m/s.
/// A bare number is accepted only for kDimensionless; otherwise the error says which units to give.
/// @throws chassis::InputError on a malformed number, a missing or wrong unit
double ParseQuantity(std::string_view text, Dimension d);

/// Parses a road grade into an angle theta in rad: "10%" (tan(theta) = 0.10), "1 in 12" (tan(theta) = 1/12),
/// or an angle "5 deg" / "0.1 rad". A bare number is an error (it is ambiguous).
/// @throws chassis::InputError on malformed text or a grade at or beyond the vertical
double ParseGrade(std::string_view text);

}  // namespace chassis::units
