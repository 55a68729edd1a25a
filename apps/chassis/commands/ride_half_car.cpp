// chassis ride half-car: pitch and bounce (book section 3.13; Gillespie ch. 5): frequencies and nodes of the body on
// its ride rates, Olley's flat-ride criteria, the damped modes of the four-degree-of-freedom half car, its frequency
// responses with wheelbase filtering and, with --road, the r.m.s. ride at the seats.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>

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
  std::string front_damper = "0 N s/m", rear_damper = "0 N s/m", front_unsprung = "80 kg", rear_unsprung = "80 kg";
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
  if (!(speed > 0.0)) throw InputError("--speed " + a.speed + ": the wheelbase delay and a road need a speed > 0");
  const double f1 = Positive("--f-min", a.f_min, Dimension::kFrequency), f2 = Positive("--f-max", a.f_max, Dimension::kFrequency);
  if (!(f2 > f1)) throw InputError("--f-max " + a.f_max + " must be above --f-min " + a.f_min);
  if (a.points < 2 || a.points > 100000) throw InputError("--points " + std::to_string(a.points) + " is outside [2, 100000]");

  Report rep;
  Explanation* explain = a.common.explain ? &rep.explanation : nullptr;
  const double L = p.cg_to_front + p.cg_to_rear;
  rep.title = "Half car: M " + Cell(p.sprung_mass) + " kg, I " + Cell(p.pitch_inertia) + " kg m^2, a " +
              Cell(p.cg_to_front) + " m, b " + Cell(p.cg_to_rear) + " m";
  const ride::PitchBounce pb = ride::AnalysePitchBounce(p, roll, explain);
  auto& j = rep.json;
  j["wheelbase_m"] = L;
  j["front_ride_rate_N_m"] = pb.front_ride_rate;
  j["rear_ride_rate_N_m"] = pb.rear_ride_rate;
  j["front_frequency_Hz"] = pb.front_frequency;
  j["rear_frequency_Hz"] = pb.rear_frequency;
  j["dynamic_index"] = pb.dynamic_index;
  j["spring_centre_m"] = pb.spring_centre;
  j["bounce_frequency_Hz"] = pb.bounce_frequency;
  j["pitch_frequency_Hz"] = pb.pitch_frequency;
  j["natural_frequencies_Hz"] = {pb.lower.frequency, pb.upper.frequency};
  nlohmann::json modes = nlohmann::json::array();
  TextTable mt{"Pitch and bounce on the ride rates", {"mode", "f Hz", "node m ahead of CG", "node"}, {}};
  for (const auto* m : {&pb.lower, &pb.upper}) {
    const bool finite = std::isfinite(m->node);
    modes.push_back({{"mode", m->name}, {"frequency_Hz", m->frequency},
                     {"node_m", finite ? nlohmann::json(m->node) : nlohmann::json(nullptr)},
                     {"node_in_wheelbase", m->node_in_wheelbase}});
    mt.rows.push_back({m->name, Cell(m->frequency), finite ? Cell(m->node) : "infinity",
                       m->node_in_wheelbase ? "inside the wheelbase" : "outside the wheelbase"});
  }
  j["modes"] = modes;
  rep.tables.push_back(std::move(mt));
  AddSummary(rep, "Bounce frequency", pb.bounce_frequency, "Hz");
  AddSummary(rep, "Pitch frequency", pb.pitch_frequency, "Hz");
  AddSummary(rep, "Dynamic index k^2/(ab)", pb.dynamic_index, "");
  nlohmann::json olley = nlohmann::json::array();
  TextTable ot{"Olley's flat-ride criteria", {"criterion", "met", "detail"}, {}};
  for (const auto& c : pb.olley) {
    olley.push_back({{"criterion", c.criterion}, {"pass", c.pass}, {"detail", c.detail}});
    ot.rows.push_back({c.criterion, c.pass ? "yes" : "no", c.detail});
  }
  j["olley"] = olley;
  rep.tables.push_back(std::move(ot));

  const auto damped = ride::HalfCarModes(p);
  nlohmann::json jd = nlohmann::json::array();
  TextTable dt{"Modes of the 4-DOF half car (with wheels and dampers)", {"mode", "f_n Hz", "zeta"}, {}};
  for (const auto& m : damped) {
    jd.push_back({{"dominant", m.dominant}, {"natural_frequency_Hz", m.natural_frequency}, {"damping_ratio", m.damping_ratio}});
    dt.rows.push_back({m.dominant, Cell(m.natural_frequency), Cell(m.damping_ratio, 3)});
  }
  j["damped_modes"] = jd;
  rep.tables.push_back(std::move(dt));

  j["speed_kmh"] = speed * 3.6;
  j["wheelbase_delay_s"] = L / speed;
  j["heave_filter_zero_Hz"] = speed / (2 * L);
  j["pitch_filter_zero_Hz"] = speed / L;
  AddSummary(rep, "Wheelbase filter at " + Cell(speed * 3.6) + " km/h: no heave input at", speed / (2 * L), "Hz");
  Curve frf{"frf", "Half-car responses per unit road displacement (wheelbase filtering)",
            {"frequency_Hz", "heave", "pitch_rad_per_m", "front_tyre_load_N_per_m", "rear_tyre_load_N_per_m",
             "heave_filter", "pitch_filter"},
            {}, 0, {1, 5}, "gain"};
  nlohmann::json jf = {{"frequency_Hz", nlohmann::json::array()}, {"heave", nlohmann::json::array()},
                       {"pitch_rad_per_m", nlohmann::json::array()}, {"heave_filter", nlohmann::json::array()},
                       {"pitch_filter", nlohmann::json::array()}};
  for (int i = 0; i < a.points; ++i) {
    const ride::HalfCarFrf r = ride::HalfCarResponse(p, speed, f1 * std::pow(f2 / f1, double(i) / (a.points - 1)));
    const std::vector<double> row{r.frequency, std::abs(r.heave), std::abs(r.pitch), std::abs(r.front_tyre_load),
                                  std::abs(r.rear_tyre_load), r.heave_filter, r.pitch_filter};
    bool ok = true;
    for (double v : row) ok = ok && std::isfinite(v);
    if (!ok) continue;  // exactly at an undamped resonance
    jf["frequency_Hz"].push_back(row[0]);
    jf["heave"].push_back(row[1]);
    jf["pitch_rad_per_m"].push_back(row[2]);
    jf["heave_filter"].push_back(row[5]);
    jf["pitch_filter"].push_back(row[6]);
    frf.rows.push_back(row);
  }
  j["frequency_response"] = jf;
  rep.curves.push_back(std::move(frf));

  if (!a.road.empty()) {
    const ride::RoadClass c = ride::ParseRoadClass(a.road);
    ride::HalfCarRmsOptions o;
    o.speed = speed;
    o.front_seat = ParseOption("--front-seat", a.front_seat, Dimension::kLength);
    o.rear_seat = ParseOption("--rear-seat", a.rear_seat, Dimension::kLength);
    const ride::HalfCarRms r = ride::HalfCarSpectralRms(p, ride::IsoRoadSpectrum(c), o, explain);
    j["road"] = ride::RoadClassName(c);
    j["heave_acceleration_rms_m_s2"] = r.heave_acceleration;
    j["pitch_acceleration_rms_rad_s2"] = r.pitch_acceleration;
    j["front_seat_acceleration_rms_m_s2"] = r.front_seat_acceleration;
    j["rear_seat_acceleration_rms_m_s2"] = r.rear_seat_acceleration;
    j["front_seat_weighted_acceleration_rms_m_s2"] = r.front_seat_weighted;
    j["rear_seat_weighted_acceleration_rms_m_s2"] = r.rear_seat_weighted;
    j["front_suspension_travel_rms_mm"] = r.front_travel * 1e3;
    j["rear_suspension_travel_rms_mm"] = r.rear_travel * 1e3;
    j["front_dynamic_tyre_load_rms_N"] = r.front_tyre_load;
    j["rear_dynamic_tyre_load_rms_N"] = r.rear_tyre_load;
    AddSummary(rep, "Front seat a_w (Wk), class " + ride::RoadClassName(c), r.front_seat_weighted, "m/s^2");
    AddSummary(rep, "Rear seat a_w (Wk)", r.rear_seat_weighted, "m/s^2");
    AddSummary(rep, "Pitch acceleration r.m.s.", r.pitch_acceleration, "rad/s^2");
  }
  Emit(rep, a.common);
}

}  // namespace

void AddHalfCar(CLI::App& ride) {
  auto* c = ride.add_subcommand("half-car",
                                "Half car (book 3.13, Gillespie ch. 5): pitch and bounce frequencies and nodes, Olley's "
                                "criteria, wheelbase filtering; with --road the r.m.s. ride at the seats");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("--sprung-mass", a->mass, "Body mass M, e.g. \"1200 kg\"")->required();
  c->add_option("--pitch-inertia", a->inertia, "Body pitch inertia about the CG, e.g. \"1800 kg m^2\"")->required();
  c->add_option("--cg-to-front", a->a, "CG to front axle a, e.g. \"1.2 m\"")->required();
  c->add_option("--cg-to-rear", a->b, "CG to rear axle b, e.g. \"1.4 m\"")->required();
  c->add_option("--front-spring", a->front_spring, "Front axle spring rate at the wheels (both), e.g. \"40 kN/m\"")->required();
  c->add_option("--rear-spring", a->rear_spring, "Rear axle spring rate at the wheels")->required();
  c->add_option("--front-tyre", a->front_tyre, "Front axle tyre stiffness (both tyres)")->required();
  c->add_option("--rear-tyre", a->rear_tyre, "Rear axle tyre stiffness")->required();
  c->add_option("--front-damper", a->front_damper, "Front axle damping at the wheels")->capture_default_str();
  c->add_option("--rear-damper", a->rear_damper, "Rear axle damping at the wheels")->capture_default_str();
  c->add_option("--front-unsprung-mass", a->front_unsprung, "Front axle unsprung mass")->capture_default_str();
  c->add_option("--rear-unsprung-mass", a->rear_unsprung, "Rear axle unsprung mass")->capture_default_str();
  c->add_option("--roll-frequency", a->roll_frequency, "Body roll frequency, for Olley's fourth criterion");
  c->add_option("--speed", a->speed, "Speed (wheelbase delay, road)")->capture_default_str();
  c->add_option("--road", a->road, "ISO 8608 class A-H for the r.m.s. ride");
  c->add_option("--front-seat", a->front_seat, "Front seat position ahead of the CG")->capture_default_str();
  c->add_option("--rear-seat", a->rear_seat, "Rear seat position ahead of the CG (negative behind)")->capture_default_str();
  c->add_option("--f-min", a->f_min, "Lowest frequency of the responses")->capture_default_str();
  c->add_option("--f-max", a->f_max, "Highest frequency of the responses")->capture_default_str();
  c->add_option("--points", a->points, "Points of the response curves")->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
