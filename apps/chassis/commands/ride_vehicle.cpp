// chassis ride car.toml --road C --speed "80 km/h": the seven-degree-of-freedom full car of the vehicle file (its
// [suspension] sections) on a generated two-track ISO 8608 road, in the time domain (book section 3.13).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/full_car_simulation.hpp"
#include "chassis/ride/vehicle_ride.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;

struct Args {
  CommonArgs common;
  std::string road, speed = "80 km/h", length = "2 km", spacing = "0.05 m", coherence = "isotropic";
  std::string seat = "0.3 m,0.35 m", pitch_inertia, roll_inertia;
  std::uint64_t seed = 1;
  bool no_lift_off = false;
};

const char* kCorners[4] = {"FL", "FR", "RL", "RR"};

void Run(const Args& a) {
  if (a.common.vehicle_path.empty())
    throw InputError("chassis ride: give a vehicle file (chassis ride car.toml --road C) or a calculator: "
                     "quarter-car, half-car, road, weighting");
  const io::VehicleFile file = LoadVehicle(a.common);
  if (!file.suspension)
    throw InputError(file.source + ": has no [suspension.front] / [suspension.rear] sections, which the ride model "
                     "needs (docs/vehicle-file.md); or use chassis ride quarter-car");
  ride::VehicleRideOptions vo;
  if (!a.pitch_inertia.empty()) vo.pitch_inertia = Positive("--pitch-inertia", a.pitch_inertia, Dimension::kMomentOfInertia);
  if (!a.roll_inertia.empty()) vo.roll_inertia = Positive("--roll-inertia", a.roll_inertia, Dimension::kMomentOfInertia);
  const ride::VehicleRide vr = ride::FullCarFromVehicle(file.vehicle, *file.suspension, vo);
  const ride::FullCarParameters& p = vr.car;

  Report rep;
  rep.title = "Ride of " + file.vehicle.name + " (7-DOF full car)";
  Explanation* explain = a.common.explain ? &rep.explanation : nullptr;
  auto& j = rep.json;
  j["vehicle"] = file.vehicle.name;
  j["sprung_mass_kg"] = p.sprung_mass;
  j["pitch_inertia_kg_m2"] = p.pitch_inertia;
  j["roll_inertia_kg_m2"] = p.roll_inertia;
  j["cg_to_front_m"] = p.cg_to_front;
  nlohmann::json axles = nlohmann::json::object();
  for (const auto& [name, axle] : {std::pair<std::string, const ride::FullCarAxle*>{"front", &p.front},
                                   std::pair<std::string, const ride::FullCarAxle*>{"rear", &p.rear}})
    axles[name] = {{"wheel_rate_N_m", axle->wheel_rate}, {"tyre_rate_N_m", axle->tyre_rate},
                   {"unsprung_mass_kg", axle->unsprung_mass}, {"bar_roll_stiffness_N_m_rad", axle->bar_roll_stiffness},
                   {"damper_bump_N_s_m", axle->damper.bump}, {"damper_rebound_N_s_m", axle->damper.rebound}};
  j["axles"] = axles;
  const auto modes = ride::FullCarModes(p);
  nlohmann::json jm = nlohmann::json::array(), freqs = nlohmann::json::array();
  TextTable mt{"Undamped modes of the full car", {"mode", "f Hz"}, {}};
  for (const auto& m : modes) {
    jm.push_back({{"mode", m.dominant}, {"frequency_Hz", m.frequency}, {"shape", m.shape}});
    freqs.push_back(m.frequency);
    mt.rows.push_back({m.dominant, Cell(m.frequency)});
  }
  j["natural_frequencies_Hz"] = freqs;
  j["mode_shapes"] = jm;
  rep.tables.push_back(std::move(mt));
  j["notes"] = vr.notes;
  for (const auto& n : vr.notes) rep.warnings.push_back(n);

  if (!a.road.empty()) {
    const ride::RoadClass c = ride::ParseRoadClass(a.road);
    const double v = ParseOption("--speed", a.speed, Dimension::kSpeed);
    if (!(v > 0.0)) throw InputError("--speed " + a.speed + ": the ride on a road needs a speed > 0");
    ride::TrackCoherence coherence;
    if (a.coherence == "isotropic") {
      coherence = ride::TrackCoherence::kIsotropic;
    } else if (a.coherence == "identical") {
      coherence = ride::TrackCoherence::kIdentical;
    } else if (a.coherence == "independent") {
      coherence = ride::TrackCoherence::kIndependent;
    } else {
      throw InputError("--coherence " + a.coherence + ": give isotropic, identical or independent");
    }
    const auto comma = a.seat.find(',');
    if (comma == std::string::npos) throw InputError("--seat " + a.seat + ": give x,y from the sprung CG, e.g. \"0.3 m,0.35 m\"");
    ride::FullCarSimulationOptions o;
    o.seat = {ParseOption("--seat", a.seat.substr(0, comma), Dimension::kLength),
              ParseOption("--seat", a.seat.substr(comma + 1), Dimension::kLength)};
    o.speed = v;
    o.lift_off = !a.no_lift_off;
    ride::SynthesisOptions so;
    so.length = Positive("--length", a.length, Dimension::kLength) + p.cg_to_front + p.cg_to_rear;
    so.spacing = Positive("--spacing", a.spacing, Dimension::kLength);
    so.seed = a.seed;
    const double track = 0.5 * (p.track_front + p.track_rear);
    const ride::TwoTrackProfile road = ride::GenerateTwoTracks(ride::IsoRoadSpectrum(c), track, so, coherence);
    o.settle_time = std::min(2.0, 0.25 * (so.length - p.cg_to_front - p.cg_to_rear) / v);
    const ride::FullCarSimulation t = ride::SimulateFullCar(p, road, o, explain);
    j["road"] = ride::RoadClassName(c);
    j["speed_kmh"] = v * 3.6;
    j["track_coherence"] = a.coherence;
    j["length_m"] = so.length;
    j["seed"] = a.seed;
    j["heave_acceleration_rms_m_s2"] = t.heave_acceleration_rms;
    j["pitch_acceleration_rms_rad_s2"] = t.pitch_acceleration_rms;
    j["roll_acceleration_rms_rad_s2"] = t.roll_acceleration_rms;
    j["seat_acceleration_rms_m_s2"] = t.seat_acceleration_rms;
    j["roll_angle_rms_deg"] = t.roll_angle_rms * 180.0 / 3.14159265358979323846;
    j["lift_offs"] = t.lift_offs;
    j["road_work_J"] = t.road_work;
    j["damper_dissipation_J"] = t.damper_dissipation;
    j["energy_residual_J"] = t.energy_residual;
    nlohmann::json corners = nlohmann::json::object();
    TextTable ct{"Corners", {"corner", "dynamic tyre load N", "travel mm", "min tyre load N"}, {}};
    for (std::size_t i = 0; i < 4; ++i) {
      corners[kCorners[i]] = {{"dynamic_tyre_load_rms_N", t.dynamic_tyre_load_rms[i]},
                              {"suspension_travel_rms_mm", t.travel_rms[i] * 1e3},
                              {"static_tyre_load_N", t.static_tyre_load[i]}, {"min_tyre_load_N", t.min_tyre_load[i]}};
      ct.rows.push_back({kCorners[i], Cell(t.dynamic_tyre_load_rms[i]), Cell(t.travel_rms[i] * 1e3), Cell(t.min_tyre_load[i])});
    }
    j["corners"] = corners;
    rep.tables.push_back(std::move(ct));
    rep.summary.emplace_back("Road", "ISO 8608 class " + ride::RoadClassName(c) + " at " + Cell(v * 3.6) +
                                         " km/h, two tracks (" + a.coherence + ")");
    if (t.comfort) {
      j["weighted_acceleration_rms_m_s2"] = t.comfort->weighted_rms;
      j["vdv_m_s175"] = t.comfort->vdv;
      j["comfort"] = t.comfort->comfort;
      AddSummary(rep, "Seat a_w (Wk)", t.comfort->weighted_rms, "m/s^2");
      rep.summary.back().second += " (" + text::Join(t.comfort->comfort, " / ") + ")";
      AddSummary(rep, "VDV at the seat", t.comfort->vdv, "m/s^1.75");
    }
    AddSummary(rep, "Heave acceleration r.m.s.", t.heave_acceleration_rms, "m/s^2");
    AddSummary(rep, "Pitch acceleration r.m.s.", t.pitch_acceleration_rms, "rad/s^2");
    AddSummary(rep, "Roll acceleration r.m.s.", t.roll_acceleration_rms, "rad/s^2");
    Curve trace{"time", "Full car over the two tracks",
                {"time_s", "heave_acceleration_m_s2", "pitch_acceleration_rad_s2", "roll_acceleration_rad_s2",
                 "seat_acceleration_m_s2", "tyre_load_FL_N", "tyre_load_FR_N", "tyre_load_RL_N", "tyre_load_RR_N"},
                {}, 0, {4}, "seat acceleration (m/s^2)"};
    const std::size_t every = a.common.html.empty() ? 1 : std::max<std::size_t>(1, t.time.size() / 4000);
    for (std::size_t i = 0; i < t.time.size(); i += every)
      trace.rows.push_back({t.time[i], t.heave_acceleration[i], t.pitch_acceleration[i], t.roll_acceleration[i],
                            t.seat_acceleration[i], t.tyre_load[0][i], t.tyre_load[1][i], t.tyre_load[2][i],
                            t.tyre_load[3][i]});
    rep.curves.push_back(std::move(trace));
  }
  Emit(rep, a.common);
}

}  // namespace

void AddVehicleRide(CLI::App& ride) {
  auto a = std::make_shared<Args>();
  AddCommonOptions(&ride, a->common, false);
  ride.add_option("vehicle", a->common.vehicle_path, "Vehicle file (TOML) with [suspension] sections");
  ride.add_option("--road", a->road, "ISO 8608 class A-H of the two-track road");
  ride.add_option("--speed", a->speed, "Speed")->capture_default_str();
  ride.add_option("--length", a->length, "Length of the generated road")->capture_default_str();
  ride.add_option("--spacing", a->spacing, "Sample spacing of the generated road")->capture_default_str();
  ride.add_option("--seed", a->seed, "Seed of the generated road")->capture_default_str();
  ride.add_option("--coherence", a->coherence, "Left-right coherence: isotropic, identical or independent")
      ->capture_default_str();
  ride.add_option("--seat", a->seat, "Seat position x,y from the sprung CG (ahead, left)")->capture_default_str();
  ride.add_option("--pitch-inertia", a->pitch_inertia, "Body pitch inertia (default: estimated)");
  ride.add_option("--roll-inertia", a->roll_inertia, "Body roll inertia (default: estimated)");
  ride.add_flag("--no-lift-off", a->no_lift_off, "Linear tyres that may pull");
  ride.callback([a, &ride] {
    if (!ride.get_subcommands().empty()) return;  // a calculator ran
    Run(*a);
  });
}

}  // namespace chassis::cli::ride_cli
