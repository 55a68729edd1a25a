#include "chassis/steering/bicycle_model.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"

namespace chassis::steering {
namespace {

constexpr double g = kStandardGravity;

void Check(const BicycleParameters& p) {
  if (!(p.mass > 0.0) || !(p.wheelbase > 0.0) ||
      !(p.cg_to_front_axle > 0.0 && p.cg_to_front_axle < p.wheelbase))
    throw InputError("the bicycle model needs m > 0, L > 0 and 0 < a < L");
  if (!(p.cornering_stiffness_front > 0.0) || !(p.cornering_stiffness_rear > 0.0))
    throw InputError("the bicycle model needs cornering stiffnesses > 0 N/rad");
}

double AxleLoadFront(const BicycleParameters& p) { return p.mass * g * p.cg_to_rear_axle() / p.wheelbase; }
double AxleLoadRear(const BicycleParameters& p) { return p.mass * g * p.cg_to_front_axle / p.wheelbase; }

// 1 + K V^2 / (g L); positive below a critical speed.
double Denominator(const BicycleParameters& p, double V) {
  return 1.0 + UndersteerGradient(p) * V * V / (g * p.wheelbase);
}

}  // namespace

std::optional<BicycleParameters> BicycleFromLayout(const SteeringLayout& l) {
  if (!l.cornering_stiffness_front || !l.cornering_stiffness_rear) return std::nullopt;
  BicycleParameters p;
  p.mass = l.mass;
  p.wheelbase = l.wheelbase;
  p.cg_to_front_axle = l.cg_to_front_axle;
  p.cornering_stiffness_front = 2.0 * *l.cornering_stiffness_front;
  p.cornering_stiffness_rear = 2.0 * *l.cornering_stiffness_rear;
  p.yaw_inertia = l.yaw_inertia;
  return p;
}

double UndersteerGradient(const BicycleParameters& p) {
  Check(p);
  return AxleLoadFront(p) / p.cornering_stiffness_front - AxleLoadRear(p) / p.cornering_stiffness_rear;
}

std::optional<double> CharacteristicSpeed(double K, double L) {
  if (!(K > 0.0)) return std::nullopt;
  return std::sqrt(g * L / K);
}

std::optional<double> CriticalSpeed(double K, double L) {
  if (!(K < 0.0)) return std::nullopt;
  return std::sqrt(-g * L / K);
}

std::optional<double> YawRateGain(const BicycleParameters& p, double V) {
  const double d = Denominator(p, V);
  if (!(d > 0.0)) return std::nullopt;
  return (V / p.wheelbase) / d;
}

std::optional<double> LateralAccelerationGain(const BicycleParameters& p, double V) {
  const double d = Denominator(p, V);
  if (!(d > 0.0)) return std::nullopt;
  return (V * V / p.wheelbase) / d;
}

SteadyTurn SteadyTurnAt(const BicycleParameters& p, double V, double R) {
  Check(p);
  if (!(R > 0.0) || !(V >= 0.0)) throw InputError("a steady turn needs a radius > 0 and a speed >= 0");
  SteadyTurn s;
  s.speed = V;
  s.radius = R;
  s.lateral_acceleration = V * V / R;
  s.yaw_rate = V / R;
  s.steer = p.wheelbase / R + UndersteerGradient(p) * s.lateral_acceleration / g;
  s.alpha_front = AxleLoadFront(p) * s.lateral_acceleration / (g * p.cornering_stiffness_front);
  s.alpha_rear = AxleLoadRear(p) * s.lateral_acceleration / (g * p.cornering_stiffness_rear);
  s.sideslip = p.cg_to_rear_axle() / R - s.alpha_rear;
  return s;
}

BicycleResult AnalyseBicycle(const BicycleParameters& p, const BicycleOptions& o, double friction,
                             Explanation* explain) {
  Check(p);
  if (o.points < 2 || o.points > 10000) throw InputError("the bicycle curves need 2 to 10000 points");
  if (!(o.handling_radius > 0.0)) throw InputError("the handling-diagram radius must be > 0 m");
  if (!(o.max_speed > 0.0)) throw InputError("the maximum speed of the gain curves must be > 0");
  BicycleResult r;
  r.params = p;
  r.understeer_gradient = UndersteerGradient(p);
  const double K = r.understeer_gradient;
  // Neutral within 0.01 deg/g: the printed resolution of the gradient.
  r.character = K > 0.01 * kDegree ? "understeer" : K < -0.01 * kDegree ? "oversteer" : "neutral steer";
  r.characteristic_speed = CharacteristicSpeed(K, p.wheelbase);
  r.critical_speed = CriticalSpeed(K, p.wheelbase);
  const double v_end = r.critical_speed ? std::fmin(o.max_speed, 0.95 * *r.critical_speed) : o.max_speed;
  for (int i = 0; i < o.points; ++i) {
    const double V = v_end * i / (o.points - 1);
    r.gains.push_back({V, *YawRateGain(p, V), *LateralAccelerationGain(p, V)});
  }
  const double ay_max = o.max_lateral_acceleration > 0.0 ? o.max_lateral_acceleration : 0.9 * friction * g;
  for (int i = 0; i < o.points; ++i) {
    const double ay = ay_max * i / (o.points - 1);
    r.handling.push_back(SteadyTurnAt(p, std::sqrt(ay * o.handling_radius), o.handling_radius));
  }

  if (explain) {
    explain->Section("Linear bicycle model (book section 2.5.1)");
    explain->Add({"Understeer gradient",
                  "Gillespie, Fundamentals of Vehicle Dynamics, ch. 6",
                  "K = W_f / C_f - W_r / C_r",
                  {{"W_f", AxleLoadFront(p), "N"},
                   {"C_f", p.cornering_stiffness_front, "N/rad"},
                   {"W_r", AxleLoadRear(p), "N"},
                   {"C_r", p.cornering_stiffness_rear, "N/rad"}},
                  Shown("K", K / kStandardGravity, units::Dimension::kAnglePerAcceleration, "deg/g"),
                  r.character});
    if (r.characteristic_speed)
      explain->Add({"Characteristic speed",
                    "Gillespie, Fundamentals of Vehicle Dynamics, ch. 6",
                    "V_ch = sqrt(g L / K)",
                    {{"L", p.wheelbase, "m"}, {"K", K, "rad/g"}},
                    Shown("V_ch", *r.characteristic_speed, units::Dimension::kSpeed, "km/h"),
                    "the speed at which the yaw-rate gain peaks, and the steer for a turn is twice L / R"});
    if (r.critical_speed)
      explain->Add({"Critical speed",
                    "Gillespie, Fundamentals of Vehicle Dynamics, ch. 6",
                    "V_crit = sqrt(-g L / K)",
                    {{"L", p.wheelbase, "m"}, {"K", K, "rad/g"}},
                    Shown("V_crit", *r.critical_speed, units::Dimension::kSpeed, "km/h"),
                    "above it the oversteering vehicle is directionally unstable"});
  }
  return r;
}

}  // namespace chassis::steering
