// chassis loads car.toml --accel 0.3g --grade 10%: axle loads in straight-line motion, static, on a slope,
// accelerating or braking, parked, and towing (book sections 1.5.1, 1.5.2 and 1.5.4).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "analysis_options.hpp"
#include "chassis/core/constants.hpp"
#include "chassis/mechanics/dalembert_loads.hpp"
#include "chassis/mechanics/parking_brake.hpp"
#include "chassis/mechanics/straight_line_loads.hpp"
#include "chassis/mechanics/towing.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "towing_option.hpp"

namespace chassis::cli {
namespace {

constexpr double kDeg = 180.0 / kPi;

struct Options {
  mechanics::StraightLineCase c;
  double friction = 0.0;
  std::optional<mechanics::Trailer> trailer;
};

// A difference that is zero but for rounding is shown as 0.
double Clean(double x, double scale) { return std::abs(x) < 1e-9 * std::abs(scale) ? 0.0 : x; }

std::vector<std::string> LoadRow(const std::string& what, double front, double rear, double static_front) {
  return {what, Cell(front, 5), Cell(rear, 5), Cell(100.0 * front / (front + rear), 3),
          Cell(Clean(static_front - front, static_front), 4)};
}

void ParkingBrakeJson(nlohmann::json& j, const mechanics::ParkingBrakeResult& p) {
  j = {{"axle", mechanics::ParkingBrakeAxleName(p.axle)},
       {"grade_pct", std::tan(p.grade) * 100.0},
       {"brake_force_N", p.brake_force},
       {"friction_demand",
        std::isfinite(p.friction_demand) ? nlohmann::json(p.friction_demand) : nlohmann::json(nullptr)},
       {"holds", p.holds},
       {"steepest_uphill_pct", std::tan(p.steepest.facing_uphill) * 100.0},
       {"steepest_uphill_deg", p.steepest.facing_uphill * kDeg},
       {"steepest_downhill_pct", std::tan(p.steepest.facing_downhill) * 100.0},
       {"steepest_downhill_deg", p.steepest.facing_downhill * kDeg}};
}

Report BuildReport(const mechanics::Vehicle& v, const Options& o) {
  Report rep;
  const auto& c = o.c;
  const double g = kStandardGravity;
  rep.title = "Axle loads of " + v.name + (o.trailer ? " towing " + o.trailer->name : "");
  Explanation& ex = rep.explanation;
  auto& j = rep.json;
  j["vehicle"] = v.name;
  j["acceleration_m_s2"] = c.acceleration;
  j["acceleration_g"] = c.acceleration / g;
  j["grade_pct"] = std::tan(c.road.grade) * 100.0;
  j["speed_kmh"] = c.speed * 3.6;
  j["headwind_kmh"] = c.road.headwind * 3.6;
  j["parked"] = !c.rolling;

  // The static cases and the case asked for (Newton), with d'Alembert as the check.
  ex.Section("Static loads on the level (book Eqs. 1.13-1.14, theta = 0)");
  const mechanics::StraightLineLoads level = mechanics::StaticLoadsOnSlope(v, 0.0, &ex);
  ex.Section("Static loads on the slope (book Eqs. 1.13-1.14)");
  const mechanics::StraightLineLoads slope = mechanics::StaticLoadsOnSlope(v, c.road.grade, &ex);
  ex.Section("The case: Newtonian solution (book Eqs. 1.15-1.24)");
  const mechanics::StraightLineLoads car = mechanics::SolveStraightLineLoads(v, c, &ex);
  ex.Section("The case: d'Alembert check (book Eqs. 1.28-1.31)");
  const mechanics::AxleLoads check = mechanics::DAlembertAxleLoads(v, c.acceleration, c.speed, c.road, &ex);

  TextTable loads{"Axle loads" + std::string(o.trailer ? " (car alone)" : ""),
                  {"case", "front N", "rear N", "front %", "transfer N"},
                  {}};
  loads.rows.push_back(LoadRow("static, level", level.front, level.rear, level.static_front));
  loads.rows.push_back(LoadRow("static, on the grade", slope.front, slope.rear, level.static_front));
  loads.rows.push_back(LoadRow("this case", car.front, car.rear, level.static_front));

  double front = car.front, rear = car.rear, force = car.ground_force, transfer = car.transfer;
  std::optional<mechanics::TowingLoads> towing;
  if (o.trailer) {
    mechanics::TowingCase tc;
    tc.acceleration = c.acceleration;
    tc.speed = c.speed;
    tc.road = c.road;
    tc.rolling = c.rolling;
    tc.friction = o.friction;
    ex.Section("The case with the trailer (book section 1.5.4)");
    towing = mechanics::SolveTowingLoads(v, *o.trailer, tc, &ex);
    mechanics::TowingCase parked;
    parked.rolling = false;
    const auto level_t = mechanics::SolveTowingLoads(v, *o.trailer, parked);
    parked.road.grade = c.road.grade;
    const auto slope_t = mechanics::SolveTowingLoads(v, *o.trailer, parked);
    TextTable t{"Axle loads towing",
                {"case", "front N", "rear N", "front %", "transfer N", "hitch N", "trailer N", "drawbar N"},
                {}};
    auto row = [&](const std::string& what, const mechanics::TowingLoads& l) {
      auto r = LoadRow(what, l.front, l.rear, l.car_static_front);
      r.push_back(Cell(l.hitch_load, 4));
      r.push_back(Cell(l.trailer_axle, 5));
      r.push_back(Cell(l.drawbar_pull, 4));
      return r;
    };
    t.rows.push_back(row("static, level", level_t));
    t.rows.push_back(row("static, on the grade", slope_t));
    t.rows.push_back(row("this case", *towing));
    rep.tables.push_back(std::move(t));
    front = towing->front;
    rear = towing->rear;
    force = towing->ground_force;
    transfer = towing->transfer;
  }
  rep.tables.insert(rep.tables.begin(), std::move(loads));

  AddSummary(rep, "Front axle load", front, "N", 5);
  rep.summary.back().second += " (" + Cell(100.0 * front / (front + rear), 3) + " %)";
  AddSummary(rep, "Rear axle load", rear, "N", 5);
  AddSummary(rep, "Load transfer to the rear", Clean(transfer, level.front), "N", 5);
  AddSummary(rep,
             !c.rolling     ? "Held by the parking brake"
             : force >= 0.0 ? "Tractive force needed"
                            : "Braking force needed",
             std::abs(force), "N", 5);
  j["front_axle_load_N"] = front;
  j["rear_axle_load_N"] = rear;
  j["load_transfer_N"] = Clean(transfer, level.front);
  j["front_axle_share_pct"] = 100.0 * front / (front + rear);
  j["tyre_force_N"] = force;
  j["static_front_axle_load_N"] = level.front;
  j["static_rear_axle_load_N"] = level.rear;
  j["slope_front_axle_load_N"] = slope.front;
  j["slope_rear_axle_load_N"] = slope.rear;
  j["car_alone"] = {{"front_axle_load_N", car.front},
                    {"rear_axle_load_N", car.rear},
                    {"load_transfer_N", car.transfer},
                    {"tyre_force_N", car.ground_force},
                    {"transfer_acceleration_N", car.transfer_acceleration},
                    {"transfer_grade_N", car.transfer_grade},
                    {"transfer_drag_N", car.transfer_drag},
                    {"transfer_lift_N", car.transfer_lift},
                    {"drag_N", car.drag},
                    {"lift_front_N", car.lift_front},
                    {"lift_rear_N", car.lift_rear},
                    {"rolling_resistance_N", car.rolling_front + car.rolling_rear},
                    {"gradient_resistance_N", car.gradient},
                    {"dalembert_front_axle_load_N", check.front},
                    {"dalembert_rear_axle_load_N", check.rear}};
  if (car.front_lifts || (towing && towing->front < 0.0))
    rep.warnings.push_back(
        "the front axle load is negative: the front wheels have lifted, and the rigid-body loads "
        "no longer hold beyond that point");
  if (car.rear_lifts || (towing && towing->rear < 0.0))
    rep.warnings.push_back("the rear axle load is negative: the rear wheels have lifted");

  // The parking brake on the slope of the case (the car's own, holding the trailer too when towing).
  ex.Section("Parking brake on the grade (book section 1.5.1)");
  const mechanics::ParkingBrakeResult pb =
      o.trailer ? mechanics::TowingParkingBrakeHold(v, *o.trailer, c.road.grade, o.friction)
                : mechanics::ParkingBrakeHold(v, c.road.grade, o.friction, std::nullopt, &ex);
  ParkingBrakeJson(j["parking_brake"], pb);
  j["parking_brake"]["friction"] = o.friction;
  TextTable park{"Parking brake (mu = " + Cell(o.friction, 3) + ")", {"item", "value"}, {}};
  park.rows.push_back({"braked axle", mechanics::ParkingBrakeAxleName(pb.axle)});
  park.rows.push_back({"force held on this grade", Cell(pb.brake_force, 4) + " N"});
  park.rows.push_back(
      {"friction demand", std::isfinite(pb.friction_demand) ? Cell(pb.friction_demand, 3) : "-"});
  park.rows.push_back({"holds", pb.holds ? "yes" : "no"});
  park.rows.push_back(
      {"steepest slope facing uphill", Cell(std::tan(pb.steepest.facing_uphill) * 100.0, 3) + " %"});
  park.rows.push_back(
      {"steepest slope facing downhill", Cell(std::tan(pb.steepest.facing_downhill) * 100.0, 3) + " %"});
  rep.tables.push_back(std::move(park));
  if (!pb.holds && c.road.grade != 0.0)
    rep.warnings.push_back(std::string("the parking brake on the ") +
                           mechanics::ParkingBrakeAxleName(pb.axle) +
                           " axle does not hold on this grade at mu = " + Cell(o.friction, 3));

  if (towing) {
    AddTowingLoads(rep, *towing);
    AddTowingChecks(rep, v, *o.trailer, *towing);
  }
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand(
      "loads",
      "Axle loads static, on a slope, accelerating or braking, parked and towing, with the "
      "load transfer (book sections 1.5.1-1.5.2, 1.5.4)");
  struct Args {
    CommonArgs common;
    std::string accel = "0 m/s^2";
    std::string grade = "0%";
    std::string speed = "0 km/h";
    std::string wind = "0 km/h";
    std::string mu;
    std::string trailer;
  };
  auto args = std::make_shared<Args>();
  AddCommonOptions(c, args->common);
  c->add_option("--accel", args->accel, "Acceleration along the road: 0.3g, \"2 m/s^2\"; negative brakes")
      ->capture_default_str();
  c->add_option("--grade", args->grade, "Road grade: 10%, \"1 in 12\" or \"5 deg\" (positive: front uphill)")
      ->capture_default_str();
  c->add_option("--speed", args->speed, "Road speed for drag and lift, e.g. \"100 km/h\"")
      ->capture_default_str();
  c->add_option("--wind", args->wind, "Headwind, e.g. \"20 km/h\" (negative: tailwind)")
      ->capture_default_str();
  c->add_option("--mu", args->mu, "Tyre/road friction for the parking brake (default: tyres.friction)");
  c->add_option("--trailer", args->trailer, "Trailer or caravan file (TOML): solve car and trailer together");
  c->callback([args] {
    const auto file = LoadVehicle(args->common);
    Options o;
    o.c.acceleration = ParseBoundedOption("--accel", args->accel, units::Dimension::kAcceleration,
                                          Range::Closed(-30.0, 30.0), "m/s^2");
    o.c.road.grade = ParseGradeOption("--grade", args->grade);
    o.c.speed = ParseBoundedOption("--speed", args->speed, units::Dimension::kSpeed,
                                   Range::Closed(0.0, 150.0), "km/h");
    o.c.road.headwind = ParseBoundedOption("--wind", args->wind, units::Dimension::kSpeed,
                                           Range::Closed(-100.0, 100.0), "km/h");
    // At rest with no acceleration the vehicle is parked: no drag, no rolling resistance (book
    // section 1.5.1).
    o.c.rolling = !(o.c.acceleration == 0.0 && o.c.speed == 0.0);
    o.friction = ParseFrictionOption(args->mu, file.vehicle.tyres.friction);
    o.trailer = LoadTrailerOption(args->trailer);
    Emit(BuildReport(file.vehicle, o), args->common);
  });
}

const CommandRegistration kRegistration(40, Register);

}  // namespace
}  // namespace chassis::cli
