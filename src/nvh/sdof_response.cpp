#include "chassis/nvh/sdof_response.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {
namespace {

using units::Dimension;

struct Normalised {
  double wn;    // rad/s
  double zeta;  // damping ratio
  double r;     // frequency ratio
};

Normalised Normalise(const ride::SdofParameters& p, double frequency) {
  ride::CheckSdof(p);
  ParameterChecker c;
  c.InRange("frequency", frequency, Range::NonNegative(1e6), Dimension::kFrequency, "Hz");
  c.ThrowIfAny();
  const double wn = std::sqrt(p.stiffness / p.mass);
  return {wn, p.damping / (2.0 * std::sqrt(p.stiffness * p.mass)), 2.0 * kPi * frequency / wn};
}

void CheckAmplitude(const char* key, double value, Dimension d, const char* unit) {
  ParameterChecker c;
  c.InRange(key, value, Range::NonNegative(1e12), d, unit);
  c.ThrowIfAny();
}

}  // namespace

HarmonicResponse ForceResponse(const ride::SdofParameters& p, double force_amplitude, double frequency) {
  const Normalised n = Normalise(p, frequency);
  CheckAmplitude("force_amplitude", force_amplitude, Dimension::kForce, "N");
  HarmonicResponse out;
  out.frequency_ratio = n.r;
  out.amplitude = force_amplitude / p.stiffness * ride::DynamicMagnification(n.r, n.zeta);
  out.relative_amplitude = out.amplitude;
  out.phase_lag = ride::PhaseLag(n.r, n.zeta);
  out.transmissibility = ride::Transmissibility(n.r, n.zeta);
  out.transmitted_force = force_amplitude * out.transmissibility;
  return out;
}

HarmonicResponse BaseMotionResponse(const ride::SdofParameters& p, double base_amplitude, double frequency) {
  const Normalised n = Normalise(p, frequency);
  CheckAmplitude("base_amplitude", base_amplitude, Dimension::kLength, "mm");
  const double two_zr = 2.0 * n.zeta * n.r;
  HarmonicResponse out;
  out.frequency_ratio = n.r;
  out.transmissibility = ride::Transmissibility(n.r, n.zeta);
  out.amplitude = base_amplitude * out.transmissibility;
  out.relative_amplitude = base_amplitude * n.r * n.r * ride::DynamicMagnification(n.r, n.zeta);
  out.phase_lag = std::atan2(two_zr * n.r * n.r, 1.0 - n.r * n.r + two_zr * two_zr);
  out.transmitted_force = p.stiffness * out.relative_amplitude * std::sqrt(1.0 + two_zr * two_zr);
  return out;
}

double ForcedResponseFromRest(const ride::SdofParameters& p, double force_amplitude, double frequency, double time) {
  const HarmonicResponse h = ForceResponse(p, force_amplitude, frequency);
  ParameterChecker c;
  c.InRange("time", time, Range::NonNegative(1e6), Dimension::kTime, "s");
  c.ThrowIfAny();
  const double w = 2.0 * kPi * frequency;
  const double particular = h.amplitude * std::sin(w * time - h.phase_lag);
  // The complementary function cancels the particular integral's initial displacement and velocity.
  const double x0 = h.amplitude * std::sin(h.phase_lag), v0 = -h.amplitude * w * std::cos(h.phase_lag);
  return particular + ride::FreeResponse(p, x0, v0, time);
}

namespace {
void CheckHysteretic(double r, double eta) {
  ParameterChecker c;
  c.InRange("frequency_ratio", r, Range::NonNegative(1e6), Dimension::kDimensionless, "");
  c.InRange("loss_factor", eta, Range::NonNegative(2.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
}
}  // namespace

double HystereticMagnification(double r, double eta) {
  CheckHysteretic(r, eta);
  const double d = (1.0 - r * r) * (1.0 - r * r) + eta * eta;
  if (d == 0.0) throw InputError("loss_factor = 0 at frequency_ratio = 1: the undamped response is unbounded");
  return 1.0 / std::sqrt(d);
}

double HystereticTransmissibility(double r, double eta) {
  return std::sqrt(1.0 + eta * eta) * HystereticMagnification(r, eta);
}

HalfPowerPoints HalfPower(double z) {
  ParameterChecker c;
  c.InRange("damping_ratio", z, Range::Positive(0.38), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  const double centre = 1.0 - 2.0 * z * z, half = 2.0 * z * std::sqrt(1.0 - z * z);
  HalfPowerPoints h;
  h.lower_ratio = std::sqrt(centre - half);
  h.upper_ratio = std::sqrt(centre + half);
  h.bandwidth = h.upper_ratio - h.lower_ratio;
  h.quality_factor = 1.0 / (2.0 * z);
  return h;
}

HalfPowerEstimate DampingFromHalfPower(double f1, double f2) {
  ParameterChecker c;
  c.InRange("lower_frequency", f1, Range::Positive(1e6), Dimension::kFrequency, "Hz");
  c.InRange("upper_frequency", f2, Range::Positive(1e6), Dimension::kFrequency, "Hz");
  c.ThrowIfAny();
  if (!(f2 > f1))
    throw InputError("upper_frequency = " + FormatQuantity(f2, Dimension::kFrequency, "Hz") +
                     " must be above lower_frequency = " + FormatQuantity(f1, Dimension::kFrequency, "Hz"));
  const double s = f1 * f1 + f2 * f2, q = (f2 * f2 - f1 * f1) / s;
  HalfPowerEstimate e;
  e.damping_ratio = std::sqrt(0.5 * (1.0 - 1.0 / std::sqrt(1.0 + q * q)));
  e.natural_frequency = std::sqrt(s / (2.0 * (1.0 - 2.0 * e.damping_ratio * e.damping_ratio)));
  return e;
}

}  // namespace chassis::nvh
