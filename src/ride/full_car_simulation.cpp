#include "chassis/ride/full_car_simulation.hpp"

#include <boost/numeric/odeint/stepper/runge_kutta4_classic.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "comfort_stream.hpp"
#include "full_car_exact.hpp"

namespace chassis::ride {
namespace {

// State: q = [z, theta, phi, z_FL, z_FR, z_RL, z_RR], then their rates, then W, D, D_t.
using State = std::array<double, 17>;

struct Forces {
  std::array<double, 4> road{}, road_rate{}, compression{}, rate{}, suspension{}, damper{}, elastic{};
  std::array<double, 4> tyre{}, tyre_elastic{}, deflection{};
  std::array<double, 7> acceleration{};
};

class Model {
 public:
  Model(const FullCarParameters& p, const TwoTrackProfile& road, const FullCarSimulationOptions& o)
      : p_(p), road_(road), o_(o), pos_(CornerPositions(p)) {
    const double g = kStandardGravity, L = p.cg_to_front + p.cg_to_rear;
    for (int i = 0; i < 4; ++i) {
      const FullCarAxle& axle = Axle(i);
      const double sprung = p.sprung_mass * g * (i < 2 ? p.cg_to_rear : p.cg_to_front) / (2.0 * L);
      preload_[static_cast<std::size_t>(i)] = sprung;
      static_tyre_[static_cast<std::size_t>(i)] = sprung + axle.unsprung_mass * g;
    }
    mass_ = {p.sprung_mass, p.pitch_inertia, p.roll_inertia, p.front.unsprung_mass, p.front.unsprung_mass,
             p.rear.unsprung_mass, p.rear.unsprung_mass};
  }

  const FullCarAxle& Axle(int i) const { return i < 2 ? p_.front : p_.rear; }

  // The road under each wheel during the step [t0, t1], linear in time.
  void BeginStep(double t0, double t1) {
    const double L = p_.cg_to_front + p_.cg_to_rear;
    for (int i = 0; i < 4; ++i) {
      const RoadProfile& track = i % 2 == 0 ? road_.left : road_.right;
      const double x0 = o_.start_distance + (i < 2 ? L : 0.0);
      const auto k = static_cast<std::size_t>(i);
      // Steps follow one another: the end height of one is the start of the next.
      z0_[k] = t0 == t1_ ? z1_[k] : HeightAt(track, x0 + o_.speed * t0);
      z1_[k] = HeightAt(track, x0 + o_.speed * t1);
      rate_[k] = (z1_[k] - z0_[k]) / (t1 - t0);
    }
    t0_ = t0;
    t1_ = t1;
  }

  Forces Evaluate(const State& x, double t) const {
    Forces f;
    for (std::size_t i = 0; i < 4; ++i) {
      f.road[i] = z0_[i] + rate_[i] * (t - t0_);
      f.road_rate[i] = rate_[i];
      const double body = x[0] + pos_[i][0] * x[1] + pos_[i][1] * x[2];
      const double body_rate = x[7] + pos_[i][0] * x[8] + pos_[i][1] * x[9];
      f.compression[i] = x[3 + i] - body;
      f.rate[i] = x[10 + i] - body_rate;
    }
    for (std::size_t i = 0; i < 4; ++i) {
      const FullCarAxle& axle = Axle(static_cast<int>(i));
      const double d = f.compression[i];
      double elastic = axle.wheel_rate * d;
      const TravelStops& s = axle.stops;
      if (s.bump_clearance > 0.0 && d > s.bump_clearance) elastic += s.bump_stiffness * (d - s.bump_clearance);
      if (s.rebound_clearance > 0.0 && -d > s.rebound_clearance)
        elastic -= s.rebound_stiffness * (-d - s.rebound_clearance);
      // The anti-roll bar of this axle: (K_bar / t^2)(d_i - d_other).
      const std::size_t other = i ^ 1u;
      const double track = i < 2 ? p_.track_front : p_.track_rear;
      elastic += axle.bar_roll_stiffness / (track * track) * (d - f.compression[other]);
      f.elastic[i] = elastic;
      f.damper[i] = DamperForce(axle.damper, f.rate[i]);
      f.suspension[i] = elastic + f.damper[i];
      f.deflection[i] = static_tyre_[i] / axle.tyre_rate + f.road[i] - x[3 + i];
      if (!o_.lift_off || f.deflection[i] > 0.0) {
        f.tyre_elastic[i] = axle.tyre_rate * f.deflection[i];
        f.tyre[i] = f.tyre_elastic[i] + axle.tyre_damping * (f.road_rate[i] - x[10 + i]);
        if (o_.lift_off && f.tyre[i] < 0.0) f.tyre[i] = 0.0;
      }
    }
    double fz = 0.0, my = 0.0, mx = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      fz += f.suspension[i];
      my += pos_[i][0] * f.suspension[i];
      mx += pos_[i][1] * f.suspension[i];
      f.acceleration[3 + i] = (f.tyre[i] - static_tyre_[i] - f.suspension[i]) / mass_[3 + i];
    }
    f.acceleration[0] = fz / mass_[0];
    f.acceleration[1] = my / mass_[1];
    f.acceleration[2] = mx / mass_[2];
    return f;
  }

  void operator()(const State& x, State& dxdt, double t) const {
    const Forces f = Evaluate(x, t);
    for (std::size_t j = 0; j < 7; ++j) {
      dxdt[j] = x[7 + j];
      dxdt[7 + j] = f.acceleration[j];
    }
    double w = 0.0, d = 0.0, dt = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      w += f.tyre[i] * f.road_rate[i];
      d += f.damper[i] * f.rate[i];
      dt += (f.tyre[i] - f.tyre_elastic[i]) * (f.road_rate[i] - x[10 + i]);
    }
    dxdt[14] = w;
    dxdt[15] = d;
    dxdt[16] = dt;
  }

  // Kinetic + gravitational + elastic energy, with the spring preloads P_i (static equilibrium at q = 0).
  double Energy(const State& x, double t) const {
    const Forces f = Evaluate(x, t);
    const double g = kStandardGravity;
    double e = 0.0;
    for (std::size_t j = 0; j < 7; ++j) e += 0.5 * mass_[j] * x[7 + j] * x[7 + j];
    e += mass_[0] * g * x[0];
    for (std::size_t i = 0; i < 4; ++i) {
      const FullCarAxle& axle = Axle(static_cast<int>(i));
      const double d = f.compression[i];
      e += mass_[3 + i] * g * x[3 + i] + preload_[i] * d + 0.5 * axle.wheel_rate * d * d;
      const TravelStops& s = axle.stops;
      if (s.bump_clearance > 0.0 && d > s.bump_clearance)
        e += 0.5 * s.bump_stiffness * (d - s.bump_clearance) * (d - s.bump_clearance);
      if (s.rebound_clearance > 0.0 && -d > s.rebound_clearance)
        e += 0.5 * s.rebound_stiffness * (-d - s.rebound_clearance) * (-d - s.rebound_clearance);
      const double c = o_.lift_off ? std::max(0.0, f.deflection[i]) : f.deflection[i];
      e += 0.5 * axle.tyre_rate * c * c;
    }
    for (int axle = 0; axle < 2; ++axle) {
      const double k = (axle == 0 ? p_.front.bar_roll_stiffness / (p_.track_front * p_.track_front)
                                  : p_.rear.bar_roll_stiffness / (p_.track_rear * p_.track_rear));
      const double dd = f.compression[static_cast<std::size_t>(2 * axle)] -
                        f.compression[static_cast<std::size_t>(2 * axle + 1)];
      e += 0.5 * k * dd * dd;
    }
    return e;
  }

  const std::array<double, 4>& static_tyre() const { return static_tyre_; }
  double road_start(std::size_t i) const { return z0_[i]; }  ///< z_r of wheel i at the start of the current step
  double road_rate(std::size_t i) const { return rate_[i]; }

 private:
  const FullCarParameters& p_;
  const TwoTrackProfile& road_;
  const FullCarSimulationOptions& o_;
  std::array<std::array<double, 2>, 4> pos_;
  std::array<double, 4> preload_{}, static_tyre_{};
  std::array<double, 7> mass_{};
  std::array<double, 4> z0_{}, z1_{}, rate_{};
  double t0_ = 0.0, t1_ = -1.0;
};

}  // namespace

void SimulateFullCar(const FullCarParameters& p, const TwoTrackProfile& road, const FullCarSimulationOptions& o,
                     FullCarSimulation& r, Explanation* explain) {
  CheckFullCar(p);
  CheckRoadProfile(road.left);
  CheckRoadProfile(road.right);
  if (road.left.spacing != road.right.spacing || road.left.start != road.right.start ||
      road.left.heights.size() != road.right.heights.size())
    throw InputError("the left and right tracks must have the same start, spacing and length");
  if (!(o.speed > 0.0) || o.speed > 150.0)
    throw InputError("speed " + ShownText(o.speed, units::Dimension::kSpeed, "km/h") +
                     " is outside (0, 540] km/h");
  if (!(o.output_rate >= 50.0) || o.output_rate > 1e5)
    throw InputError("output rate " + text::FormatNumber(o.output_rate) + " Hz is outside [50, 100000] Hz");
  if (!(o.settle_time >= 0.0) || !std::isfinite(o.settle_time) || !(o.duration >= 0.0))
    throw InputError("settling time and duration must be >= 0 s");
  const double L = p.cg_to_front + p.cg_to_rear;
  const double end = road.left.start + ProfileLength(road.left);
  if (!(o.start_distance >= road.left.start) || !(o.start_distance + L < end))
    throw InputError("the road [" + text::FormatNumber(road.left.start) + ", " + text::FormatNumber(end) +
                     "] m does not hold the wheelbase of " + text::FormatNumber(L) + " m from the start at " +
                     text::FormatNumber(o.start_distance) + " m");
  const double duration = o.duration > 0.0 ? o.duration : (end - o.start_distance - L) / o.speed;
  if (!(duration > o.settle_time))
    throw InputError("the run of " + text::FormatNumber(duration) + " s is not longer than the settling time of " +
                     text::FormatNumber(o.settle_time) + " s; use a longer road");
  const double dt = 1.0 / o.output_rate;
  const auto samples = static_cast<std::size_t>(std::floor(duration * o.output_rate + 1e-9)) + 1;
  if (samples > 5e7) throw InputError("the run needs more than 5e7 steps: lower the output rate or shorten it");

  // A fresh result that keeps the capacity of the time histories of `r` (repeated runs allocate nothing).
  {
    FullCarSimulation fresh;
    auto keep = [&](std::vector<double>& from, std::vector<double>& to) {
      std::swap(from, to);
      to.clear();
      if (o.record) to.reserve(samples);
    };
    keep(r.time, fresh.time);
    keep(r.heave_acceleration, fresh.heave_acceleration);
    keep(r.pitch_acceleration, fresh.pitch_acceleration);
    keep(r.roll_acceleration, fresh.roll_acceleration);
    keep(r.seat_acceleration, fresh.seat_acceleration);
    keep(r.roll_angle, fresh.roll_angle);
    keep(r.pitch_angle, fresh.pitch_angle);
    for (std::size_t i = 0; i < 4; ++i) {
      keep(r.tyre_load[i], fresh.tyre_load[i]);
      keep(r.travel[i], fresh.travel[i]);
    }
    r = std::move(fresh);
  }
  // ISO 2631-1 Wk comfort, streamed: no stored history needed.
  detail::ComfortStream comfort(o.evaluate_comfort, o.output_rate, duration, o.settle_time);

  Model model(p, road, o);
  boost::numeric::odeint::runge_kutta4_classic<State> stepper;
  // The linear car (dampers of one rate, no travel stops) steps by its exact discretisation, one matrix exponential
  // per run; with lift-off only while every tyre stays on the road, Runge-Kutta taking the steps in which a wheel
  // leaves it, and the following ones until all four are back on the road at a step end.
  std::unique_ptr<detail::ExactFullCarStep> exact;
  if (detail::FullCarIsLinear(p)) exact = std::make_unique<detail::ExactFullCarStep>(p, dt);
  bool exact_mode = exact != nullptr;
  double preload_work = 0.0;  // of the exact steps: each static tyre load times the rise of its road over them
  // Every tyre loaded and compressed at the end of the current step (motion states s, the road linear in the step).
  auto InContact = [&p](const double* s, const Model& m, double h) {
    for (std::size_t i = 0; i < 4; ++i) {
      const FullCarAxle& axle = i < 2 ? p.front : p.rear;
      const double deflection = m.static_tyre()[i] / axle.tyre_rate + m.road_start(i) + m.road_rate(i) * h - s[3 + i];
      if (!(deflection > 0.0 && axle.tyre_rate * deflection + axle.tyre_damping * (m.road_rate(i) - s[10 + i]) > 0.0))
        return false;
    }
    return true;
  };
  State x{};
  r.static_tyre_load = model.static_tyre();
  r.min_tyre_load = r.static_tyre_load;
  model.BeginStep(0.0, dt);
  const double e0 = model.Energy(x, 0.0);
  double s_h = 0, s_p = 0, s_r = 0, s_seat = 0, s_roll = 0, s_pitch = 0;
  std::array<double, 4> s_tyre{}, s_travel{};
  std::array<bool, 4> airborne{};
  std::size_t counted = 0;
  double t = 0.0;
  for (std::size_t k = 0; k < samples; ++k) {
    if (k > 0) {
      const double t1 = static_cast<double>(k) * dt;
      model.BeginStep(t, t1);
      if (exact_mode) {
        // The exact step, accepted when every tyre is still on the road at its end; else the step is made again by
        // Runge-Kutta with the lift-off.
        std::array<double, 22> y{};
        std::copy(x.begin(), x.begin() + 14, y.begin());
        for (std::size_t i = 0; i < 4; ++i) {
          y[14 + i] = model.road_start(i);
          y[18 + i] = model.road_rate(i);
        }
        const std::array<double, 14> next = exact->Step(y);
        if (!o.lift_off || InContact(next.data(), model, t1 - t)) {
          exact->Accept(y);
          std::copy(next.begin(), next.end(), x.begin());
          for (std::size_t i = 0; i < 4; ++i) preload_work += model.static_tyre()[i] * model.road_rate(i) * (t1 - t);
        } else {
          stepper.do_step(std::cref(model), x, t, t1 - t);
          exact_mode = false;
        }
      } else {
        stepper.do_step(std::cref(model), x, t, t1 - t);
        exact_mode = exact && InContact(x.data(), model, t1 - t);  // back on the road: exact steps again
      }
      t = t1;
      ++r.steps;
    }
    const Forces f = model.Evaluate(x, t);
    const auto& acc = f.acceleration;
    const double seat = acc[0] + o.seat[0] * acc[1] + o.seat[1] * acc[2];
    if (o.record) {
      r.time.push_back(t);
      r.heave_acceleration.push_back(acc[0]);
      r.pitch_acceleration.push_back(acc[1]);
      r.roll_acceleration.push_back(acc[2]);
      r.seat_acceleration.push_back(seat);
      r.roll_angle.push_back(x[2]);
      r.pitch_angle.push_back(x[1]);
      for (std::size_t i = 0; i < 4; ++i) {
        r.tyre_load[i].push_back(f.tyre[i]);
        r.travel[i].push_back(f.compression[i]);
      }
    }
    comfort.Add(seat);
    for (std::size_t i = 0; i < 4; ++i) {
      const bool off = o.lift_off && f.tyre[i] <= 0.0;
      if (off && !airborne[i]) ++r.lift_offs;
      airborne[i] = off;
    }
    if (t >= o.settle_time) {
      ++counted;
      s_h += acc[0] * acc[0];
      s_p += acc[1] * acc[1];
      s_r += acc[2] * acc[2];
      s_seat += seat * seat;
      s_roll += x[2] * x[2];
      s_pitch += x[1] * x[1];
      for (std::size_t i = 0; i < 4; ++i) {
        const double dyn = f.tyre[i] - r.static_tyre_load[i];
        s_tyre[i] += dyn * dyn;
        s_travel[i] += f.compression[i] * f.compression[i];
        r.min_tyre_load[i] = std::min(r.min_tyre_load[i], f.tyre[i]);
      }
    }
  }
  r.duration = t;
  const double n = static_cast<double>(std::max<std::size_t>(counted, 1));
  r.heave_acceleration_rms = std::sqrt(s_h / n);
  r.pitch_acceleration_rms = std::sqrt(s_p / n);
  r.roll_acceleration_rms = std::sqrt(s_r / n);
  r.seat_acceleration_rms = std::sqrt(s_seat / n);
  r.roll_angle_rms = std::sqrt(s_roll / n);
  r.pitch_angle_rms = std::sqrt(s_pitch / n);
  for (std::size_t i = 0; i < 4; ++i) {
    r.dynamic_tyre_load_rms[i] = std::sqrt(s_tyre[i] / n);
    r.travel_rms[i] = std::sqrt(s_travel[i] / n);
  }
  r.road_work = x[14];
  r.damper_dissipation = x[15];
  r.tyre_dissipation = x[16];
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
    explain->Section("Full car (7 degrees of freedom) in the time domain");
    explain->Add(
        {"Integration over the two tracks",
         exact ? "exact discretisation y(t + h) = exp(F h) y(t) (22 states, the road linear within each "
                 "step), Runge-Kutta while a wheel is off the road"
               : "Boost.Odeint runge_kutta4_classic, fixed step",
         "M z'' = sum F_i, I_y theta'' = sum x_i F_i, I_x phi'' = sum y_i F_i, m_u z_ui'' = F_ti - F_i",
         {Shown("v", o.speed, units::Dimension::kSpeed, "km/h"),
          {"dt", dt * 1e3, "ms"},
          {"L", L, "m"},
          {"T", r.duration, "s"}},
         {"steps", static_cast<double>(r.steps), ""},
         "rear wheels a wheelbase behind the front ones; anti-roll bars (K_bar / t^2)(d_L - d_R)"});
    explain->Add({"Energy balance", "work of the road = change of energy + dissipation",
                  "W = sum integral F_ti z_ri' dt = dE + D + D_tyre",
                  {{"W", r.road_work, "J"}, {"dE", r.energy_change, "J"}, {"D", r.damper_dissipation, "J"}},
                  {"residual", r.energy_residual, "J"}, "the residual is the integration error"});
  }
}

FullCarSimulation SimulateFullCar(const FullCarParameters& p, const TwoTrackProfile& road,
                                  const FullCarSimulationOptions& o, Explanation* explain) {
  FullCarSimulation r;
  SimulateFullCar(p, road, o, r, explain);
  return r;
}

}  // namespace chassis::ride
