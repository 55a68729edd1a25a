#include "chassis/suspension/wheel_rate.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

void Rate(ParameterChecker& c, const char* key, double v, double max) {
  c.InRange(key, v, Range::Positive(max), Dimension::kStiffness, "N/mm");
}

}  // namespace

double WheelRate(double ks, double mr) {
  ParameterChecker c;
  Rate(c, "spring rate", ks, 1e7);
  c.InRange("motion ratio", mr, Range::Closed(0.05, 3.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  return ks * mr * mr;
}

double SpringRateForWheelRate(double kw, double mr) {
  ParameterChecker c;
  Rate(c, "wheel rate", kw, 1e7);
  c.InRange("motion ratio", mr, Range::Closed(0.05, 3.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  return kw / (mr * mr);
}

double RideRate(double kw, double kt) {
  ParameterChecker c;
  Rate(c, "wheel rate", kw, 1e8);
  Rate(c, "tyre rate", kt, 1e8);
  c.ThrowIfAny();
  return kw * kt / (kw + kt);
}

double NaturalFrequency(double k, double m) {
  ParameterChecker c;
  Rate(c, "rate", k, 1e8);
  c.InRange("mass", m, Range::Positive(1e5), Dimension::kMass, "kg");
  c.ThrowIfAny();
  return std::sqrt(k / m) / (2.0 * kPi);
}

double WheelRateForFrequency(double f, double m, std::optional<double> kt) {
  ParameterChecker c;
  c.InRange("natural frequency", f, Range::Positive(10.0), Dimension::kFrequency, "Hz");
  c.InRange("mass", m, Range::Positive(1e5), Dimension::kMass, "kg");
  if (kt) Rate(c, "tyre rate", *kt, 1e8);
  c.ThrowIfAny();
  const double ride = std::pow(2.0 * kPi * f, 2) * m;
  if (!kt) return ride;
  if (!(ride < *kt))
    throw InputError("a natural frequency of " + FormatQuantity(f, Dimension::kFrequency, "Hz") +
                     " needs a ride rate of " + FormatQuantity(ride, Dimension::kStiffness, "N/mm") +
                     ", at or above the tyre rate " + FormatQuantity(*kt, Dimension::kStiffness, "N/mm") +
                     ": no suspension spring can give it");
  return ride * *kt / (*kt - ride);
}

double SpringRollStiffness(double kw, double t) {
  ParameterChecker c;
  Rate(c, "wheel rate", kw, 1e8);
  c.InRange("track", t, Range{0.3, 3.5, false, true}, Dimension::kLength, "mm");
  c.ThrowIfAny();
  return kw * t * t / 2.0;
}

}  // namespace chassis::suspension
