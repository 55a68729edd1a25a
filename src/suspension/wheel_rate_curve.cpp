#include "chassis/suspension/wheel_rate_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"
#include "chassis/suspension/spring_types.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

// Travels closer than this to a table's end count as inside it (rounding of the caller's grid), m.
constexpr double kTravelSlack = 1e-9;

std::string Mm(double metres) { return FormatQuantity(metres, Dimension::kLength, "mm"); }

void CheckTravels(const std::vector<double>& z, const std::string& what) {
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!std::isfinite(z[i]))
      throw InputError(what + " travel " + std::to_string(i + 1) + " is not a number");
    if (i > 0 && !(z[i] > z[i - 1]))
      throw InputError(what + " travels must increase: " + Mm(z[i]) + " follows " + Mm(z[i - 1]));
  }
}

// The motion-ratio curve MR(z): linear between its points, its slope from second-order differences at the
// points (linear between them), and s(z), the exact integral of the linear interpolant from design.
class MotionRatioCurve {
 public:
  explicit MotionRatioCurve(const std::vector<MotionRatioPoint>& p) {
    if (p.empty()) throw InputError("the motion-ratio curve has no points");
    ParameterChecker c;
    for (const auto& q : p) {
      z_.push_back(q.travel);
      mr_.push_back(q.ratio);
      c.InRange("motion ratio", q.ratio, Range::Closed(0.05, 3.0), Dimension::kDimensionless, "");
    }
    c.ThrowIfAny();
    CheckTravels(z_, "motion-ratio");
    const std::size_t n = z_.size();
    if (n >= 2 && !(z_.front() <= kTravelSlack && z_.back() >= -kTravelSlack))
      throw InputError("the motion-ratio curve spans " + Mm(z_.front()) + " to " + Mm(z_.back()) +
                       " of wheel travel: it must include the design position (0 mm)");
    slope_.assign(n, 0.0);
    if (n == 2) slope_[0] = slope_[1] = (mr_[1] - mr_[0]) / (z_[1] - z_[0]);
    if (n >= 3) {
      for (std::size_t i = 0; i < n; ++i) {
        // Three points i0 < i1 < i2 around i (one-sided at the ends), and the derivative at z_[i] of the
        // parabola through them.
        const std::size_t i0 = i == 0 ? 0 : i == n - 1 ? n - 3 : i - 1;
        slope_[i] = ParabolaSlope(i0, z_[i]);
      }
    }
    cumulative_.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
      cumulative_[i] = cumulative_[i - 1] + 0.5 * (mr_[i - 1] + mr_[i]) * (z_[i] - z_[i - 1]);
    design_integral_ = Integral(0.0);
  }

  void CheckInside(double z) const {
    if (!std::isfinite(z)) throw InputError("a wheel travel is not a number");
    if (z_.size() >= 2 && (z < z_.front() - kTravelSlack || z > z_.back() + kTravelSlack))
      throw InputError("wheel travel " + Mm(z) + " is outside the motion-ratio curve's " + Mm(z_.front()) +
                       " to " + Mm(z_.back()));
  }
  double Ratio(double z) const { return Lerp(mr_, z); }
  double Slope(double z) const { return Lerp(slope_, z); }
  /// s(z) = integral from 0 to z of MR.
  double Compression(double z) const { return Integral(z) - design_integral_; }

 private:
  std::size_t Segment(double z) const {
    const auto it = std::upper_bound(z_.begin(), z_.end(), z);
    const std::size_t i = it == z_.begin() ? 0 : static_cast<std::size_t>(it - z_.begin()) - 1;
    return std::min(i, z_.size() - 2);
  }
  double Lerp(const std::vector<double>& y, double z) const {
    if (z_.size() == 1) return y[0];
    const std::size_t i = Segment(z);
    const double t = (z - z_[i]) / (z_[i + 1] - z_[i]);
    return y[i] + t * (y[i + 1] - y[i]);
  }
  // Integral of the interpolant from the first point to z (a constant ratio: from 0).
  double Integral(double z) const {
    if (z_.size() == 1) return mr_[0] * z;
    const std::size_t i = Segment(z);
    const double d = z - z_[i], h = z_[i + 1] - z_[i];
    return cumulative_[i] + mr_[i] * d + (mr_[i + 1] - mr_[i]) * d * d / (2.0 * h);
  }
  double ParabolaSlope(std::size_t i0, double x) const {
    const double x0 = z_[i0], x1 = z_[i0 + 1], x2 = z_[i0 + 2];
    const double y0 = mr_[i0], y1 = mr_[i0 + 1], y2 = mr_[i0 + 2];
    // Derivative of the Lagrange parabola through (x0, y0), (x1, y1), (x2, y2).
    return y0 * (2.0 * x - x1 - x2) / ((x0 - x1) * (x0 - x2)) +
           y1 * (2.0 * x - x0 - x2) / ((x1 - x0) * (x1 - x2)) +
           y2 * (2.0 * x - x0 - x1) / ((x2 - x0) * (x2 - x1));
  }

  std::vector<double> z_, mr_, slope_, cumulative_;
  double design_integral_ = 0.0;
};

void CheckGrid(ParameterChecker& c, double rebound, double bump, int points) {
  c.InRange("rebound travel", rebound, Range::NonNegative(0.5), Dimension::kLength, "mm");
  c.InRange("bump travel", bump, Range::NonNegative(0.5), Dimension::kLength, "mm");
  c.Require(rebound + bump > 0.0, "travel", "the rebound and bump travel are both 0: there is no curve");
  c.Require(points >= 2 && points <= 10001, "points",
            "points = " + std::to_string(points) + " is outside [2, 10001]");
}

ExplainStep Step(std::string title, std::string reference, std::string equation,
                 std::vector<ExplainValue> inputs, ExplainValue result, std::string note = "") {
  return {std::move(title),  std::move(reference), std::move(equation),
          std::move(inputs), std::move(result),    std::move(note)};
}

}  // namespace

std::vector<WheelTargetPoint> ConstantWheelRateTarget(double rate, double static_load, double rebound,
                                                      double bump, int points) {
  ParameterChecker c;
  c.InRange("wheel rate", rate, Range::Positive(1e7), Dimension::kStiffness, "N/mm");
  c.InRange("static wheel load", static_load, Range::NonNegative(1e6), Dimension::kForce, "N");
  CheckGrid(c, rebound, bump, points);
  c.ThrowIfAny();
  std::vector<WheelTargetPoint> out;
  for (int i = 0; i < points; ++i) {
    const double z = -rebound + (rebound + bump) * i / (points - 1);
    out.push_back({z, static_load + rate * z, rate});
  }
  return out;
}

std::vector<WheelTargetPoint> ConstantFrequencyWheelTarget(double corner_mass, double frequency,
                                                           double rebound, double bump, int points) {
  ParameterChecker c;
  c.InRange("corner mass", corner_mass, Range::Positive(1e5), Dimension::kMass, "kg");
  CheckGrid(c, rebound, bump, points);
  c.ThrowIfAny();
  std::vector<WheelTargetPoint> out;
  for (const auto& p :
       ConstantFrequencySpringCurve(corner_mass * kStandardGravity, frequency, rebound, bump, points))
    out.push_back({p.compression, p.force, p.rate});
  return out;
}

SpringCurveResult SpringCurveForWheelTarget(const std::vector<WheelTargetPoint>& target,
                                            const std::vector<MotionRatioPoint>& motion_ratio) {
  if (target.empty()) throw InputError("the wheel-rate target has no points");
  const MotionRatioCurve mr(motion_ratio);
  std::vector<double> z;
  ParameterChecker c;
  for (const auto& t : target) {
    z.push_back(t.travel);
    c.InRange("target wheel force", t.force, Range::Closed(-1e6, 1e6), Dimension::kForce, "N");
    c.InRange("target wheel rate", t.rate, Range::Positive(1e8), Dimension::kStiffness, "N/mm");
  }
  c.ThrowIfAny();
  CheckTravels(z, "target");
  SpringCurveResult r;
  for (const auto& t : target) {
    mr.CheckInside(t.travel);
    SpringCurvePoint p;
    p.travel = t.travel;
    p.motion_ratio = mr.Ratio(t.travel);
    p.motion_ratio_slope = mr.Slope(t.travel);
    p.compression = mr.Compression(t.travel);
    p.wheel_force = t.force;
    p.wheel_rate = t.rate;
    // Virtual work F_w dz = F_s ds; differentiating F_w = F_s MR along z gives k_w = k_s MR^2 + F_s MR'.
    p.spring_force = t.force / p.motion_ratio;
    p.spring_rate = (t.rate - p.spring_force * p.motion_ratio_slope) / (p.motion_ratio * p.motion_ratio);
    r.points.push_back(p);
  }

  const auto design = std::min_element(r.points.begin(), r.points.end(), [](const auto& a, const auto& b) {
    return std::abs(a.travel) < std::abs(b.travel);
  });
  const SpringCurvePoint& d = *design;
  Explanation& e = r.explanation;
  e.Section("Spring curve for the wheel-rate target at " + text::FormatNumber(d.travel * 1000.0) +
            " mm travel");
  e.Add(Step("Motion ratio and its slope", "kinematic curve (book Sect. 3.6, 3.9)",
             "MR = ds/dz, MR' = dMR/dz", {{"z", d.travel * 1000.0, "mm"}}, {"MR", d.motion_ratio, ""},
             "MR' = " + text::FormatNumber(d.motion_ratio_slope / 1000.0) + " 1/mm"));
  e.Add(Step("Spring force for the wheel force", "book Sect. 3.9 (virtual work F_w dz = F_s ds)",
             "F_s = F_w / MR", {{"F_w", d.wheel_force, "N"}, {"MR", d.motion_ratio, ""}},
             {"F_s", d.spring_force, "N"}));
  e.Add(Step("Spring rate for the wheel rate", "book Sect. 3.9; d(F_s MR)/dz = k_s MR^2 + F_s MR'",
             "k_s = (k_w - F_s MR') / MR^2",
             {{"k_w", d.wheel_rate / 1000.0, "N/mm"},
              {"F_s", d.spring_force, "N"},
              {"MR'", d.motion_ratio_slope / 1000.0, "1/mm"},
              {"MR", d.motion_ratio, ""}},
             {"k_s", d.spring_rate / 1000.0, "N/mm"},
             "k_w / MR^2 alone (no lever term) would give " +
                 text::FormatNumber(d.wheel_rate / (d.motion_ratio * d.motion_ratio) / 1000.0) + " N/mm"));
  const auto [lo, hi] =
      std::minmax_element(r.points.begin(), r.points.end(),
                          [](const auto& a, const auto& b) { return a.spring_rate < b.spring_rate; });
  e.Add(Step("Range of the spring rate over the travel", "", "k_s(z) over the target's travel",
             {{"k_s min", lo->spring_rate / 1000.0, "N/mm"}, {"at z", lo->travel * 1000.0, "mm"}},
             {"k_s max", hi->spring_rate / 1000.0, "N/mm"},
             "at z = " + text::FormatNumber(hi->travel * 1000.0) + " mm"));
  return r;
}

std::vector<WheelTargetPoint> WheelCurveFromSpring(const std::vector<SpringForcePoint>& spring,
                                                   const std::vector<MotionRatioPoint>& motion_ratio,
                                                   const std::vector<double>& travels) {
  if (spring.size() < 2) throw InputError("the spring curve needs at least two points");
  std::vector<double> s;
  for (const auto& p : spring) {
    if (!std::isfinite(p.force) || !std::isfinite(p.rate))
      throw InputError("the spring curve has a force or rate that is not a number");
    s.push_back(p.compression);
  }
  CheckTravels(s, "spring compression");
  const MotionRatioCurve mr(motion_ratio);
  std::vector<WheelTargetPoint> out;
  for (double z : travels) {
    mr.CheckInside(z);
    const double sz = mr.Compression(z);
    if (sz < s.front() - kTravelSlack || sz > s.back() + kTravelSlack)
      throw InputError("spring compression " + Mm(sz) + " at wheel travel " + Mm(z) +
                       " is outside the spring curve's " + Mm(s.front()) + " to " + Mm(s.back()));
    const auto it = std::upper_bound(s.begin(), s.end(), sz);
    std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
    i = std::min(i, s.size() - 2);
    const double t = (sz - s[i]) / (s[i + 1] - s[i]);
    const double fs = spring[i].force + t * (spring[i + 1].force - spring[i].force);
    const double ks = spring[i].rate + t * (spring[i + 1].rate - spring[i].rate);
    const double ratio = mr.Ratio(z);
    out.push_back({z, fs * ratio, ks * ratio * ratio + fs * mr.Slope(z)});
  }
  return out;
}

}  // namespace chassis::suspension
