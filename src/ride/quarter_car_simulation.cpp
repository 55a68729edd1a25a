#include "chassis/ride/quarter_car_simulation.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint/stepper/runge_kutta4_classic.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <utility>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "comfort_stream.hpp"
#include "quarter_car_exact.hpp"

namespace chassis::ride {
namespace {

// State: z_s, z_u, z_s', z_u', road work W, damper dissipation D, tyre damping work D_t.
using State = std::array<double, 7>;

void CheckDamper(const DamperCharacteristic& d) {
  for (double c : {d.bump, d.rebound, d.bump_high, d.rebound_high})
    if (!(c >= 0.0) || c > 1e6)
      throw InputError("damper rate " + text::FormatNumber(c) + " N s/m is outside [0, 1e6] N s/m");
  for (double v : {d.bump_knee, d.rebound_knee})
    if (!(v >= 0.0) || v > 100.0)
      throw InputError("damper knee velocity " + text::FormatNumber(v) + " m/s is outside [0, 100] m/s");
}

void CheckStops(const TravelStops& s) {
  for (double c : {s.bump_clearance, s.rebound_clearance})
    if (!(c >= 0.0) || c > 1.0)
      throw InputError("travel stop clearance " + text::FormatNumber(c * 1e3) + " mm is outside [0, 1000] mm");
  for (double k : {s.bump_stiffness, s.rebound_stiffness})
    if (!(k >= 0.0) || k > 1e8)
      throw InputError("travel stop stiffness " + text::FormatNumber(k) + " N/m is outside [0, 1e8] N/m");
}

// The forces of one state, shared by the derivative, the output and the energy.
struct Forces {
  double road = 0.0, road_rate = 0.0;  // z_r, z_r'
  double compression = 0.0;            // d = z_u - z_s
  double spring = 0.0, damper = 0.0, stop = 0.0;  // dynamic suspension forces, pushing the masses apart
  double tyre_deflection = 0.0;        // c = d0 + z_r - z_u
  double tyre = 0.0, tyre_elastic = 0.0;  // F_t and its elastic part
  double body_acceleration = 0.0, wheel_acceleration = 0.0;
};

class Model {
 public:
  Model(const QuarterCarParameters& p, const RoadProfile& road, const SimulationOptions& o)
      : p_(p), road_(road), o_(o), damper_(o.damper ? *o.damper : LinearDamper(p.damping)), stops_(o.stops),
        control_(o.control) {
    static_tyre_ = (p.sprung_mass + p.unsprung_mass) * kStandardGravity;
    d0_ = static_tyre_ / p.tyre_stiffness;
    // Scalars copied out of the parameter structs so the integration loop reads them from registers.
    ks_ = p.spring_stiffness;
    kt_ = p.tyre_stiffness;
    ct_ = p.tyre_damping;
    inv_ms_ = 1.0 / p.sprung_mass;
    inv_mu_ = 1.0 / p.unsprung_mass;
    lift_off_ = o.lift_off;
  }

  // The road under the wheel during the current step: z_r = z0 + rate (t - t0), set by BeginStep.
  // Steps follow one another, so the end height of one is the start of the next.
  void BeginStep(double t0, double t1) {
    z0_ = t0 == t1_ ? z1_ : RoadAt(o_.start_distance + o_.speed * t0);
    z1_ = RoadAt(o_.start_distance + o_.speed * t1);
    rate_ = (z1_ - z0_) / (t1 - t0);
    t0_ = t0;
    t1_ = t1;
  }

  Forces Evaluate(const State& x, double t) const {
    Forces f;
    f.road = z0_ + rate_ * (t - t0_);
    f.road_rate = rate_;
    f.compression = x[1] - x[0];
    const double rate = x[3] - x[2];
    f.spring = ks_ * f.compression;
    f.damper = control_ ? SemiActiveForce(x[2], x[3], rate) : DamperForce(damper_, rate);
    const TravelStops& s = stops_;
    if (s.bump_clearance > 0.0 && f.compression > s.bump_clearance)
      f.stop = s.bump_stiffness * (f.compression - s.bump_clearance);
    else if (s.rebound_clearance > 0.0 && -f.compression > s.rebound_clearance)
      f.stop = -s.rebound_stiffness * (-f.compression - s.rebound_clearance);
    f.tyre_deflection = d0_ + f.road - x[1];
    const double tyre_rate = f.road_rate - x[3];
    if (!lift_off_ || f.tyre_deflection > 0.0) {
      f.tyre_elastic = kt_ * f.tyre_deflection;
      f.tyre = f.tyre_elastic + ct_ * tyre_rate;
      if (lift_off_ && f.tyre < 0.0) f.tyre = 0.0;  // the tyre cannot pull the wheel down
    }
    const double suspension = f.spring + f.damper + f.stop;  // the preload M_s g balances the body's weight
    f.body_acceleration = suspension * inv_ms_;
    f.wheel_acceleration = (f.tyre - static_tyre_ - suspension) * inv_mu_;
    return f;
  }

  void operator()(const State& x, State& dxdt, double t) const {
    const Forces f = Evaluate(x, t);
    dxdt[0] = x[2];
    dxdt[1] = x[3];
    dxdt[2] = f.body_acceleration;
    dxdt[3] = f.wheel_acceleration;
    dxdt[4] = f.tyre * f.road_rate;
    dxdt[5] = f.damper * (x[3] - x[2]);
    dxdt[6] = (f.tyre - f.tyre_elastic) * (f.road_rate - x[3]);
  }

  // The semi-active damper: the rate that best realises the ideal law, clipped to what the damper can do.
  double SemiActiveForce(double body_velocity, double wheel_velocity, double rate) const {
    const SemiActiveControl& c = *control_;
    double wanted = 0.0;  // the ideal force along d' divided by d' (the rate it needs)
    if (std::abs(rate) > 1e-12) {
      wanted = c.law == SemiActiveLaw::kSkyhook ? -c.gain * body_velocity / rate : c.gain * wheel_velocity / rate;
    }
    const double damping = std::clamp(wanted, c.min_damping, c.max_damping);
    return damping * rate;
  }

  // Kinetic + gravitational + elastic energy (suspension spring with its preload, stops, tyre).
  double Energy(const State& x, double t) const {
    const Forces f = Evaluate(x, t);
    const double ms = p_.sprung_mass, mu = p_.unsprung_mass, g = kStandardGravity, d = f.compression;
    double e = 0.5 * ms * x[2] * x[2] + 0.5 * mu * x[3] * x[3] + ms * g * x[0] + mu * g * x[1];
    e += ms * g * d + 0.5 * p_.spring_stiffness * d * d;
    const TravelStops& s = o_.stops;
    if (s.bump_clearance > 0.0 && d > s.bump_clearance)
      e += 0.5 * s.bump_stiffness * (d - s.bump_clearance) * (d - s.bump_clearance);
    else if (s.rebound_clearance > 0.0 && -d > s.rebound_clearance)
      e += 0.5 * s.rebound_stiffness * (-d - s.rebound_clearance) * (-d - s.rebound_clearance);
    const double c = o_.lift_off ? std::max(0.0, f.tyre_deflection) : f.tyre_deflection;
    e += 0.5 * p_.tyre_stiffness * c * c;
    return e;
  }

  double static_tyre_load() const { return static_tyre_; }
  double road_start() const { return z0_; }  ///< z_r at the start of the current step
  double road_end() const { return z1_; }    ///< z_r at its end
  double road_rate() const { return rate_; }

 private:
  // Linear interpolation of the profile, held level beyond the ends.
  double RoadAt(double xpos) const { return HeightAt(road_, xpos); }

  const QuarterCarParameters& p_;
  const RoadProfile& road_;
  const SimulationOptions& o_;
  DamperCharacteristic damper_;
  TravelStops stops_;
  std::optional<SemiActiveControl> control_;
  double static_tyre_ = 0.0, d0_ = 0.0;
  double ks_ = 0.0, kt_ = 0.0, ct_ = 0.0, inv_ms_ = 0.0, inv_mu_ = 0.0;
  bool lift_off_ = true;
  double t0_ = 0.0, z0_ = 0.0, rate_ = 0.0, t1_ = -1.0, z1_ = 0.0;
};

}  // namespace

DamperCharacteristic LinearDamper(double c) { return DamperCharacteristic{c, c, 0.0, 0.0, 0.0, 0.0}; }

double DamperForce(const DamperCharacteristic& d, double v) {
  if (v >= 0.0) {
    if (d.bump_knee > 0.0 && v > d.bump_knee) return d.bump * d.bump_knee + d.bump_high * (v - d.bump_knee);
    return d.bump * v;
  }
  const double r = -v;
  if (d.rebound_knee > 0.0 && r > d.rebound_knee) return -(d.rebound * d.rebound_knee + d.rebound_high * (r - d.rebound_knee));
  return -d.rebound * r;
}

void SimulateQuarterCar(const QuarterCarParameters& p, const RoadProfile& road, const SimulationOptions& o,
                        QuarterCarSimulation& r, Explanation* explain) {
  CheckQuarterCar(p);
  CheckRoadProfile(road);
  if (!(o.speed > 0.0) || o.speed > 150.0)
    throw InputError("speed " + ShownText(o.speed, units::Dimension::kSpeed, "km/h") +
                     " is outside (0, 540] km/h");
  if (!(o.output_rate >= 50.0) || o.output_rate > 1e5)
    throw InputError("output rate " + text::FormatNumber(o.output_rate) + " Hz is outside [50, 100000] Hz");
  if (o.substeps < 1 || o.substeps > 100)
    throw InputError("substeps " + std::to_string(o.substeps) + " is outside [1, 100]");
  if (!(o.settle_time >= 0.0) || !std::isfinite(o.settle_time))
    throw InputError("settling time " + text::FormatNumber(o.settle_time) + " s must be >= 0");
  if (o.damper) CheckDamper(*o.damper);
  if (o.control) {
    const SemiActiveControl& c = *o.control;
    if (!(c.gain >= 0.0) || c.gain > 1e6 || !(c.min_damping >= 0.0) || !(c.max_damping >= c.min_damping) ||
        c.max_damping > 1e6)
      throw InputError("semi-active damper: gain " + text::FormatNumber(c.gain) + " N s/m must lie in [0, 1e6] and " +
                       "0 <= c_min (" + text::FormatNumber(c.min_damping) + ") <= c_max (" +
                       text::FormatNumber(c.max_damping) + ") <= 1e6 N s/m");
  }
  CheckStops(o.stops);
  const auto [duration, samples] = detail::CheckRunLength(road, o);
  const double sample_dt = 1.0 / o.output_rate;
  if (static_cast<double>(samples) * o.substeps > 2e8)
    throw InputError("the run needs more than 2e8 integration steps: lower the output rate or shorten the run");

  // Reset the result, keeping the capacity of its time histories for repeated runs.
  auto reset = [&] {
    QuarterCarSimulation fresh;
    for (auto [from, to] : {std::pair{&r.time, &fresh.time}, std::pair{&r.road, &fresh.road},
                            std::pair{&r.body_displacement, &fresh.body_displacement},
                            std::pair{&r.wheel_displacement, &fresh.wheel_displacement},
                            std::pair{&r.body_acceleration, &fresh.body_acceleration},
                            std::pair{&r.suspension_travel, &fresh.suspension_travel},
                            std::pair{&r.tyre_load, &fresh.tyre_load}}) {
      std::swap(*from, *to);
      to->clear();
      if (o.record) to->reserve(samples);
    }
    r = std::move(fresh);
  };
  reset();

  // ISO 2631-1 Wk comfort, streamed: no stored history needed.
  detail::ComfortStream comfort(o.evaluate_comfort, o.output_rate, duration, o.settle_time);

  Model model(p, road, o);
  boost::numeric::odeint::runge_kutta4_classic<State> stepper;
  // The linear model (a damper of one rate, no stops, no control) steps by its exact discretisation, one matrix
  // exponential per run; with lift-off only while the tyre stays on the road, Runge-Kutta taking over from the
  // located lift-off until the wheel is back on the road at a step end.
  const double linear_damping = detail::LinearDamping(p, o);
  std::unique_ptr<detail::ExactQuarterCarStep> exact;
  if (linear_damping >= 0.0)
    exact = std::make_unique<detail::ExactQuarterCarStep>(p, linear_damping, sample_dt / o.substeps);
  bool exact_mode = exact != nullptr;
  double preload_work = 0.0;  // of the exact steps: M g times the rise of the road over them
  const double d0 = model.static_tyre_load() / p.tyre_stiffness;
  auto InContact = [&](const std::array<double, 4>& s, double road_height) {
    const double deflection = d0 + road_height - s[1];
    return deflection > 0.0 && p.tyre_stiffness * deflection + p.tyre_damping * (model.road_rate() - s[3]) > 0.0;
  };
  State x{};
  r.static_tyre_load = model.static_tyre_load();
  r.min_tyre_load = r.static_tyre_load;
  model.BeginStep(0.0, sample_dt / o.substeps);
  const double e0 = model.Energy(x, 0.0);
  double s_acc = 0.0, s_travel = 0.0, s_tyre = 0.0;
  std::size_t counted = 0;
  bool airborne = false;
  double t = 0.0;
  for (std::size_t k = 0; k < samples; ++k) {
    if (k > 0) {
      for (int j = 0; j < o.substeps; ++j) {
        // Step ends from the sample index, so the clock does not drift over a long run.
        const double t1 = (static_cast<double>(k - 1) + static_cast<double>(j + 1) / o.substeps) * sample_dt;
        model.BeginStep(t, t1);
        if (exact_mode) {
          // The exact step, accepted when the tyre is still on the road at its end.
          const std::array<double, 6> y{x[0], x[1], x[2], x[3], model.road_start(), model.road_rate()};
          const std::array<double, 4> next = exact->Step(y);
          if (!o.lift_off || InContact(next, model.road_end())) {
            exact->Accept(y);
            std::copy(next.begin(), next.end(), x.begin());
            preload_work += model.static_tyre_load() * (model.road_end() - model.road_start());
          } else {
            // The wheel leaves the road within the step: the lift-off is located on the exact solution (the
            // first instant at which the tyre load or deflection reaches zero, by bisection to 1e-12 s), the
            // linear model taken to it, and the rest of the step integrated by Runge-Kutta with the lift-off.
            double lo = 0.0, hi = t1 - t;
            for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
              const double mid = 0.5 * (lo + hi);
              (InContact(exact->PartStep(y, mid, false), model.road_start() + model.road_rate() * mid) ? lo : hi) =
                  mid;
            }
            if (lo > 0.0) {
              const std::array<double, 4> at = exact->PartStep(y, lo, true);
              std::copy(at.begin(), at.end(), x.begin());
              preload_work += model.static_tyre_load() * model.road_rate() * lo;
            }
            stepper.do_step(std::cref(model), x, t + lo, t1 - (t + lo));
            exact_mode = false;
          }
        } else {
          stepper.do_step(std::cref(model), x, t, t1 - t);
          // Back to the exact recursion once the tyre is on the road again at a step end.
          exact_mode = exact && InContact({x[0], x[1], x[2], x[3]}, model.road_end());
        }
        t = t1;
        ++r.steps;
      }
    }
    const Forces f = model.Evaluate(x, t);
    if (o.record) {
      r.time.push_back(t);
      r.road.push_back(f.road);
      r.body_displacement.push_back(x[0]);
      r.wheel_displacement.push_back(x[1]);
      r.body_acceleration.push_back(f.body_acceleration);
      r.suspension_travel.push_back(f.compression);
      r.tyre_load.push_back(f.tyre);
    }
    comfort.Add(f.body_acceleration);
    const bool off = o.lift_off && f.tyre <= 0.0;
    if (off && !airborne) ++r.lift_offs;
    airborne = off;
    if (t >= o.settle_time) {
      ++counted;
      s_acc += f.body_acceleration * f.body_acceleration;
      s_travel += f.compression * f.compression;
      const double dyn = f.tyre - r.static_tyre_load;
      s_tyre += dyn * dyn;
      r.max_compression = std::max(r.max_compression, f.compression);
      r.max_extension = std::max(r.max_extension, -f.compression);
      r.min_tyre_load = std::min(r.min_tyre_load, f.tyre);
      if (off) r.airborne_time += sample_dt;
      if (o.stops.bump_clearance > 0.0 && f.compression > o.stops.bump_clearance) r.bump_stop_time += sample_dt;
    }
  }
  r.duration = t;
  const double n = static_cast<double>(std::max<std::size_t>(counted, 1));
  r.body_acceleration_rms = std::sqrt(s_acc / n);
  r.suspension_travel_rms = std::sqrt(s_travel / n);
  r.dynamic_tyre_load_rms = std::sqrt(s_tyre / n);
  r.road_work = x[4];
  r.damper_dissipation = x[5];
  r.tyre_dissipation = x[6];
  if (exact) {  // the flows of the exact steps, integrated exactly
    const std::array<double, 3> flows = exact->EnergyFlows();
    r.road_work += preload_work + flows[0];
    r.damper_dissipation += flows[1];
    r.tyre_dissipation += flows[2];
  }
  r.energy_change = model.Energy(x, t) - e0;
  r.energy_residual = r.road_work - r.energy_change - r.damper_dissipation - r.tyre_dissipation;
  r.comfort = comfort.Result(explain);

  if (explain) {
    explain->Section("Quarter car in the time domain");
    explain->Add(
        {"Integration",
         exact ? "exact discretisation, y(t + h) = exp(F h) y(t) (the road linear within each "
                 "step), Runge-Kutta while the wheel is off the road"
               : "Boost.Odeint runge_kutta4, fixed step",
         "M_s z_s'' = K_s d + F_d(d') + F_stop(d);  M_u z_u'' = F_t - (M_s + M_u) g - [K_s d + F_d + F_stop]",
         {Shown("v", o.speed, units::Dimension::kSpeed, "km/h"),
          {"dt", sample_dt / o.substeps * 1e3, "ms"},
          {"T", r.duration, "s"}},
         {"steps", static_cast<double>(r.steps), ""},
         o.lift_off ? "tyre lift-off: F_t = max(0, ...)" : "linear tyre (may pull)"});
    explain->Add({"R.m.s. responses after settling", "", "sigma = [1/N sum x_i^2]^1/2",
                  {{"settle", o.settle_time, "s"}, {"sigma_travel", r.suspension_travel_rms * 1e3, "mm"},
                   {"sigma_F", r.dynamic_tyre_load_rms, "N"}},
                  {"sigma_a", r.body_acceleration_rms, "m/s^2"},
                  std::to_string(r.lift_offs) + " lift-offs, " + text::FormatNumber(r.airborne_time, 3) + " s airborne"});
    explain->Add({"Energy balance", "work of the road = change of energy + dissipation",
                  "W = integral F_t z_r' dt = dE + integral F_d d' dt + D_tyre",
                  {{"W", r.road_work, "J"}, {"dE", r.energy_change, "J"}, {"D", r.damper_dissipation, "J"},
                   {"D_tyre", r.tyre_dissipation, "J"}},
                  {"residual", r.energy_residual, "J"},
                  exact ? "the residual is rounding, plus the Runge-Kutta error of the steps off the road"
                        : "the residual is the integration error"});
  }
}

QuarterCarSimulation SimulateQuarterCar(const QuarterCarParameters& p, const RoadProfile& road,
                                        const SimulationOptions& o, Explanation* explain) {
  QuarterCarSimulation r;
  SimulateQuarterCar(p, road, o, r, explain);
  return r;
}

}  // namespace chassis::ride
