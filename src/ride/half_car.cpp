#include "chassis/ride/half_car.hpp"

#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {

void CheckHalfCar(const HalfCarParameters& p) {
  using units::Dimension;
  ParameterChecker c;
  c.InRange("sprung_mass", p.sprung_mass, Range::Positive(50000.0), Dimension::kMass, "kg");
  c.InRange("pitch_inertia", p.pitch_inertia, Range::Positive(1e6), Dimension::kMomentOfInertia, "kg m^2");
  c.InRange("cg_to_front", p.cg_to_front, Range::Positive(20.0), Dimension::kLength, "m");
  c.InRange("cg_to_rear", p.cg_to_rear, Range::Positive(20.0), Dimension::kLength, "m");
  c.InRange("front_spring", p.front_spring, Range::Positive(1e8), Dimension::kStiffness, "N/m");
  c.InRange("rear_spring", p.rear_spring, Range::Positive(1e8), Dimension::kStiffness, "N/m");
  c.InRange("front_tyre", p.front_tyre, Range::Positive(1e9), Dimension::kStiffness, "N/m");
  c.InRange("rear_tyre", p.rear_tyre, Range::Positive(1e9), Dimension::kStiffness, "N/m");
  c.InRange("front_damping", p.front_damping, Range::NonNegative(1e7), Dimension::kDamping, "N s/m");
  c.InRange("rear_damping", p.rear_damping, Range::NonNegative(1e7), Dimension::kDamping, "N s/m");
  c.InRange("front_unsprung_mass", p.front_unsprung_mass, Range::Positive(5000.0), Dimension::kMass, "kg");
  c.InRange("rear_unsprung_mass", p.rear_unsprung_mass, Range::Positive(5000.0), Dimension::kMass, "kg");
  c.ThrowIfAny();
}

PitchBounce AnalysePitchBounce(const HalfCarParameters& p, std::optional<double> roll_frequency, Explanation* explain) {
  CheckHalfCar(p);
  PitchBounce r;
  const double m = p.sprung_mass, a = p.cg_to_front, b = p.cg_to_rear, L = a + b;
  const double k2 = p.pitch_inertia / m;
  const double kf = p.front_spring * p.front_tyre / (p.front_spring + p.front_tyre);
  const double kr = p.rear_spring * p.rear_tyre / (p.rear_spring + p.rear_tyre);
  r.front_ride_rate = kf;
  r.rear_ride_rate = kr;
  r.front_frequency = std::sqrt(kf / (m * b / L)) / (2 * kPi);
  r.rear_frequency = std::sqrt(kr / (m * a / L)) / (2 * kPi);
  r.dynamic_index = k2 / (a * b);
  r.spring_centre = (kf * a - kr * b) / (kf + kr);
  const double alpha = (kf + kr) / m, beta = (kf * a - kr * b) / m, gamma = (kf * a * a + kr * b * b) / (m * k2);
  const double mean = 0.5 * (alpha + gamma), half = std::sqrt(0.25 * (alpha - gamma) * (alpha - gamma) + beta * beta / k2);
  auto mode = [&](double w2) {
    PitchBounceMode md;
    md.frequency = std::sqrt(w2) / (2 * kPi);
    const double denom = alpha - w2;
    // beta = 0 decouples the motions: the mode with w^2 = alpha is pure heave (node at infinity), the other pure
    // pitch about the CG.
    if (std::abs(beta) < 1e-12 * alpha * L) {
      md.node = std::abs(denom) < 1e-9 * alpha ? std::numeric_limits<double>::infinity() : 0.0;
    } else {
      md.node = beta / denom;
    }
    md.node_in_wheelbase = md.node <= a && md.node >= -b;
    md.name = md.node_in_wheelbase ? "pitch" : "bounce";
    return md;
  };
  r.lower = mode(mean - half);
  r.upper = mode(mean + half);
  if (r.lower.name == r.upper.name) {
    // Both nodes on one side (possible for unusual inertia): call the lower-frequency one bounce.
    r.lower.name = "bounce";
    r.upper.name = "pitch";
  }
  r.bounce_frequency = r.lower.name == "bounce" ? r.lower.frequency : r.upper.frequency;
  r.pitch_frequency = r.lower.name == "pitch" ? r.lower.frequency : r.upper.frequency;

  const std::string n1 = text::FormatNumber(kf / kr, 3);
  const bool rates = kf <= 0.7 * kr || r.spring_centre <= -0.065 * L;
  r.olley.push_back({"front ride rate about 30 % below the rear, or the spring centre >= 6.5 % of the wheelbase "
                     "behind the CG",
                     rates,
                     "K_f / K_r = " + n1 + ", spring centre " + text::FormatNumber(r.spring_centre / L * 100, 3) +
                         " % of L " + (r.spring_centre < 0 ? "behind" : "ahead of") + " the CG"});
  r.olley.push_back({"bounce frequency below 1.2 x pitch frequency", r.bounce_frequency < 1.2 * r.pitch_frequency,
                     "f_bounce / f_pitch = " + text::FormatNumber(r.bounce_frequency / r.pitch_frequency, 3)});
  r.olley.push_back({"neither frequency above 1.3 Hz", r.bounce_frequency <= 1.3 && r.pitch_frequency <= 1.3,
                     "f_bounce = " + text::FormatNumber(r.bounce_frequency, 3) + " Hz, f_pitch = " +
                         text::FormatNumber(r.pitch_frequency, 3) + " Hz"});
  if (roll_frequency) {
    const double f = *roll_frequency;
    const double lo = std::min(r.bounce_frequency, r.pitch_frequency), hi = std::max(r.bounce_frequency, r.pitch_frequency);
    r.olley.push_back({"roll frequency close to pitch and bounce (within 20 %)", f >= 0.8 * lo && f <= 1.2 * hi,
                       "f_roll = " + text::FormatNumber(f, 3) + " Hz"});
  }

  if (explain) {
    explain->Section("Half car: pitch and bounce (Gillespie ch. 5)");
    explain->Add({"Ride rates (suspension and tyre in series)", "K = K_s K_t / (K_s + K_t)", "K_f, K_r per axle",
                  {{"K_s,f", p.front_spring, "N/m"}, {"K_t,f", p.front_tyre, "N/m"}, {"K_s,r", p.rear_spring, "N/m"},
                   {"K_t,r", p.rear_tyre, "N/m"}},
                  {"K_f / K_r", kf / kr, ""}, ""});
    explain->Add({"Coupling coefficients", "", "alpha = (K_f + K_r)/M, beta = (K_f a - K_r b)/M, gamma = (K_f a^2 + K_r b^2)/(M k^2)",
                  {{"M", m, "kg"}, {"k", std::sqrt(k2), "m"}, {"a", a, "m"}, {"b", b, "m"}, {"alpha", alpha, "1/s^2"},
                   {"beta", beta, "m/s^2"}, {"gamma", gamma, "1/s^2"}},
                  {"DI = k^2/(ab)", r.dynamic_index, ""}, "DI = 1 places the nodes on the axles"});
    for (const auto* md : {&r.lower, &r.upper})
      explain->Add({"Mode: " + md->name, "", "w^2 = (alpha + gamma)/2 -+ sqrt((alpha - gamma)^2/4 + beta^2/k^2), node x = beta / (alpha - w^2)",
                    {{"node", std::isfinite(md->node) ? md->node : 0.0, std::isfinite(md->node) ? "m ahead of the CG" : "(at infinity)"}},
                    {"f", md->frequency, "Hz"}, md->node_in_wheelbase ? "node inside the wheelbase" : "node outside the wheelbase"});
  }
  return r;
}

}  // namespace chassis::ride
