#include "chassis/mechanics/coasting.hpp"

#include <array>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "straight_line_model.hpp"

namespace chassis::mechanics {

double FreeWheelSlope(double rolling_resistance) {
  if (!(rolling_resistance >= 0.0 && rolling_resistance < 1.0))
    throw InputError("rolling resistance coefficient " + text::FormatNumber(rolling_resistance) +
                     " is outside [0, 1)");
  return std::atan(rolling_resistance);
}

namespace detail {

CoastDownResult SimulateCoastDown(const StraightLineModel& model, double initial_speed, const CoastDownOptions& o,
                                  Explanation* explain) {
  const Vehicle& v = model.vehicle();
  if (!(o.final_speed > 0.0) || !std::isfinite(o.final_speed))
    throw InputError("coast-down final speed must be > 0 km/h");
  if (!(initial_speed > o.final_speed) || !std::isfinite(initial_speed) || initial_speed > 200.0)
    throw InputError("coast-down initial speed " +
                     ShownText(initial_speed, units::Dimension::kSpeed, "km/h") +
                     " must lie above the final speed of " +
                     ShownText(o.final_speed, units::Dimension::kSpeed, "km/h") + " and below 720 km/h");
  if (!(o.output_interval > 0.0) || !(o.max_time > 0.0) || !(o.max_time <= 3600.0))
    throw InputError("coast-down output interval and maximum time must be > 0 s, the time at most 3600 s");
  if (o.max_time / o.output_interval > 1e6)
    throw InputError("coast-down output interval " + text::FormatNumber(o.output_interval) +
                     " s gives more than 10^6 samples over " + text::FormatNumber(o.max_time) + " s");

  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 2>;  // distance, speed
  const double m_eff = model.neutral_mass();
  auto system = [&](const State& x, State& dxdt, double) {
    dxdt[0] = x[1];
    dxdt[1] = -model.Resistance(std::max(x[1], 0.0)) / m_eff;
  };

  CoastDownResult r;
  r.free_wheel_slope = FreeWheelSlope(v.tyres.rolling_resistance);
  auto stepper = odeint::make_dense_output(1e-10, 1e-9, odeint::runge_kutta_dopri5<State>());
  State x{0.0, initial_speed};
  stepper.initialize(x, 0.0, 1e-2);
  auto sample = [&](double t, const State& s) {
    if (!o.keep_curve) return;
    r.curve.push_back({t, s[1], s[0], model.Resistance(std::max(s[1], 0.0)) / m_eff});
  };
  sample(0.0, x);
  double next = o.output_interval;
  State at;
  // Bounded: the resistance never vanishes above the final speed when C_R or C_D is positive; with neither, the
  // run stops at max_time (at most 10^6 steps of the integrator, which takes steps of seconds on so flat a law).
  for (int steps = 0; stepper.current_time() < o.max_time && steps < 1000000; ++steps) {
    const auto [t0, t1] = stepper.do_step(system);
    while (next <= t1) {
      stepper.calc_state(next, at);
      if (at[1] < o.final_speed) break;
      sample(next, at);
      next += o.output_interval;
    }
    if (stepper.current_state()[1] <= o.final_speed) {
      double lo = t0, hi = t1;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        stepper.calc_state(mid, at);
        (at[1] > o.final_speed ? lo : hi) = mid;
      }
      stepper.calc_state(hi, at);
      sample(hi, at);
      r.duration = hi;
      r.distance = at[0];
      break;
    }
  }
  if (r.duration == 0.0) {
    r.duration = stepper.current_time();
    r.distance = stepper.current_state()[0];
  }

  if (explain) {
    explain->Section("Coasting (book section 1.3.3)");
    explain->Add({"Free-wheel slope",
                  "book section 1.3.3 worked example",
                  "tan(theta) = C_R",
                  {{"C_R", v.tyres.rolling_resistance, ""}},
                  Shown("theta", r.free_wheel_slope, units::Dimension::kAngle, "deg"),
                  v.tyres.rolling_resistance > 0.0
                      ? "a gradient of 1 in " + text::FormatNumber(1.0 / v.tyres.rolling_resistance, 5)
                      : std::string()});
    explain->Add({"Coast-down in neutral",
                  "book Eq. 1.8 with TE = 0",
                  "m_eff dv/dt = -TR(v)",
                  {{"m_eff", m_eff, "kg"},
                   Shown("v_0", initial_speed, units::Dimension::kSpeed, "km/h"),
                   Shown("v_1", o.final_speed, units::Dimension::kSpeed, "km/h")},
                  {"t", r.duration, "s"},
                  "integrated numerically (Dormand-Prince 5(4))"});
  }
  return r;
}

}  // namespace detail

CoastDownResult SimulateCoastDown(const Vehicle& v, double initial_speed, const CoastDownOptions& o,
                                  Explanation* explain) {
  return detail::SimulateCoastDown(detail::StraightLineModel(v, o.road), initial_speed, o, explain);
}

}  // namespace chassis::mechanics
