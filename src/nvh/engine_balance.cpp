#include "chassis/nvh/engine_balance.hpp"

#include <cmath>
#include <complex>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {
namespace {
using units::Dimension;
using C = std::complex<double>;

C Unit(double angle) { return std::polar(1.0, angle); }
}  // namespace

void CheckEngine(const Engine& e) {
  CheckSliderCrank(e.crank);
  ParameterChecker c;
  c.InRange("reciprocating_mass", e.reciprocating_mass, Range::Positive(100.0), Dimension::kMass, "kg");
  c.InRange("rotating_mass", e.rotating_mass, Range::NonNegative(100.0), Dimension::kMass, "kg");
  c.InRange("rotating_balance", e.rotating_balance, Range::Closed(0.0, 1.0), Dimension::kDimensionless, "");
  const std::size_t n = e.cylinders.size();
  c.Require(n >= 1 && n <= 32, "cylinders", "the engine has " + std::to_string(n) + " cylinders; give 1 to 32");
  for (std::size_t i = 0; i < n && n <= 32; ++i) {
    const std::string k = "cylinders[" + std::to_string(i) + "].";
    c.InRange(k + "position", e.cylinders[i].position, Range::Closed(-5.0, 5.0), Dimension::kLength, "mm");
    c.InRange(k + "crank_angle", e.cylinders[i].crank_angle, Range::Closed(-4 * kPi, 4 * kPi), Dimension::kAngle,
              "deg");
    c.InRange(k + "bank_angle", e.cylinders[i].bank_angle, Range::Closed(-kPi, kPi), Dimension::kAngle, "deg");
  }
  c.ThrowIfAny();
  if (!e.firing_order.empty()) {
    std::vector<bool> seen(n, false);
    bool ok = e.firing_order.size() == n;
    for (int k : e.firing_order) {
      if (k < 1 || k > static_cast<int>(n) || seen[k - 1]) {
        ok = false;
        break;
      }
      seen[k - 1] = true;
    }
    if (!ok)
      throw InputError("firing_order: give each cylinder number from 1 to " + std::to_string(n) + " once");
  }
}

std::vector<double> FiringAngles(const Engine& e) {
  CheckEngine(e);
  if (e.firing_order.empty()) throw InputError("firing_order: the engine has none (give e.g. [1, 3, 4, 2])");
  const double cycle = 4.0 * kPi;
  std::vector<double> angles(e.cylinders.size(), 0.0);
  double first = 0.0, previous = 0.0;
  for (std::size_t j = 0; j < e.firing_order.size(); ++j) {
    const Cylinder& c = e.cylinders[e.firing_order[j] - 1];
    double tdc = std::fmod(c.bank_angle - c.crank_angle, 2.0 * kPi);
    if (tdc < 0.0) tdc += 2.0 * kPi;
    if (j == 0) {
      first = tdc;
    } else {
      // The first TDC of this cylinder strictly after the previous firing (a tolerance for rounding of angles).
      while (tdc <= previous + 1e-9) tdc += 2.0 * kPi;
      if (tdc >= first + cycle - 1e-9)
        throw InputError("firing_order: cylinder " + std::to_string(e.firing_order[j]) +
                         " cannot fire within the four-stroke cycle after the cylinders before it; check the order "
                         "against the crank and bank angles");
    }
    angles[e.firing_order[j] - 1] = std::fmod(tdc, cycle);
    previous = tdc;
  }
  return angles;
}

EngineBalance AnalyseBalance(const Engine& e, double w, int max_order) {
  CheckEngine(e);
  ParameterChecker c;
  c.InRange("crank_speed", w, Range::Positive(1e4), Dimension::kAngularSpeed, "rpm");
  c.Require(max_order >= 1 && max_order <= 24, "max_order",
            "max_order = " + std::to_string(max_order) + " is outside the allowed range [1, 24]");
  c.ThrowIfAny();
  EngineBalance out;
  out.crank_speed = w;
  out.rod_ratio = e.crank.crank_radius / e.crank.rod_length;
  for (const Cylinder& cyl : e.cylinders) out.centroid += cyl.position;
  out.centroid /= static_cast<double>(e.cylinders.size());
  if (!e.firing_order.empty()) out.firing_angles = FiringAngles(e);

  const std::vector<double> ck = AccelerationHarmonics(e.crank, max_order);
  const double mrw2 = e.reciprocating_mass * e.crank.crank_radius * w * w;
  const double rotating = e.rotating_mass * (1.0 - e.rotating_balance) * e.crank.crank_radius * w * w;
  out.orders.reserve(max_order);
  for (int k = 1; k <= max_order; ++k) {
    C pf, qf, pm, qm;  // forward and backward sums of force and moment
    for (const Cylinder& cyl : e.cylinders) {
      const double own = cyl.crank_angle - cyl.bank_angle, arm = cyl.position - out.centroid;
      const C forward = Unit(k * own + cyl.bank_angle), backward = Unit(cyl.bank_angle - k * own);
      pf += forward, qf += backward, pm += arm * forward, qm += arm * backward;
    }
    const double scale = 0.5 * mrw2 * ck[k];
    pf *= scale, qf *= scale, pm *= scale, qm *= scale;
    if (k == 1 && rotating > 0.0) {
      for (const Cylinder& cyl : e.cylinders) {
        pf += rotating * Unit(cyl.crank_angle);
        pm += rotating * (cyl.position - out.centroid) * Unit(cyl.crank_angle);
      }
    }
    OrderBalance o;
    o.order = k;
    o.harmonic_coefficient = ck[k];
    // Sums that cancel leave rounding of the order of 1e-16 of the cylinder terms: shown as zero.
    const double tiny = 1e-12 * (mrw2 + rotating) * e.cylinders.size();
    auto clean = [tiny](double v) { return v < tiny ? 0.0 : v; };
    o.force_forward = clean(std::abs(pf));
    o.force_backward = clean(std::abs(qf));
    o.force_max = o.force_forward + o.force_backward;
    o.force_min = std::abs(o.force_forward - o.force_backward);
    const double tiny_moment = tiny * 10.0;  // arms of up to 5 m
    o.moment_forward = std::abs(pm) < tiny_moment ? 0.0 : std::abs(pm);
    o.moment_backward = std::abs(qm) < tiny_moment ? 0.0 : std::abs(qm);
    o.moment_max = o.moment_forward + o.moment_backward;
    o.forward_unbalance = o.force_forward / (k * k * w * w);
    o.backward_unbalance = o.force_backward / (k * k * w * w);
    out.orders.push_back(o);
  }
  return out;
}

}  // namespace chassis::nvh
