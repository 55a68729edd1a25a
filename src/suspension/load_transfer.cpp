#include "chassis/suspension/load_transfer.hpp"

#include <cmath>
#include <tuple>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

void CheckAxle(ParameterChecker& c, const std::string& axle, const AxleRoll& a) {
  c.InRange(axle + " track", a.track, Range{0.3, 3.5, false, true}, Dimension::kLength, "mm");
  c.InRange(axle + " roll centre height", a.roll_centre_height, Range::Closed(-0.5, 1.5), Dimension::kLength,
            "mm");
  c.InRange(axle + " roll stiffness", a.roll_stiffness, Range::Positive(1e9), Dimension::kAngularStiffness,
            "N m/deg");
  c.InRange(axle + " unsprung mass", a.unsprung_mass, Range::NonNegative(2000.0), Dimension::kMass, "kg");
  c.InRange(axle + " unsprung CG height", a.unsprung_cg_height, Range::NonNegative(1.5), Dimension::kLength,
            "mm");
}

ExplainStep Step(std::string title, std::string reference, std::string equation,
                 std::vector<ExplainValue> inputs, ExplainValue result, std::string note = "") {
  return {std::move(title),  std::move(reference), std::move(equation),
          std::move(inputs), std::move(result),    std::move(note)};
}

}  // namespace

SprungMass SprungMassOf(const mechanics::Vehicle& v, const AxleRoll& front, const AxleRoll& rear) {
  const double m = v.mass.total, l = v.dimensions.wheelbase;
  SprungMass s;
  s.wheelbase = l;
  s.mass = m - front.unsprung_mass - rear.unsprung_mass;
  if (!(s.mass > 0.0))
    throw InputError("the unsprung masses (" +
                     FormatQuantity(front.unsprung_mass + rear.unsprung_mass, Dimension::kMass, "kg") +
                     ") leave no sprung mass of mass.total = " + FormatQuantity(m, Dimension::kMass, "kg"));
  s.cg_to_front_axle = (m * v.mass.cg_to_front_axle - rear.unsprung_mass * l) / s.mass;
  s.cg_height = (m * v.mass.cg_height - front.unsprung_mass * front.unsprung_cg_height -
                 rear.unsprung_mass * rear.unsprung_cg_height) /
                s.mass;
  if (!(s.cg_to_front_axle > 0.0 && s.cg_to_front_axle < l) || !(s.cg_height > 0.0))
    throw InputError(
        "the unsprung masses put the sprung mass's CG at " +
        FormatQuantity(s.cg_to_front_axle, Dimension::kLength, "m") + " behind the front axle and " +
        FormatQuantity(s.cg_height, Dimension::kLength, "m") +
        " high: outside the wheelbase or below the ground; check suspension.*.unsprung_mass (per wheel)");
  return s;
}

LateralLoadTransfer AnalyseLateralLoadTransfer(const SprungMass& s, const AxleRoll& f, const AxleRoll& r,
                                               double ay, const LateralLoadTransferOptions& o) {
  ParameterChecker c;
  c.InRange("sprung mass", s.mass, Range::Positive(60000.0), Dimension::kMass, "kg");
  c.InRange("sprung CG height", s.cg_height, Range::Positive(3.0), Dimension::kLength, "mm");
  c.InRange("wheelbase", s.wheelbase, Range{0.5, 20.0, false, true}, Dimension::kLength, "mm");
  c.InRange("sprung CG to front axle", s.cg_to_front_axle, Range::Open(0.0, s.wheelbase), Dimension::kLength,
            "mm");
  c.InRange("lateral acceleration", ay, Range::Closed(0.0, 30.0), Dimension::kAcceleration, "m/s^2");
  c.InRange("gravity", o.gravity, Range::Closed(9.7, 9.9), Dimension::kAcceleration, "m/s^2");
  CheckAxle(c, "front", f);
  CheckAxle(c, "rear", r);
  c.ThrowIfAny();

  LateralLoadTransfer out;
  out.lateral_acceleration = ay;
  out.sprung = s;
  const double l = s.wheelbase, a = s.cg_to_front_axle, b = l - a, g = o.gravity;
  out.roll_axis_height = f.roll_centre_height + (r.roll_centre_height - f.roll_centre_height) * a / l;
  out.roll_moment_arm = s.cg_height - out.roll_axis_height;
  out.roll_stiffness = f.roll_stiffness + r.roll_stiffness;
  const double d = out.roll_moment_arm;
  const double denominator = out.roll_stiffness - (o.roll_cg_shift ? s.mass * g * d : 0.0);
  if (!(denominator > 0.0))
    throw InputError("roll stiffness " +
                     FormatQuantity(out.roll_stiffness, Dimension::kAngularStiffness, "N m/deg") +
                     " does not exceed m_s g d = " +
                     FormatQuantity(s.mass * g * d, Dimension::kAngularStiffness, "N m/deg") +
                     ": the body would roll over on its springs (book Eq. 3.18)");
  out.roll_gradient = s.mass * d / denominator;
  out.roll_angle = out.roll_gradient * ay;

  auto axle = [&](const AxleRoll& x, double mass_share, double axle_sprung_weight_share) {
    AxleLoadTransfer t;
    t.roll_stiffness_share = x.roll_stiffness / out.roll_stiffness;
    t.elastic = x.roll_stiffness * out.roll_angle / x.track;
    t.geometric = s.mass * mass_share * ay * x.roll_centre_height / x.track;
    t.unsprung = x.unsprung_mass * ay * x.unsprung_cg_height / x.track;
    t.total = t.elastic + t.geometric + t.unsprung;
    t.static_wheel_load = 0.5 * g * (s.mass * axle_sprung_weight_share + x.unsprung_mass);
    t.outer_wheel_load = t.static_wheel_load + t.total;
    t.inner_wheel_load = t.static_wheel_load - t.total;
    return t;
  };
  out.front = axle(f, b / l, b / l);
  out.rear = axle(r, a / l, a / l);

  Explanation& e = out.explanation;
  e.Section("Lateral load transfer at A_y = " +
            FormatQuantity(ay / kStandardGravity, Dimension::kDimensionless, "") + " g");
  e.Add(Step("Roll axis height under the sprung CG", "book Sect. 3.8", "h_ra = h_f + (h_r - h_f) a_s / L",
             {{"h_f", f.roll_centre_height * 1000, "mm"},
              {"h_r", r.roll_centre_height * 1000, "mm"},
              {"a_s", a * 1000, "mm"},
              {"L", l * 1000, "mm"}},
             {"h_ra", out.roll_axis_height * 1000, "mm"}));
  e.Add(Step("Roll moment arm", "book Sect. 3.8.1", "d = h_s - h_ra",
             {{"h_s", s.cg_height * 1000, "mm"}, {"h_ra", out.roll_axis_height * 1000, "mm"}},
             {"d", d * 1000, "mm"}));
  e.Add(Step("Roll angle gradient", "book Eq. 3.18",
             o.roll_cg_shift ? "k_phi = m_s d / (K_f + K_r - m_s g d)" : "k_phi = m_s d / (K_f + K_r)",
             {{"m_s", s.mass, "kg"},
              {"d", d * 1000, "mm"},
              {"K_f", f.roll_stiffness, "N m/rad"},
              {"K_r", r.roll_stiffness, "N m/rad"},
              {"g", g, "m/s^2"}},
             Shown("k_phi", out.roll_gradient, units::Dimension::kAnglePerAcceleration, "deg/g")));
  e.Add(Step("Roll angle", "", "phi = k_phi A_y", {{"A_y", ay, "m/s^2"}},
             Shown("phi", out.roll_angle, units::Dimension::kAngle, "deg")));
  for (const auto& [name, x, t, share, mu, hu] :
       {std::tuple{"front", f, out.front, b / l, f.unsprung_mass, f.unsprung_cg_height},
        std::tuple{"rear", r, out.rear, a / l, r.unsprung_mass, r.unsprung_cg_height}}) {
    const std::string axle_name = name;
    e.Add(Step(
        "Elastic load transfer, " + axle_name, "book Sect. 3.8.1", "dF_e = K phi / T",
        {{"K", x.roll_stiffness, "N m/rad"}, {"phi", out.roll_angle, "rad"}, {"T", x.track * 1000, "mm"}},
        {"dF_e", t.elastic, "N"}));
    e.Add(Step("Geometric load transfer, " + axle_name, "book Sect. 3.8.2",
               "dF_s = m_s (b_s/L or a_s/L) A_y h_rc / T",
               {{"m_s", s.mass, "kg"},
                {"share", share, ""},
                {"A_y", ay, "m/s^2"},
                {"h_rc", x.roll_centre_height * 1000, "mm"},
                {"T", x.track * 1000, "mm"}},
               {"dF_s", t.geometric, "N"}));
    e.Add(
        Step("Unsprung load transfer, " + axle_name, "book Sect. 3.8.3", "dF_u = m_u A_y h_u / T",
             {{"m_u", mu, "kg"}, {"A_y", ay, "m/s^2"}, {"h_u", hu * 1000, "mm"}, {"T", x.track * 1000, "mm"}},
             {"dF_u", t.unsprung, "N"}));
    e.Add(Step(
        "Total load transfer, " + axle_name, "book Sect. 3.8.4", "dF = dF_e + dF_s + dF_u",
        {{"dF_e", t.elastic, "N"}, {"dF_s", t.geometric, "N"}, {"dF_u", t.unsprung, "N"}},
        {"dF", t.total, "N"},
        t.inner_wheel_load < 0.0 ? "more than the inner wheel's static load: the inner wheel lifts" : ""));
  }
  return out;
}

}  // namespace chassis::suspension
