#include "chassis/suspension/anti_pitch.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

// Vertical compliance of one axle's two wheels in series with their tyres, per unit of the axle's load
// change, for the part (1 - anti) that goes through the springs.
double Sink(const AxlePitchGeometry& a, double anti) {
  double s = (1.0 - anti) / (2.0 * a.wheel_rate);
  if (a.tyre_rate) s += 1.0 / (2.0 * *a.tyre_rate);
  return s;
}

}  // namespace

AntiPitchResult AnalyseAntiPitch(const AntiPitchInput& in) {
  ParameterChecker c;
  c.InRange("mass", in.mass, Range::Positive(60000.0), Dimension::kMass, "kg");
  c.InRange("cg height", in.cg_height, Range::Positive(3.0), Dimension::kLength, "mm");
  c.InRange("wheelbase", in.wheelbase, Range{0.5, 20.0, false, true}, Dimension::kLength, "mm");
  c.InRange("brake front share", in.brake_front_share, Range::Closed(0.0, 1.0), Dimension::kDimensionless,
            "");
  c.InRange("drive front share", in.drive_front_share, Range::Closed(0.0, 1.0), Dimension::kDimensionless,
            "");
  for (const auto& [name, a] : {std::pair{"front", &in.front}, std::pair{"rear", &in.rear}}) {
    const std::string axle(name);
    c.InRange(axle + " wheel rate", a->wheel_rate, Range::Positive(1e8), Dimension::kStiffness, "N/mm");
    if (a->tyre_rate)
      c.InRange(axle + " tyre rate", *a->tyre_rate, Range::Positive(1e8), Dimension::kStiffness, "N/mm");
    c.InRange(axle + " contact-patch path slope", a->patch_path_slope, Range::Closed(-10.0, 10.0),
              Dimension::kDimensionless, "");
    c.InRange(axle + " wheel-centre path slope", a->centre_path_slope, Range::Closed(-10.0, 10.0),
              Dimension::kDimensionless, "");
  }
  c.ThrowIfAny();
  AntiPitchResult r;
  const double lh = in.wheelbase / in.cg_height, beta = in.brake_front_share, xi = in.drive_front_share;
  const AxlePitchGeometry &f = in.front, &b = in.rear;
  r.tan_front_braking = f.inboard_brakes ? f.centre_path_slope : f.patch_path_slope;
  r.tan_rear_braking = -(b.inboard_brakes ? b.centre_path_slope : b.patch_path_slope);
  r.tan_front_drive = f.beam_axle ? f.patch_path_slope : f.centre_path_slope;
  r.tan_rear_drive = -(b.beam_axle ? b.patch_path_slope : b.centre_path_slope);
  r.anti_dive = beta * r.tan_front_braking * lh;
  r.anti_lift_rear = (1.0 - beta) * r.tan_rear_braking * lh;
  r.anti_squat = (1.0 - xi) * r.tan_rear_drive * lh;
  r.anti_lift_front = xi * r.tan_front_drive * lh;
  // Per m/s^2: dW = m h / L per unit acceleration.
  const double dw = in.mass * in.cg_height / in.wheelbase;
  r.pitch_per_braking = dw * (Sink(f, r.anti_dive) + Sink(b, r.anti_lift_rear)) / in.wheelbase;
  r.pitch_per_acceleration = dw * (Sink(f, r.anti_lift_front) + Sink(b, r.anti_squat)) / in.wheelbase;
  // Zero pitch with the same tyre model as the pitch angle: the front spring share (1 - AD_0) / k_wf
  // cancels the rear spring share and both tyres' deflections (Sink(f, AD_0) + Sink(b, AL_r) = 0).
  const double tyres = (f.tyre_rate ? 1.0 / *f.tyre_rate : 0.0) + (b.tyre_rate ? 1.0 / *b.tyre_rate : 0.0);
  r.zero_pitch_anti_dive = 1.0 + f.wheel_rate * ((1.0 - r.anti_lift_rear) / b.wheel_rate + tyres);

  Explanation& e = r.explanation;
  e.Section("Anti-dive and anti-squat");
  e.Add({"Front path slope under braking",
         "book Sect. 3.11.1",
         f.inboard_brakes ? "tan theta_f = dx/dz of the wheel centre (inboard brakes)"
                          : "tan theta_f = dx/dz of the contact patch (outboard brakes)",
         {},
         {"tan theta_f", r.tan_front_braking, ""},
         "side-view swing arm of the front corner"});
  e.Add({"Anti-dive",
         "book Sect. 3.11.1; RCVD Sect. 17.4",
         "AD = beta tan(theta_f) L / h",
         {{"beta", beta, ""},
          {"tan theta_f", r.tan_front_braking, ""},
          {"L", in.wheelbase * 1000, "mm"},
          {"h", in.cg_height * 1000, "mm"}},
         {"AD", r.anti_dive * 100.0, "%"},
         ""});
  e.Add({"Rear anti-lift under braking",
         "book Sect. 3.11.1",
         "AL_r = (1 - beta) tan(theta_r) L / h",
         {{"beta", beta, ""}, {"tan theta_r", r.tan_rear_braking, ""}},
         {"AL_r", r.anti_lift_rear * 100.0, "%"},
         ""});
  e.Add({"Anti-squat",
         "book Sect. 3.11.2; RCVD Sect. 17.4",
         "AS = (1 - xi) tan(theta_r) L / h",
         {{"xi", xi, ""},
          {"tan theta_r", r.tan_rear_drive, ""},
          {"L", in.wheelbase * 1000, "mm"},
          {"h", in.cg_height * 1000, "mm"}},
         {"AS", r.anti_squat * 100.0, "%"},
         b.beam_axle ? "beam axle: the contact-patch line" : "independent: the wheel-centre line"});
  e.Add({"Front anti-lift under acceleration",
         "book Sect. 3.11.2",
         "AL_f = xi tan(theta_f) L / h",
         {{"xi", xi, ""}, {"tan theta_f", r.tan_front_drive, ""}},
         {"AL_f", r.anti_lift_front * 100.0, "%"},
         ""});
  std::vector<ExplainValue> pitch_inputs{{"m", in.mass, "kg"},
                                         {"AD", r.anti_dive * 100.0, "%"},
                                         {"AL_r", r.anti_lift_rear * 100.0, "%"},
                                         {"k_wf", f.wheel_rate / 1000, "N/mm"},
                                         {"k_wr", b.wheel_rate / 1000, "N/mm"}};
  if (f.tyre_rate) pitch_inputs.push_back({"k_tf", *f.tyre_rate / 1000, "N/mm"});
  if (b.tyre_rate) pitch_inputs.push_back({"k_tr", *b.tyre_rate / 1000, "N/mm"});
  e.Add({"Pitch gradient under braking", "book Sect. 3.11",
         "theta/D = (m h / L) [ (1 - AD)/(2 k_wf) + 1/(2 k_tf) + (1 - AL_r)/(2 k_wr) + 1/(2 k_tr) ] / L",
         pitch_inputs,
         Shown("theta/D", r.pitch_per_braking, units::Dimension::kAnglePerAcceleration, "deg/g"),
         f.tyre_rate && b.tyre_rate ? "" : "a tyre without tyre_rate is taken as rigid (1/k_t = 0)"});
  e.Add({"Anti-dive for zero pitch in braking",
         "book Sect. 3.11.1",
         "AD_0 = 1 + k_wf [ (1 - AL_r) / k_wr + 1/k_tf + 1/k_tr ]",
         {{"k_wf", f.wheel_rate / 1000, "N/mm"},
          {"k_wr", b.wheel_rate / 1000, "N/mm"},
          {"AL_r", r.anti_lift_rear * 100, "%"}},
         {"AD_0", r.zero_pitch_anti_dive * 100.0, "%"},
         "the same tyres as the pitch gradient: 100 % at both axles cancels the spring pitch only"});
  return r;
}

}  // namespace chassis::suspension
