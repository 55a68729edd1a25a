#include "chassis/core/units.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::units {
namespace {

struct UnitEntry {
  std::string_view symbol;  // canonical spelling, after Normalise()
  Dimension dimension;
  double factor;  // value_SI = value * factor
  bool listed;    // shown in the list of accepted units (aliases are not)
};

constexpr double kDeg = kPi / 180.0;
constexpr double kRpm = 2.0 * kPi / 60.0;
constexpr double kInch = 0.0254;                 // exact, international inch
constexpr double kFoot = 0.3048;                 // exact
constexpr double kPound = 0.45359237;            // exact, avoirdupois pound in kg
constexpr double kPoundForce = kPound * kStandardGravity;
constexpr double kMetricHorsepower = 75.0 * kStandardGravity;    // PS: 75 kgf m/s = 735.49875 W
constexpr double kMechanicalHorsepower = 550.0 * kFoot * kPoundForce;  // hp: 550 ft lbf/s = 745.69987 W
constexpr double kPsi = kPoundForce / (kInch * kInch);

// Every unit Chassis understands. Symbols are matched after Normalise(), so "N*m", "N.m" and "N  m" are "N m".
constexpr std::array kUnits = {
    UnitEntry{"", Dimension::kDimensionless, 1.0, false},
    UnitEntry{"%", Dimension::kDimensionless, 0.01, true},
    UnitEntry{"kg", Dimension::kMass, 1.0, true},
    UnitEntry{"g", Dimension::kMass, 1e-3, true},
    UnitEntry{"t", Dimension::kMass, 1e3, true},
    UnitEntry{"lb", Dimension::kMass, kPound, true},
    UnitEntry{"m", Dimension::kLength, 1.0, true},
    UnitEntry{"mm", Dimension::kLength, 1e-3, true},
    UnitEntry{"cm", Dimension::kLength, 1e-2, true},
    UnitEntry{"km", Dimension::kLength, 1e3, true},
    UnitEntry{"in", Dimension::kLength, kInch, true},
    UnitEntry{"ft", Dimension::kLength, kFoot, true},
    UnitEntry{"s", Dimension::kTime, 1.0, true},
    UnitEntry{"ms", Dimension::kTime, 1e-3, true},
    UnitEntry{"min", Dimension::kTime, 60.0, true},
    UnitEntry{"h", Dimension::kTime, 3600.0, true},
    UnitEntry{"m/s", Dimension::kSpeed, 1.0, true},
    UnitEntry{"km/h", Dimension::kSpeed, 1.0 / 3.6, true},
    UnitEntry{"kph", Dimension::kSpeed, 1.0 / 3.6, false},
    UnitEntry{"mph", Dimension::kSpeed, 1609.344 / 3600.0, true},
    UnitEntry{"m/s^2", Dimension::kAcceleration, 1.0, true},
    UnitEntry{"m/s2", Dimension::kAcceleration, 1.0, false},
    UnitEntry{"g", Dimension::kAcceleration, kStandardGravity, true},
    UnitEntry{"N", Dimension::kForce, 1.0, true},
    UnitEntry{"kN", Dimension::kForce, 1e3, true},
    UnitEntry{"lbf", Dimension::kForce, kPoundForce, true},
    UnitEntry{"N m", Dimension::kTorque, 1.0, true},
    UnitEntry{"Nm", Dimension::kTorque, 1.0, false},
    UnitEntry{"kN m", Dimension::kTorque, 1e3, true},
    UnitEntry{"kNm", Dimension::kTorque, 1e3, false},
    UnitEntry{"lbf ft", Dimension::kTorque, kPoundForce * kFoot, true},
    UnitEntry{"W", Dimension::kPower, 1.0, true},
    UnitEntry{"kW", Dimension::kPower, 1e3, true},
    UnitEntry{"PS", Dimension::kPower, kMetricHorsepower, true},
    UnitEntry{"hp", Dimension::kPower, kMechanicalHorsepower, true},
    UnitEntry{"bhp", Dimension::kPower, kMechanicalHorsepower, false},
    UnitEntry{"rpm", Dimension::kAngularSpeed, kRpm, true},
    UnitEntry{"rev/min", Dimension::kAngularSpeed, kRpm, false},
    UnitEntry{"rad/s", Dimension::kAngularSpeed, 1.0, true},
    UnitEntry{"Hz", Dimension::kAngularSpeed, 2.0 * kPi, true},
    UnitEntry{"rev/s", Dimension::kAngularSpeed, 2.0 * kPi, false},
    UnitEntry{"rad", Dimension::kAngle, 1.0, true},
    UnitEntry{"deg", Dimension::kAngle, kDeg, true},
    UnitEntry{"kg/m^3", Dimension::kDensity, 1.0, true},
    UnitEntry{"kg/m3", Dimension::kDensity, 1.0, false},
    UnitEntry{"m^2", Dimension::kArea, 1.0, true},
    UnitEntry{"m2", Dimension::kArea, 1.0, false},
    UnitEntry{"cm^2", Dimension::kArea, 1e-4, true},
    UnitEntry{"mm^2", Dimension::kArea, 1e-6, true},
    UnitEntry{"kg m^2", Dimension::kMomentOfInertia, 1.0, true},
    UnitEntry{"kg m2", Dimension::kMomentOfInertia, 1.0, false},
    UnitEntry{"N/m", Dimension::kStiffness, 1.0, true},
    UnitEntry{"N/mm", Dimension::kStiffness, 1e3, true},
    UnitEntry{"kN/m", Dimension::kStiffness, 1e3, true},
    UnitEntry{"kN/mm", Dimension::kStiffness, 1e6, true},
    UnitEntry{"N s/m", Dimension::kDamping, 1.0, true},
    UnitEntry{"Ns/m", Dimension::kDamping, 1.0, false},
    UnitEntry{"kN s/m", Dimension::kDamping, 1e3, true},
    UnitEntry{"N s/mm", Dimension::kDamping, 1e3, true},
    UnitEntry{"Pa", Dimension::kPressure, 1.0, true},
    UnitEntry{"kPa", Dimension::kPressure, 1e3, true},
    UnitEntry{"MPa", Dimension::kPressure, 1e6, true},
    UnitEntry{"GPa", Dimension::kPressure, 1e9, true},
    UnitEntry{"bar", Dimension::kPressure, 1e5, true},
    UnitEntry{"psi", Dimension::kPressure, kPsi, true},
    UnitEntry{"N/mm^2", Dimension::kPressure, 1e6, false},
    UnitEntry{"Hz", Dimension::kFrequency, 1.0, true},
    UnitEntry{"kHz", Dimension::kFrequency, 1e3, true},
    UnitEntry{"N m/rad", Dimension::kAngularStiffness, 1.0, true},
    UnitEntry{"N m/deg", Dimension::kAngularStiffness, 1.0 / kDeg, true},
    UnitEntry{"kN m/rad", Dimension::kAngularStiffness, 1e3, true},
    UnitEntry{"N/rad", Dimension::kCorneringStiffness, 1.0, true},
    UnitEntry{"kN/rad", Dimension::kCorneringStiffness, 1e3, true},
    UnitEntry{"N/deg", Dimension::kCorneringStiffness, 1.0 / kDeg, true},
    UnitEntry{"V", Dimension::kVoltage, 1.0, true},
    UnitEntry{"kV", Dimension::kVoltage, 1e3, true},
    UnitEntry{"m^3", Dimension::kVolume, 1.0, true},
    UnitEntry{"m3", Dimension::kVolume, 1.0, false},
    UnitEntry{"l", Dimension::kVolume, 1e-3, true},
    UnitEntry{"L", Dimension::kVolume, 1e-3, false},
    UnitEntry{"cm^3", Dimension::kVolume, 1e-6, true},
    UnitEntry{"cc", Dimension::kVolume, 1e-6, false},
    UnitEntry{"N s^2/m^2", Dimension::kQuadraticDrag, 1.0, true},
    UnitEntry{"kg/m", Dimension::kQuadraticDrag, 1.0, true},
    UnitEntry{"mm^3", Dimension::kVolume, 1e-9, true},
    UnitEntry{"rad/m", Dimension::kAnglePerLength, 1.0, true},
    UnitEntry{"deg/m", Dimension::kAnglePerLength, kDeg, true},
    UnitEntry{"deg/mm", Dimension::kAnglePerLength, kDeg * 1e3, true},
    UnitEntry{"rad s^2/m", Dimension::kAnglePerAcceleration, 1.0, true},
    UnitEntry{"deg/g", Dimension::kAnglePerAcceleration, kDeg / kStandardGravity, true},
    UnitEntry{"rad/g", Dimension::kAnglePerAcceleration, 1.0 / kStandardGravity, true},
    UnitEntry{"rad/s^2", Dimension::kAngularAcceleration, 1.0, true},
    UnitEntry{"deg/s^2", Dimension::kAngularAcceleration, kDeg, true},
    UnitEntry{"1/s", Dimension::kInverseTime, 1.0, true},
    UnitEntry{"cycles/m", Dimension::kSpatialFrequency, 1.0, true},
    UnitEntry{"1/m", Dimension::kSpatialFrequency, 1.0, false},
    UnitEntry{"m^3", Dimension::kRoadPsd, 1.0, true},
    UnitEntry{"cm^3", Dimension::kRoadPsd, 1e-6, true},
    UnitEntry{"m^2/Hz", Dimension::kDisplacementPsd, 1.0, true},
    UnitEntry{"mm^2/Hz", Dimension::kDisplacementPsd, 1e-6, true},
    UnitEntry{"m^2/s^4/Hz", Dimension::kAccelerationPsd, 1.0, true},
    UnitEntry{"m^4", Dimension::kSecondMomentOfArea, 1.0, true},
    UnitEntry{"cm^4", Dimension::kSecondMomentOfArea, 1e-8, true},
    UnitEntry{"mm^4", Dimension::kSecondMomentOfArea, 1e-12, true},
    UnitEntry{"kg/m", Dimension::kLinearDensity, 1.0, true},
    UnitEntry{"g/m", Dimension::kLinearDensity, 1e-3, true},
    UnitEntry{"J", Dimension::kEnergy, 1.0, true},
    UnitEntry{"kJ", Dimension::kEnergy, 1e3, true},
    UnitEntry{"MJ", Dimension::kEnergy, 1e6, true},
    UnitEntry{"J/kg", Dimension::kSpecificEnergy, 1.0, true},
    UnitEntry{"kJ/kg", Dimension::kSpecificEnergy, 1e3, true},
    UnitEntry{"W/m^2", Dimension::kIntensity, 1.0, true},
    UnitEntry{"Pa s/m", Dimension::kAcousticImpedance, 1.0, true},
    UnitEntry{"rayl", Dimension::kAcousticImpedance, 1.0, false},
    UnitEntry{"N m s/rad", Dimension::kAngularDamping, 1.0, true},
    UnitEntry{"A", Dimension::kCurrent, 1.0, true},
    UnitEntry{"rad/N", Dimension::kAnglePerForce, 1.0, true},
    UnitEntry{"deg/kN", Dimension::kAnglePerForce, kDeg * 1e-3, true},
    UnitEntry{"m/s^2/rad", Dimension::kAccelerationPerAngle, 1.0, true},
    UnitEntry{"g/deg", Dimension::kAccelerationPerAngle, kStandardGravity / kDeg, true},
    UnitEntry{"N m s^2/m", Dimension::kTorquePerAcceleration, 1.0, true},
    UnitEntry{"N m/g", Dimension::kTorquePerAcceleration, 1.0 / kStandardGravity, true},
    UnitEntry{"1/s^2", Dimension::kAccelerationPerLength, 1.0, true},
    UnitEntry{"m/s^2/m", Dimension::kAccelerationPerLength, 1.0, false},
    UnitEntry{"m/s^1.75", Dimension::kVibrationDose, 1.0, true},
};

// Canonical spelling of a unit: trimmed, '*', '.' (but a decimal point) and the middle dot between factors
// become one space, runs of spaces collapse, and the superscripts two and three become ^2 and ^3.
std::string Normalise(std::string_view unit) {
  std::string s;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(unit[i]);
    if (c == 0xC2 && i + 1 < unit.size()) {  // UTF-8 two-byte forms: superscripts and the middle dot
      const unsigned char n = static_cast<unsigned char>(unit[i + 1]);
      if (n == 0xB2) { s += "^2"; ++i; continue; }
      if (n == 0xB3) { s += "^3"; ++i; continue; }
      if (n == 0xB7) { s += ' '; ++i; continue; }
      if (n == 0xB0) { s += "deg"; ++i; continue; }  // the degree sign
    }
    // A '.' between two digits is a decimal point of an exponent ("m/s^1.75"), not a product.
    const bool decimal = c == '.' && i > 0 && i + 1 < unit.size() &&
                         std::isdigit(static_cast<unsigned char>(unit[i - 1])) &&
                         std::isdigit(static_cast<unsigned char>(unit[i + 1]));
    if (decimal) {
      s += '.';
      continue;
    }
    if (c == '*' || c == '.' || std::isspace(c)) {
      if (!s.empty() && s.back() != ' ') s += ' ';
      continue;
    }
    s += static_cast<char>(c);
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  // "N /m" and "N/ m": no spaces around a slash.
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == ' ' && ((i + 1 < s.size() && s[i + 1] == '/') || (!out.empty() && out.back() == '/'))) continue;
    out += s[i];
  }
  return out;
}

const UnitEntry* Find(std::string_view normalised, Dimension d) {
  for (const auto& u : kUnits)
    if (u.dimension == d && u.symbol == normalised) return &u;
  return nullptr;
}

std::string AcceptedList(Dimension d) {
  const auto list = AcceptedUnits(d);
  if (list.empty()) return "a bare number";
  if (list.size() == 1) return list.front();
  std::vector<std::string> head(list.begin(), list.end() - 1);
  return text::Join(head) + " or " + list.back();
}

std::string Quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

}  // namespace

std::string_view DimensionName(Dimension d) {
  switch (d) {
    case Dimension::kDimensionless: return "dimensionless number";
    case Dimension::kMass: return "mass";
    case Dimension::kLength: return "length";
    case Dimension::kTime: return "time";
    case Dimension::kSpeed: return "speed";
    case Dimension::kAcceleration: return "acceleration";
    case Dimension::kForce: return "force";
    case Dimension::kTorque: return "torque";
    case Dimension::kPower: return "power";
    case Dimension::kAngularSpeed: return "rotational speed";
    case Dimension::kAngle: return "angle";
    case Dimension::kDensity: return "density";
    case Dimension::kArea: return "area";
    case Dimension::kMomentOfInertia: return "moment of inertia";
    case Dimension::kStiffness: return "stiffness";
    case Dimension::kDamping: return "damping coefficient";
    case Dimension::kPressure: return "pressure";
    case Dimension::kFrequency: return "frequency";
    case Dimension::kAngularStiffness: return "angular stiffness";
    case Dimension::kCorneringStiffness: return "cornering stiffness";
    case Dimension::kVoltage: return "voltage";
    case Dimension::kVolume: return "volume";
    case Dimension::kQuadraticDrag: return "quadratic drag coefficient";
    case Dimension::kAnglePerLength: return "angle per length";
    case Dimension::kAnglePerAcceleration: return "angle per acceleration";
    case Dimension::kAngularAcceleration: return "angular acceleration";
    case Dimension::kInverseTime: return "rate per second";
    case Dimension::kSpatialFrequency: return "spatial frequency";
    case Dimension::kRoadPsd: return "road displacement spectral density";
    case Dimension::kDisplacementPsd: return "displacement spectral density";
    case Dimension::kAccelerationPsd: return "acceleration spectral density";
    case Dimension::kSecondMomentOfArea: return "second moment of area";
    case Dimension::kLinearDensity: return "mass per length";
    case Dimension::kEnergy: return "energy";
    case Dimension::kSpecificEnergy: return "specific energy";
    case Dimension::kIntensity: return "sound intensity";
    case Dimension::kAcousticImpedance: return "acoustic impedance";
    case Dimension::kAngularDamping: return "angular damping coefficient";
    case Dimension::kCurrent: return "electric current";
    case Dimension::kAnglePerForce: return "angle per force";
    case Dimension::kAccelerationPerAngle: return "acceleration per angle";
    case Dimension::kTorquePerAcceleration: return "torque per acceleration";
    case Dimension::kAccelerationPerLength: return "acceleration per length";
    case Dimension::kVibrationDose: return "vibration dose value";
  }
  return "quantity";
}

std::string_view SiUnit(Dimension d) {
  for (const auto& u : kUnits)
    if (u.dimension == d && u.factor == 1.0) return u.symbol;
  return "";
}

std::vector<std::string> AcceptedUnits(Dimension d) {
  std::vector<std::string> out;
  for (const auto& u : kUnits)
    if (u.dimension == d && u.listed) out.emplace_back(u.symbol);
  return out;
}

double ToSiFactor(std::string_view unit, Dimension d) {
  const std::string n = Normalise(unit);
  if (const UnitEntry* u = Find(n, d)) return u->factor;
  // Name the dimension the unit does belong to, when it is a known unit of another kind.
  std::string other;
  for (const auto& u : kUnits)
    if (u.symbol == n && !n.empty()) {
      other = " is a unit of " + std::string(DimensionName(u.dimension));
      break;
    }
  std::vector<std::string> candidates = AcceptedUnits(d);
  const std::string hint = other.empty() ? text::DidYouMean(n, candidates) : std::string();
  throw InputError("unit " + Quoted(unit) + (other.empty() ? " is not known" : other) + hint + "; give a " +
                   std::string(DimensionName(d)) + " in " + AcceptedList(d));
}

double FromSi(double value_si, std::string_view unit, Dimension d) { return value_si / ToSiFactor(unit, d); }

std::string KeySuffix(std::string_view unit) {
  const std::string n = Normalise(unit);
  if (n == "km/h") return "kmh";
  if (n == "%") return "pct";
  if (n == "m/s^2") return "m_s2";
  if (n == "m/s") return "m_s";
  std::string out;
  for (char c : n) {
    if (c == ' ' || c == '^') continue;
    if (c == '/')
      out += "_per_";
    else
      out += c;
  }
  return out;
}

QuantityText SplitQuantity(std::string_view text) {
  const std::string s(text);
  std::size_t start = 0;
  while (start < s.size() && std::isspace(static_cast<unsigned char>(s[start]))) ++start;
  // Only plain decimal numbers: strtod would also take "inf", "nan" and hexadecimal, which are not quantities.
  const char first = start < s.size() ? s[start] : '\0';
  const bool numeric_start = std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' ||
                             first == '.';
  const bool hex = s.find("0x", start) == start || s.find("0X", start) == start;
  char* end = nullptr;
  const double number = numeric_start && !hex ? std::strtod(s.c_str() + start, &end) : 0.0;
  if (!numeric_start || hex || end == s.c_str() + start || !std::isfinite(number))
    throw InputError(Quoted(text) + " does not start with a number");
  std::string unit(end);
  const auto b = unit.find_first_not_of(" \t");
  const auto e = unit.find_last_not_of(" \t");
  unit = b == std::string::npos ? std::string() : unit.substr(b, e - b + 1);
  return QuantityText{number, unit};
}

double ParseQuantity(std::string_view text, Dimension d) {
  const QuantityText q = SplitQuantity(text);
  if (q.unit.empty() && d != Dimension::kDimensionless)
    throw InputError(Quoted(text) + " has no unit; give a " + std::string(DimensionName(d)) + " in " +
                     AcceptedList(d) + ", e.g. \"" + text::FormatNumber(q.number) + " " +
                     AcceptedUnits(d).front() + "\"");
  return q.number * ToSiFactor(q.unit, d);
}

double ParseGrade(std::string_view text) {
  const std::string s(text);
  // "1 in 12": rise of one over a horizontal run of twelve.
  const auto in = s.find(" in ");
  if (in != std::string::npos) {
    const QuantityText rise = SplitQuantity(s.substr(0, in));
    const QuantityText run = SplitQuantity(s.substr(in + 4));
    if (!rise.unit.empty() || !run.unit.empty() || run.number <= 0.0 || rise.number == 0.0)
      throw InputError("grade " + Quoted(text) + " is not of the form \"1 in N\" with N > 0");
    return std::atan(rise.number / run.number);
  }
  const QuantityText q = SplitQuantity(text);
  if (q.unit == "%") return std::atan(q.number / 100.0);
  if (q.unit.empty())
    throw InputError("grade " + Quoted(text) + " has no unit; give it as a percentage (\"10%\"), as \"1 in 12\" or "
                     "as an angle (\"5 deg\")");
  const double angle = q.number * ToSiFactor(q.unit, Dimension::kAngle);
  if (std::abs(angle) >= kPi / 2.0)
    throw InputError("grade " + Quoted(text) + " is at or beyond the vertical; a grade must lie within +/-90 deg");
  return angle;
}

}  // namespace chassis::units
