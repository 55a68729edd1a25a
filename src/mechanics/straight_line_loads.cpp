#include "chassis/mechanics/straight_line_loads.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::mechanics {
namespace {

void CheckCase(const StraightLineCase& c) {
  ParameterChecker k;
  using units::Dimension;
  k.InRange("acceleration", c.acceleration, Range::Closed(-30.0, 30.0), Dimension::kAcceleration, "m/s^2");
  k.InRange("speed", c.speed, Range::Closed(0.0, 150.0), Dimension::kSpeed, "km/h");
  k.InRange("grade", c.road.grade, Range::Open(-kPi / 2.0, kPi / 2.0), Dimension::kAngle, "deg");
  k.InRange("wind", c.road.headwind, Range::Closed(-100.0, 100.0), Dimension::kSpeed, "km/h");
  k.ThrowIfAny();
}

}  // namespace

StraightLineLoads SolveStraightLineLoads(const Vehicle& v, const StraightLineCase& c, Explanation* explain) {
  CheckCase(c);
  const double m = v.mass.total, g = kStandardGravity, L = v.dimensions.wheelbase;
  const double a = v.mass.cg_to_front_axle, b = CgToRearAxle(v), h = v.mass.cg_height;
  const auto& aero = v.aero;
  const double h_a = aero.centre_of_pressure_height;
  const double air = c.speed + c.road.headwind;
  const double theta = c.road.grade;

  StraightLineLoads out;
  out.drag = AerodynamicDrag(aero.air_density, aero.drag_coefficient, aero.frontal_area, air);
  out.lift_front = AerodynamicLift(aero.air_density, aero.lift_coefficient_front, aero.frontal_area, air);
  out.lift_rear = AerodynamicLift(aero.air_density, aero.lift_coefficient_rear, aero.frontal_area, air);
  out.gradient = GradientResistance(m, theta);
  double c_r = 0.0;
  if (c.rolling)
    c_r = (c.speed == 0.0 ? v.tyres.starting_resistance : v.tyres.rolling_resistance) +
          CorneringResistanceIncrease(v.tyres.friction, c.road.cornering_steer_angle);

  // Unknowns x = [N_1, N_2, F]; one row per equation of motion (see the header).
  Eigen::Matrix3d A;
  Eigen::Vector3d rhs;
  A << -c_r, -c_r, 1.0,              // sum F_x = m a
      1.0, 1.0, 0.0,                 // sum F_z = 0
      a - c_r * h, -b - c_r * h, h;  // sum M_G = 0
  rhs << m * c.acceleration + out.drag + out.gradient,
      m * g * std::cos(theta) - out.lift_front - out.lift_rear,
      -out.drag * (h_a - h) - out.lift_front * a + out.lift_rear * b;
  const Eigen::Vector3d x = A.partialPivLu().solve(rhs);

  out.front = x(0);
  out.rear = x(1);
  out.ground_force = x(2);
  out.rolling_front = c_r * out.front;
  out.rolling_rear = c_r * out.rear;
  out.static_front = m * g * b / L;
  out.static_rear = m * g * a / L;
  out.transfer = out.static_front - out.front;
  out.transfer_acceleration = m * c.acceleration * h / L;
  out.transfer_grade = m * g * (b * (1.0 - std::cos(theta)) + h * std::sin(theta)) / L;
  out.transfer_drag = out.drag * h_a / L;
  out.transfer_lift = out.lift_front;
  out.front_lifts = out.front < 0.0;
  out.rear_lifts = out.rear < 0.0;

  if (explain) {
    explain->Add({"Forces that do not depend on the axle loads",
                  "book Eqs. 1.3, 1.4",
                  "GR = m g sin(theta), D = 1/2 rho C_D A (v + v_w)^2, L_f,r = 1/2 rho C_Lf,r A (v + v_w)^2",
                  {{"m", m, "kg"},
                   Shown("theta", theta, units::Dimension::kAngle, "deg"),
                   Shown("v + v_w", air, units::Dimension::kSpeed, "km/h"),
                   {"D", out.drag, "N"},
                   {"L_f", out.lift_front, "N"},
                   {"L_r", out.lift_rear, "N"}},
                  {"GR", out.gradient, "N"},
                  ""});
    explain->Add({"Newton's second law along the road",
                  "book Eq. 1.18 on a grade",
                  "F - C_R (N_1 + N_2) - D - m g sin(theta) = m a",
                  {{"C_R", c_r, ""}, {"a", c.acceleration, "m/s^2"}},
                  {"F", out.ground_force, "N"},
                  c.rolling ? "" : "parked: no rolling resistance"});
    explain->Add({"Equilibrium normal to the road",
                  "book Eq. 1.19",
                  "N_1 + N_2 = m g cos(theta) - L_f - L_r",
                  {{"m g cos(theta)", m * g * std::cos(theta), "N"}},
                  {"N_1 + N_2", out.front + out.rear, "N"},
                  ""});
    explain->Add({"Moments about the centre of gravity (no pitch acceleration)",
                  "book Eqs. 1.17, 1.20",
                  "N_1 a - N_2 b + (F - R_1 - R_2) h + D (h_a - h) + L_f a - L_r b = 0",
                  {{"a", a, "m"}, {"b", b, "m"}, {"h", h, "m"}, {"h_a", h_a, "m"}, {"N_2", out.rear, "N"}},
                  {"N_1", out.front, "N"},
                  "the three equations are solved together (book Eqs. 1.22-1.24)"});
    explain->Add({"Load transfer to the rear axle",
                  "book Eq. 1.23",
                  "dN = m a h / L + m g [b (1 - cos(theta)) + h sin(theta)] / L + D h_a / L + L_f",
                  {{"m a h / L", out.transfer_acceleration, "N"},
                   {"grade", out.transfer_grade, "N"},
                   {"D h_a / L", out.transfer_drag, "N"},
                   {"L_f", out.transfer_lift, "N"}},
                  {"dN", out.transfer, "N"},
                  "relative to the level static load m g b / L"});
  }
  return out;
}

StraightLineLoads StaticLoadsOnSlope(const Vehicle& v, double grade, Explanation* explain) {
  StraightLineCase c;
  c.road.grade = grade;
  c.rolling = false;
  return SolveStraightLineLoads(v, c, explain);
}

}  // namespace chassis::mechanics
