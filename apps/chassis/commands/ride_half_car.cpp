// chassis ride half-car: pitch and bounce (book section 3.13; Gillespie ch. 5): frequencies and nodes of the
// body on its ride rates, Olley's flat-ride criteria, the damped modes of the four-degree-of-freedom half
// car, its frequency responses with wheelbase filtering and, with --road, the r.m.s. ride at the seats.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/half_car.hpp"
#include "chassis/ride/half_car_response.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;

struct Args {
  CommonArgs common;
  std::string mass, inertia, a, b, front_spring, rear_spring, front_tyre, rear_tyre;
  std::string front_damper = "0 N s/m", rear_damper = "0 N s/m", front_unsprung = "80 kg",
              rear_unsprung = "80 kg";
  std::string road, speed = "80 km/h", roll_frequency, front_seat = "0 m", rear_seat = "-0.8 m";
  std::string f_min = "0.2 Hz", f_max = "30 Hz";
  int points = 200;
};

double NonNegative(const std::string& option, const std::string& text, Dimension d) {
  const double v = ParseOption(option, text, d);
  if (!(v >= 0.0)) throw InputError(option + " " + text + ": must be >= 0");
  return v;
}

void Run(const Args& a) {
  ride::HalfCarParameters p;
  p.sprung_mass = Positive("--sprung-mass", a.mass, Dimension::kMass);
  p.pitch_inertia = Positive("--pitch-inertia", a.inertia, Dimension::kMomentOfInertia);
  p.cg_to_front = Positive("--cg-to-front", a.a, Dimension::kLength);
  p.cg_to_rear = Positive("--cg-to-rear", a.b, Dimension::kLength);
  p.front_spring = Positive("--front-spring", a.front_spring, Dimension::kStiffness);
  p.rear_spring = Positive("--rear-spring", a.rear_spring, Dimension::kStiffness);
  p.front_tyre = Positive("--front-tyre", a.front_tyre, Dimension::kStiffness);
  p.rear_tyre = Positive("--rear-tyre", a.rear_tyre, Dimension::kStiffness);
  p.front_damping = NonNegative("--front-damper", a.front_damper, Dimension::kDamping);
  p.rear_damping = NonNegative("--rear-damper", a.rear_damper, Dimension::kDamping);
  p.front_unsprung_mass = Positive("--front-unsprung-mass", a.front_unsprung, Dimension::kMass);
  p.rear_unsprung_mass = Positive("--rear-unsprung-mass", a.rear_unsprung, Dimension::kMass);
  std::optional<double> roll;
  if (!a.roll_frequency.empty()) roll = Positive("--roll-frequency", a.roll_frequency, Dimension::kFrequency);
  const double speed = ParseOption("--speed", a.speed, Dimension::kSpeed);
  if (!(speed > 0.0))
    throw InputError("--speed " + a.speed + ": the wheelbase delay and a road need a speed > 0");
  const double f1 = Positive("--f-min", a.f_min, Dimension::kFrequency),
               f2 = Positive("--f-max", a.f_max, Dimension::kFrequency);
  if (!(f2 > f1)) throw InputError("--f-max " + a.f_max + " must be above --f-min " + a.f_min);
  if (a.points < 2 || a.points > 100000)
    throw InputError("--points " + std::to_string(a.points) + " is outside [2, 100000]");

  report::Report rep;
  Explanation* explain = WantsExplanation(a.common) ? &rep.explanation : nullptr;
  const double L = p.cg_to_front + p.cg_to_rear;
  rep.title = "Half car: M " + ShownText(p.sprung_mass, Dimension::kMass, "kg", 4) + ", I " +
              ShownText(p.pitch_inertia, Dimension::kMomentOfInertia, "kg m^2", 4) + ", a " +
              ShownText(p.cg_to_front, Dimension::kLength, "m", 4) + ", b " +
              ShownText(p.cg_to_rear, Dimension::kLength, "m", 4);
  const ride::PitchBounce pb = ride::AnalysePitchBounce(p, roll, explain);
  auto& j = rep.data;
  j.Add("wheelbase", L, Dimension::kLength, "m")
      .Add("front_ride_rate", pb.front_ride_rate, Dimension::kStiffness, "N/m")
      .LegacyKey("front_ride_rate_N_m")
      .Add("rear_ride_rate", pb.rear_ride_rate, Dimension::kStiffness, "N/m")
      .LegacyKey("rear_ride_rate_N_m")
      .Add("front_frequency", pb.front_frequency, Dimension::kFrequency, "Hz")
      .Add("rear_frequency", pb.rear_frequency, Dimension::kFrequency, "Hz")
      .Number("dynamic_index", pb.dynamic_index)
      .Add("spring_centre", pb.spring_centre, Dimension::kLength, "m")
      .Add("bounce_frequency", pb.bounce_frequency, Dimension::kFrequency, "Hz")
      .Add("pitch_frequency", pb.pitch_frequency, Dimension::kFrequency, "Hz")
      .List("natural_frequencies", {pb.lower.frequency, pb.upper.frequency}, Dimension::kFrequency, "Hz");
  auto& modes = j.Rows("modes");
  for (const auto* m : {&pb.lower, &pb.upper})
    modes.Row()
        .Text("mode", m->name)
        .Add("frequency", m->frequency, Dimension::kFrequency, "Hz")
        .Add("node", std::isfinite(m->node) ? std::optional(m->node) : std::nullopt, Dimension::kLength, "m")
        .Flag("node_in_wheelbase", m->node_in_wheelbase);
  rep.tables.push_back({"Pitch and bounce on the ride rates (node \"-\": at infinity)",
                        "modes",
                        {{"mode", "mode"},
                         {"frequency", "f Hz"},
                         {"node", "node m ahead of CG"},
                         {"node_in_wheelbase", "node inside the wheelbase"}}});
  rep.AddHeadline("Bounce frequency", {"bounce_frequency"})
      .AddHeadline("Pitch frequency", {"pitch_frequency"})
      .AddHeadline("Dynamic index k^2/(ab)", {"dynamic_index"});
  auto& olley = j.Rows("olley");
  for (const auto& c : pb.olley)
    olley.Row().Text("criterion", c.criterion).Flag("pass", c.pass).Text("detail", c.detail);
  rep.tables.push_back({"Olley's flat-ride criteria",
                        "olley",
                        {{"criterion", "criterion"}, {"pass", "met"}, {"detail", "detail"}}});

  auto& damped = j.Rows("damped_modes");
  for (const auto& m : ride::HalfCarModes(p))
    damped.Row()
        .Text("dominant", m.dominant)
        .Add("natural_frequency", m.natural_frequency, Dimension::kFrequency, "Hz")
        .Number("damping_ratio", m.damping_ratio, 3);
  rep.tables.push_back({"Modes of the 4-DOF half car (with wheels and dampers)",
                        "damped_modes",
                        {{"dominant", "mode"}, {"natural_frequency", "f_n Hz"}, {"damping_ratio", "zeta"}}});

  // Wheelbase filtering: the rear wheel meets the road L / v after the front one.
  j.Add("speed", speed, Dimension::kSpeed, "km/h")
      .Add("wheelbase_delay", L / speed, Dimension::kTime, "s")
      .Add("heave_filter_zero", speed / (2 * L), Dimension::kFrequency, "Hz")
      .Add("pitch_filter_zero", speed / L, Dimension::kFrequency, "Hz");
  rep.AddHeadline(
      "Wheelbase filter at " + ShownText(speed, Dimension::kSpeed, "km/h", 4) + ": no heave input at",
      {"heave_filter_zero"});
  std::vector<ride::HalfCarFrf> frf;
  for (int i = 0; i < a.points; ++i) {
    const ride::HalfCarFrf r =
        ride::HalfCarResponse(p, speed, f1 * std::pow(f2 / f1, double(i) / (a.points - 1)));
    bool ok = true;
    for (double v : {r.frequency, std::abs(r.heave), std::abs(r.pitch), std::abs(r.front_tyre_load),
                     std::abs(r.rear_tyre_load), r.heave_filter, r.pitch_filter})
      ok = ok && std::isfinite(v);
    if (ok) frf.push_back(r);  // not exactly at an undamped resonance
  }
  std::vector<double> fs, heave, pitch, heave_filter, pitch_filter;
  for (const auto& r : frf) {
    fs.push_back(r.frequency);
    heave.push_back(std::abs(r.heave));
    pitch.push_back(std::abs(r.pitch));
    heave_filter.push_back(r.heave_filter);
    pitch_filter.push_back(r.pitch_filter);
  }
  j.Child("frequency_response")
      .List("frequency", fs, Dimension::kFrequency, "Hz")
      .List("heave", heave, Dimension::kDimensionless, "")
      .List("pitch", pitch, Dimension::kAnglePerLength, "rad/m")
      .List("heave_filter", heave_filter, Dimension::kDimensionless, "")
      .List("pitch_filter", pitch_filter, Dimension::kDimensionless, "");
  if (ViewRows(a.common)) {
    auto& rows = j.Rows("frf_curve");
    for (const auto& r : frf)
      rows.Row()
          .Add("frequency", r.frequency, Dimension::kFrequency, "Hz")
          .Number("heave", std::abs(r.heave))
          .Add("pitch", std::abs(r.pitch), Dimension::kAnglePerLength, "rad/m")
          .Add("front_tyre_load", std::abs(r.front_tyre_load), Dimension::kStiffness, "N/m")
          .Add("rear_tyre_load", std::abs(r.rear_tyre_load), Dimension::kStiffness, "N/m")
          .Number("heave_filter", r.heave_filter)
          .Number("pitch_filter", r.pitch_filter);
    rep.curves.push_back({"frf",
                          "Half-car responses per unit road displacement (wheelbase filtering)",
                          "frf_curve",
                          "frequency",
                          {"heave", "heave_filter"},
                          "gain",
                          {},
                          {}});
  }

  if (!a.road.empty()) {
    const ride::RoadClass c = ride::ParseRoadClass(a.road);
    ride::HalfCarRmsOptions o;
    o.speed = speed;
    o.front_seat = ParseOption("--front-seat", a.front_seat, Dimension::kLength);
    o.rear_seat = ParseOption("--rear-seat", a.rear_seat, Dimension::kLength);
    const ride::HalfCarRms r = ride::HalfCarSpectralRms(p, ride::IsoRoadSpectrum(c), o, explain);
    j.Text("road", ride::RoadClassName(c))
        .Add("heave_acceleration_rms", r.heave_acceleration, Dimension::kAcceleration, "m/s^2")
        .Add("pitch_acceleration_rms", r.pitch_acceleration, Dimension::kAngularAcceleration, "rad/s^2")
        .LegacyKey("pitch_acceleration_rms_rad_s2")
        .Add("front_seat_acceleration_rms", r.front_seat_acceleration, Dimension::kAcceleration, "m/s^2")
        .Add("rear_seat_acceleration_rms", r.rear_seat_acceleration, Dimension::kAcceleration, "m/s^2")
        .Add("front_seat_weighted_acceleration_rms", r.front_seat_weighted, Dimension::kAcceleration, "m/s^2")
        .Add("rear_seat_weighted_acceleration_rms", r.rear_seat_weighted, Dimension::kAcceleration, "m/s^2")
        .Add("front_suspension_travel_rms", r.front_travel, Dimension::kLength, "mm")
        .Add("rear_suspension_travel_rms", r.rear_travel, Dimension::kLength, "mm")
        .Add("front_dynamic_tyre_load_rms", r.front_tyre_load, Dimension::kForce, "N")
        .Add("rear_dynamic_tyre_load_rms", r.rear_tyre_load, Dimension::kForce, "N");
    rep.AddHeadline("Front seat a_w (Wk), class " + ride::RoadClassName(c),
                    {"front_seat_weighted_acceleration_rms"})
        .AddHeadline("Rear seat a_w (Wk)", {"rear_seat_weighted_acceleration_rms"})
        .AddHeadline("Pitch acceleration r.m.s.", {"pitch_acceleration_rms"});
  }
  Emit(rep, a.common);
}

}  // namespace

void AddHalfCar(CLI::App& ride) {
  auto* c = ride.add_subcommand(
      "half-car",
      "Half car (book 3.13, Gillespie ch. 5): pitch and bounce frequencies and nodes, Olley's "
      "criteria, wheelbase filtering; with --road the r.m.s. ride at the seats");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("--sprung-mass", a->mass, "Body mass M, e.g. \"1200 kg\"")->required();
  c->add_option("--pitch-inertia", a->inertia, "Body pitch inertia about the CG, e.g. \"1800 kg m^2\"")
      ->required();
  c->add_option("--cg-to-front", a->a, "CG to front axle a, e.g. \"1.2 m\"")->required();
  c->add_option("--cg-to-rear", a->b, "CG to rear axle b, e.g. \"1.4 m\"")->required();
  c->add_option("--front-spring", a->front_spring,
                "Front axle spring rate at the wheels (both), e.g. \"40 kN/m\"")
      ->required();
  c->add_option("--rear-spring", a->rear_spring, "Rear axle spring rate at the wheels")->required();
  c->add_option("--front-tyre", a->front_tyre, "Front axle tyre stiffness (both tyres)")->required();
  c->add_option("--rear-tyre", a->rear_tyre, "Rear axle tyre stiffness")->required();
  c->add_option("--front-damper", a->front_damper, "Front axle damping at the wheels")->capture_default_str();
  c->add_option("--rear-damper", a->rear_damper, "Rear axle damping at the wheels")->capture_default_str();
  c->add_option("--front-unsprung-mass", a->front_unsprung, "Front axle unsprung mass")
      ->capture_default_str();
  c->add_option("--rear-unsprung-mass", a->rear_unsprung, "Rear axle unsprung mass")->capture_default_str();
  c->add_option("--roll-frequency", a->roll_frequency, "Body roll frequency, for Olley's fourth criterion");
  c->add_option("--speed", a->speed, "Speed (wheelbase delay, road)")->capture_default_str();
  c->add_option("--road", a->road, "ISO 8608 class A-H for the r.m.s. ride");
  c->add_option("--front-seat", a->front_seat, "Front seat position ahead of the CG")->capture_default_str();
  c->add_option("--rear-seat", a->rear_seat, "Rear seat position ahead of the CG (negative behind)")
      ->capture_default_str();
  c->add_option("--f-min", a->f_min, "Lowest frequency of the responses")->capture_default_str();
  c->add_option("--f-max", a->f_max, "Highest frequency of the responses")->capture_default_str();
  c->add_option("--points", a->points, "Points of the response curves")->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
