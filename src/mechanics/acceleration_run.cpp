#include "chassis/mechanics/acceleration_run.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"
#include "chassis/core/units.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/traction_limit.hpp"
#include "chassis/mechanics/tractive_effort.hpp"
#include "run_phase.hpp"
#include "straight_line_model.hpp"

namespace chassis::mechanics {
namespace {

namespace odeint = boost::numeric::odeint;
using detail::StraightLineModel;
using namespace detail::run;  // Phase, Rates, RatesIn, TractionMargin, EngagedPhase, FindCrossing
using State = std::array<double, 4>;  // distance m, speed m/s, drive work J, resistance work J

constexpr std::size_t kMaxSteps = 200000;   // integrator steps of one run: far beyond any real run (a few hundred)
constexpr std::size_t kMaxPhases = 10000;   // phases (events) of one run: gears, shifts, clutch, traction switches
constexpr double kMaxSamples = 1e6;         // trace samples up to max_time

void CheckOptions(const AccelerationRunOptions& o) {
  ParameterChecker c;
  using units::Dimension;
  c.InRange("max_time", o.max_time, Range::Positive(3600.0), Dimension::kTime, "s");
  c.InRange("output_interval", o.output_interval, Range::Positive(10.0), Dimension::kTime, "s");
  c.InRange("end_distance", o.end_distance, Range::NonNegative(1e5), Dimension::kLength, "m");
  c.InRange("end_speed", o.end_speed, Range::NonNegative(200.0), Dimension::kSpeed, "km/h");
  c.InRange("relative_tolerance", o.relative_tolerance, Range::Closed(1e-12, 1e-2), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  if (o.max_time / o.output_interval > kMaxSamples)
    throw InputError("output_interval = " + text::FormatNumber(o.output_interval) + " s over max_time = " +
                     text::FormatNumber(o.max_time) + " s gives more than 10^6 trace samples; use an interval of at "
                     "least " + text::FormatNumber(o.max_time / kMaxSamples) + " s");
}

}  // namespace

const char* RedlineBehaviourName(RedlineBehaviour b) {
  return b == RedlineBehaviour::kRunEnds ? "run ends" : "limiter holds the speed";
}

namespace detail {

std::vector<double> OptimumShiftSpeeds(const StraightLineModel& m) {
  const std::size_t n = m.gear_count();
  const Vehicle& v = m.vehicle();
  std::vector<double> shifts;
  for (std::size_t g = 0; g + 1 < n; ++g) {
    const GearSpeedRange range = SpeedRangeInGear(v, g);
    const double top = range.max_speed;
    // Scan upwards for the first speed where the next gear pulls at least as hard, then refine by bisection.
    const int samples = 400;
    double shift = top;
    double previous = range.min_speed;
    std::size_t cursor_here = 1, cursor_next = 1;  // the scan rises: each table search starts where the last ended
    for (int i = 1; i <= samples; ++i) {
      const double s = range.min_speed + (top - range.min_speed) * i / samples;
      if (m.TractiveEffort(g + 1, s, cursor_next) >= m.TractiveEffort(g, s, cursor_here)) {
        double lo = previous, hi = s;
        for (int k = 0; k < 50; ++k) {
          const double mid = 0.5 * (lo + hi);
          (m.TractiveEffort(g + 1, mid) >= m.TractiveEffort(g, mid) ? hi : lo) = mid;
        }
        shift = hi;
        break;
      }
      previous = s;
    }
    shifts.push_back(std::min(shift, top));
  }
  return shifts;
}

AccelerationRunResult SimulateAcceleration(const StraightLineModel& m, const AccelerationRunOptions& o,
                                           Explanation* explain) {
  CheckOptions(o);
  const Vehicle& v = m.vehicle();
  AccelerationRunResult result;
  result.at_redline = o.at_redline;
  result.shift_speeds = OptimumShiftSpeeds(m);
  const std::size_t last_gear = m.gear_count() - 1;
  const bool traction = o.traction_limited;

  Phase phase = EngagedPhase(m, 0, 0.0, traction);
  const Rates launch = RatesIn(m, phase, 0.0);
  if (explain) {
    explain->Section("Acceleration from rest (book Eq. 1.8)");
    explain->Add({"Tractive effort at launch in gear 1", "book Eq. 1.1", "TE = T_e n_g n_d eta / r",
                  {{"T_e", v.powertrain.torque_curve(OperatingEngineSpeed(v, 0, 0.0)), "N m"},
                   {"n_g n_d", OverallRatio(v, 0), ""},
                   {"eta", v.powertrain.efficiency, ""},
                   {"r", v.tyres.rolling_radius, "m"}},
                  {"TE", FullLoadTractiveEffort(v, 0, 0.0), "N"},
                  launch.traction_limited ? "more than the tyres can transmit: the traction limit applies" : ""});
    const AxleLoads rest = DynamicAxleLoads(v, 0.0, 0.0, o.road);
    explain->Add({"Traction limit at launch", "book section 1.5.3",
                  "F_traction = mu (N_10 + k TR / m_c) / (1 + mu k / m_c) (FWD; RWD with N_20 and -k), k = m h / L",
                  {{"mu", v.tyres.friction, ""},
                   {"N_10", rest.front, "N"},
                   {"N_20", rest.rear, "N"},
                   {"k", LoadTransferPerAcceleration(v), "kg"},
                   {"TR", launch.resistance, "N"},
                   {"m_c", ContactPatchMass(v), "kg"}},
                  {"F_traction", m.Traction(0.0, launch.resistance).max_drive_force, "N"},
                  std::string("drive ") + DriveLayoutName(v.powertrain.drive)});
    if (launch.traction_limited)
      explain->Add({"Initial acceleration, tyre-limited", "book Eq. 1.8 at the contact patch", "a = (F_traction - TR) / m_c",
                    {{"F_traction", launch.contact_force, "N"}, {"TR", launch.resistance, "N"},
                     {"m_c", ContactPatchMass(v), "kg"}},
                    {"a", launch.acceleration, "m/s^2"},
                    "m_c: the car and its undriven wheels; the engine and driven wheels are spun up by the driveline"});
    else
      explain->Add({"Initial acceleration, engine-limited", "book Eq. 1.8", "a = (TE - TR) / m_eff",
                    {{"TE", launch.tractive_effort, "N"}, {"TR", launch.resistance, "N"},
                     {"m_eff", m.effective_mass(0, phase.slipping), "kg"}},
                    {"a", launch.acceleration, "m/s^2"}, ""});
  }
  if (launch.acceleration <= 0.0) {
    result.completed = false;
    result.message = "the car cannot move off: the drive force " + text::FormatNumber(launch.contact_force, 5) +
                     " N does not exceed the starting resistance " + text::FormatNumber(launch.resistance, 5) + " N";
    result.trace.push_back({0.0, 0.0, 0.0, 0.0, 1, launch.contact_force, launch.engine_speed,
                            launch.traction_limited});
    return result;
  }

  double shift_end = 0.0;
  auto system = [&](const State& x, State& dxdt, double /*t*/) {
    const Rates r = RatesIn(m, phase, x[1]);
    const double s = std::max(x[1], 0.0);
    dxdt[0] = s;
    dxdt[1] = r.acceleration;
    dxdt[2] = r.tractive_effort * s;
    dxdt[3] = r.resistance * s;
  };
  auto stepper = odeint::make_dense_output(1e-9, o.relative_tolerance, odeint::runge_kutta_dopri5<State>());
  State x{0.0, 0.0, 0.0, 0.0};
  double t = 0.0;
  stepper.initialize(x, t, 1e-3);

  auto gear_of = [&] { return phase.kind == Phase::kShifting ? 0 : static_cast<int>(phase.gear) + 1; };
  if (o.keep_trace)
    result.trace.reserve(static_cast<std::size_t>(std::min(o.max_time / o.output_interval, 4096.0)) + 16);
  double last_sample = -1.0;
  auto sample = [&](double time, const State& s) {
    last_sample = time;
    if (!o.keep_trace) return;
    const Rates r = RatesIn(m, phase, s[1]);
    result.trace.push_back({time, s[0], s[1], r.acceleration, gear_of(), r.contact_force, r.engine_speed,
                            r.traction_limited});
  };
  sample(0.0, x);
  double next_output = o.output_interval;

  // Milestones: component of the state, target value, where to store the time.
  struct Target {
    int component;
    double value;
    std::optional<double>* time;
    std::optional<double>* speed;
  };
  std::optional<double> t80, t120;
  const std::array<Target, 6> targets = {
      Target{1, 50.0 * kKilometrePerHour, &result.to_50_kmh.time, &result.to_50_kmh.speed},
      Target{1, 100.0 * kKilometrePerHour, &result.to_100_kmh.time, &result.to_100_kmh.speed},
      Target{1, 80.0 * kKilometrePerHour, &t80, nullptr},
      Target{1, 120.0 * kKilometrePerHour, &t120, nullptr},
      Target{0, 400.0, &result.standing_400_m.time, &result.standing_400_m.speed},
      Target{0, 1000.0, &result.standing_1_km.time, &result.standing_1_km.speed}};

  State at;
  auto state_at = [&](double time) -> const State& {
    stepper.calc_state(time, at);
    return at;
  };
  // The run is over once it is past the end distance and at the end speed, or no longer gaining speed.
  auto finished = [&](const State& s) {
    if (s[0] < o.end_distance) return false;
    return s[1] >= o.end_speed || (phase.kind != Phase::kShifting && RatesIn(m, phase, s[1]).acceleration < 1e-3);
  };
  auto milestones = [&](double t0, double t_end, auto&& position_at) {
    for (const Target& target : targets) {
      if (*target.time) continue;
      const auto c = static_cast<std::size_t>(target.component);
      if (position_at(t_end)[c] < target.value) continue;
      const double te = FindCrossing([&](double tt) { return position_at(tt)[c] - target.value; }, t0, t_end);
      *target.time = te;
      if (target.speed) *target.speed = position_at(te)[1];
    }
  };
  auto outputs = [&](double t_end, auto&& position_at) {
    while (next_output <= t_end && next_output <= o.max_time) {
      sample(next_output, position_at(next_output));
      next_output += o.output_interval;
    }
  };

  // Event functions of the current phase, negative inside it; an event fires where one crosses to >= 0. An event
  // is armed once its function has been seen negative, so that a restart on a switch does not fire it again.
  enum Event { kShift, kShiftEnd, kRedline, kClutch, kTraction, kEventCount };
  auto event_value = [&](int e, double time, const State& s) {
    switch (e) {
      case kShift: return s[1] - result.shift_speeds[phase.gear];
      case kShiftEnd: return time - shift_end;
      case kRedline: return s[1] - m.redline_speed(last_gear);
      case kClutch: return s[1] - m.clutch_speed(0);
      default: {
        const double margin = TractionMargin(m, phase, s[1]);
        return phase.tyre_limited ? -margin : margin;
      }
    }
  };
  auto event_active = [&](int e) {
    switch (e) {
      case kShift: return phase.kind == Phase::kDrive && phase.gear < last_gear;
      case kShiftEnd: return phase.kind == Phase::kShifting;
      case kRedline: return phase.kind == Phase::kDrive && phase.gear == last_gear;
      case kClutch: return phase.kind == Phase::kDrive && phase.slipping;
      default: return phase.kind == Phase::kDrive && traction;
    }
  };
  std::array<bool, kEventCount> armed{};
  auto arm = [&](double time, const State& s) {
    for (int e = 0; e < kEventCount; ++e) armed[static_cast<std::size_t>(e)] = event_active(e) && event_value(e, time, s) < 0.0;
  };
  arm(t, x);

  std::size_t steps = 0, phases = 0;
  bool done = false;
  auto reach_redline = [&] {
    result.redline_time = t;
    x[1] = m.redline_speed(last_gear);
    phase.kind = Phase::kLimiter;
    phase.tyre_limited = false;
    sample(t, x);
    done = true;
  };
  // Engages a gear at the current speed; a gear engaged at or above its up-shift speed (or the top gear at its
  // redline) passes on at once.
  std::function<void()> shift_up;
  auto engage = [&](std::size_t gear) {
    phase = EngagedPhase(m, gear, x[1], traction);
    if (gear < last_gear && x[1] >= result.shift_speeds[gear]) return shift_up();
    if (gear == last_gear && x[1] >= m.redline_speed(last_gear)) return reach_redline();
    sample(t, x);
  };
  shift_up = [&] {
    if (v.powertrain.shift_time > 0.0) {
      phase = Phase{Phase::kShifting, phase.gear + 1, false, false};
      shift_end = t + v.powertrain.shift_time;
      sample(t, x);
    } else {
      engage(phase.gear + 1);
    }
  };
  while (!done && t < o.max_time) {
    if (++steps > kMaxSteps || phases > kMaxPhases) {
      result.completed = false;
      result.message = "the acceleration run did not finish within " + std::to_string(kMaxSteps) +
                       " integration steps; it was stopped at " + text::FormatNumber(t, 4) + " s";
      break;
    }
    const auto [t0, t1] = stepper.do_step(system);
    // The earliest event of this step.
    double t_end = t1;
    int fired = -1;
    const State& x1 = stepper.current_state();
    for (int e = 0; e < kEventCount; ++e) {
      const auto k = static_cast<std::size_t>(e);
      if (!event_active(e)) continue;
      if (!armed[k]) {
        armed[k] = event_value(e, t1, x1) < 0.0;
        continue;
      }
      if (event_value(e, t1, x1) < 0.0) continue;
      const double te = e == kShiftEnd ? std::max(shift_end, t0)
                                       : FindCrossing([&](double tt) { return event_value(e, tt, state_at(tt)); }, t0, t1);
      if (te < t_end || fired < 0) {
        t_end = te;
        fired = e;
      }
    }
    // The end of the run, when it comes first: the earliest instant of the step at which the run is finished.
    if (t_end > o.max_time) {
      t_end = o.max_time;
      fired = -1;
    }
    if (finished(state_at(t_end))) {
      double lo = t0, hi = t_end;
      if (finished(state_at(lo))) hi = lo;
      for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        (finished(state_at(mid)) ? hi : lo) = mid;
      }
      t_end = hi;
      fired = -1;
      done = true;
    }
    milestones(t0, t_end, state_at);
    outputs(t_end, state_at);
    x = state_at(t_end);
    t = t_end;
    if (fired < 0) continue;

    // Switch the branch at the event and restart the integrator there.
    ++phases;
    switch (fired) {
      case kShift: shift_up(); break;
      case kShiftEnd: engage(phase.gear); break;
      case kClutch: phase.slipping = false; break;
      case kTraction: phase.tyre_limited = !phase.tyre_limited; break;
      case kRedline: reach_redline(); break;
      default: break;
    }
    if (!done) {
      arm(t, x);
      stepper.initialize(x, t, std::max(stepper.current_time_step(), 1e-4));
    }
  }

  // On the limiter the motion is exact: the speed is held, x = x_r + v_r (t - t_r), and the drive does the work of
  // the resistance. The run ends at the end distance (or max_time).
  if (phase.kind == Phase::kLimiter && o.at_redline == RedlineBehaviour::kLimiterHoldsSpeed) {
    const double t_r = t;
    const State x_r = x;
    const double speed = x_r[1];
    const double power = m.Resistance(speed) * speed;
    const double to_go = std::max(o.end_distance - x_r[0], 0.0);
    const double t_stop = to_go <= 0.0                            ? t_r
                          : to_go < (o.max_time - t_r) * speed ? std::min(t_r + to_go / speed, o.max_time)
                                                                : o.max_time;
    State s;
    auto limiter_at = [&](double time) -> const State& {
      const double dt = std::max(time - t_r, 0.0);
      s = {x_r[0] + speed * dt, speed, x_r[2] + power * dt, x_r[3] + power * dt};
      return s;
    };
    milestones(t_r, t_stop, limiter_at);
    outputs(t_stop, limiter_at);
    x = limiter_at(t_stop);
    t = t_stop;
  }
  if (last_sample < t) sample(t, x);  // the trace ends where the run ends
  result.end_time = t;
  if (t80 && t120) result.from_80_to_120_kmh.time = *t120 - *t80;
  if (t120) result.from_80_to_120_kmh.speed = 120.0 * kKilometrePerHour;
  result.drive_work = x[2];
  result.resistance_work = x[3];
  return result;
}

}  // namespace detail

std::vector<double> OptimumShiftSpeeds(const Vehicle& v) {
  return detail::OptimumShiftSpeeds(detail::StraightLineModel(v, RoadConditions{}));
}

AccelerationRunResult SimulateAcceleration(const Vehicle& v, const AccelerationRunOptions& o, Explanation* explain) {
  CheckOptions(o);
  return detail::SimulateAcceleration(detail::StraightLineModel(v, o.road), o, explain);
}

}  // namespace chassis::mechanics
