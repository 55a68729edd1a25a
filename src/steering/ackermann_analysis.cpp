#include "chassis/steering/ackermann_analysis.hpp"

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {

// The layout's linkage with another arm angle (the rack offset following the arm when it was not given).
std::optional<SteeringLinkage> WithArmAngle(const SteeringLayout& l, double beta) {
  TrapezoidGeometry g = l.linkage.trapezoid();
  g.arm_angle = beta;
  try {
    if (l.linkage.kind() == LinkageKind::kFourBar) return SteeringLinkage::FourBar(g);
    RackGeometry rack = l.linkage.rack();
    if (!l.params.rack_offset) rack.offset = g.arm_length * std::cos(beta);
    return SteeringLinkage::SixBar(g, rack);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<double> RmsAckermannError(const SteeringLayout& l, double beta, double range, int points) {
  const auto linkage = WithArmAngle(l, beta);
  if (!linkage) return std::nullopt;
  double sum = 0.0;
  for (int i = 1; i <= points; ++i) {
    const double inner = range * i / points;
    LinkageState s;
    try {
      s = linkage->AtInnerAngle(inner, true);
    } catch (const InputError&) {
      return std::nullopt;
    }
    const double e = s.steer_right - IdealOuterAngle(inner, l.kingpin_track, l.wheelbase);
    sum += e * e;
  }
  return std::sqrt(sum / points);
}

AckermannResult AnalyseAckermann(const SteeringLayout& l, const AckermannOptions& o, Explanation* explain) {
  if (o.points < 2 || o.points > 10000) throw InputError("the Ackermann curve needs 2 to 10000 points");
  if (o.optimise_range && !(*o.optimise_range > 0.0 && *o.optimise_range <= l.lock_inner + 1e-12))
    throw InputError("the optimisation range must lie in (0, " +
                     ShownText(l.lock_inner, units::Dimension::kAngle, "deg") + "]");
  const double t = l.kingpin_track, L = l.wheelbase;
  AckermannResult r;
  r.lock_inner = l.lock_inner;
  r.track_rod_length = l.linkage.track_rod_length();
  r.max_inner_reach = l.linkage.MaxInnerAngle();
  r.min_transmission_angle = kPi;
  double sum = 0.0;
  for (int i = 0; i < o.points; ++i) {
    const double inner = l.lock_inner * i / (o.points - 1);
    const LinkageState s = l.linkage.AtInnerAngle(inner, true);
    AckermannPoint p;
    p.inner = inner;
    p.outer_ideal = IdealOuterAngle(inner, t, L);
    p.outer_actual = s.steer_right;
    p.error = p.outer_actual - p.outer_ideal;
    p.input = s.x;
    p.steering_wheel = SteeringWheelAngle(l, s.x);
    r.max_abs_error = std::fmax(r.max_abs_error, std::abs(p.error));
    sum += p.error * p.error;
    for (double tr : {s.transmission_left, s.transmission_right})
      r.min_transmission_angle = std::fmin(r.min_transmission_angle, std::fmin(tr, kPi - tr));
    r.curve.push_back(p);
  }
  r.rms_error = std::sqrt(sum / o.points);
  r.lock_outer_actual = r.curve.back().outer_actual;
  r.lock_outer_ideal = r.curve.back().outer_ideal;
  r.ackermann_pct = AckermannPercentage(r.lock_inner, r.lock_outer_actual, t, L);
  const auto& p = l.params;
  r.turning_circle =
      TurningCircleFor(r.lock_outer_actual, t, L, p.kingpin_offset, p.front_overhang, p.overall_width);
  r.turning_circle_ideal =
      TurningCircleFor(r.lock_outer_ideal, t, L, p.kingpin_offset, p.front_overhang, p.overall_width);

  if (o.optimise) {
    ArmAngleOptimum best;
    best.range = o.optimise_range.value_or(l.lock_inner);
    int evaluations = 0;
    auto cost = [&](double beta) {
      ++evaluations;
      return RmsAckermannError(l, beta, best.range).value_or(10.0);  // 10 rad: out of reach, never chosen
    };
    // Scan in 1 deg steps for the bracket, then Brent's method within it.
    double scan_best = -10.0 * kDegree, scan_cost = cost(scan_best);
    for (int k = -9; k <= 40; ++k) {
      const double beta = k * kDegree, c = cost(beta);
      if (c < scan_cost) scan_best = beta, scan_cost = c;
    }
    std::uintmax_t iterations = 200;
    const auto [beta, rms] = boost::math::tools::brent_find_minima(cost, scan_best - 1.0 * kDegree,
                                                                   scan_best + 1.0 * kDegree, 40, iterations);
    best.arm_angle = rms <= scan_cost ? beta : scan_best;
    best.rms_error = std::fmin(rms, scan_cost);
    best.current_rms_error = RmsAckermannError(l, p.steering_arm_angle, best.range).value_or(0.0);
    best.evaluations = evaluations;
    if (best.rms_error < 10.0) r.optimum = best;
  }

  if (explain) {
    explain->Section("Ackermann geometry (book section 2.3)");
    explain->Add(
        {"Ideal outer angle at lock",
         "book section 2.3.2",
         "cot(delta_o) - cot(delta_i) = t / L",
         {Shown("delta_i", r.lock_inner, units::Dimension::kAngle, "deg"), {"t", t, "m"}, {"L", L, "m"}},
         Shown("delta_o,ideal", r.lock_outer_ideal, units::Dimension::kAngle, "deg"),
         ""});
    explain->Add(
        {"Actual outer angle at lock",
         l.linkage.kind() == LinkageKind::kFourBar ? "four-bar loop closure" : "six-bar loop closure",
         "|A_R(delta_o) - P| = r (arm end on its circle, rod of fixed length)",
         {{"l", p.steering_arm_length * 1000.0, "mm"},
          Shown("beta", p.steering_arm_angle, units::Dimension::kAngle, "deg"),
          {"r", r.track_rod_length * 1000.0, "mm"}},
         Shown("delta_o", r.lock_outer_actual, units::Dimension::kAngle, "deg"),
         ""});
    explain->Add({"Ackermann percentage at lock",
                  "",
                  "100 (delta_i - delta_o) / (delta_i - delta_o,ideal)",
                  {Shown("delta_i", r.lock_inner, units::Dimension::kAngle, "deg"),
                   Shown("delta_o", r.lock_outer_actual, units::Dimension::kAngle, "deg"),
                   Shown("delta_o,ideal", r.lock_outer_ideal, units::Dimension::kAngle, "deg")},
                  {"Ackermann", r.ackermann_pct, "%"},
                  ""});
    explain->Add({"Turning circle, kerb to kerb",
                  "SAE J695",
                  "D = 2 (L / sin(delta_o) + d)",
                  {{"L", L, "m"},
                   Shown("delta_o", r.lock_outer_actual, units::Dimension::kAngle, "deg"),
                   {"d", p.kingpin_offset, "m"}},
                  {"D", r.turning_circle.kerb_to_kerb, "m"},
                  ""});
    if (r.optimum)
      explain->Add({"Steering-arm angle of least RMS error",
                    "Brent's method on the RMS error",
                    "min over beta of sqrt(mean((delta_o - delta_o,ideal)^2))",
                    {Shown("range", r.optimum->range, units::Dimension::kAngle, "deg"),
                     Shown("RMS now", r.optimum->current_rms_error, units::Dimension::kAngle, "deg")},
                    Shown("beta_opt", r.optimum->arm_angle, units::Dimension::kAngle, "deg"),
                    "RMS error at the optimum " +
                        ShownText(r.optimum->rms_error, units::Dimension::kAngle, "deg", 4)});
  }
  return r;
}

}  // namespace chassis::steering
