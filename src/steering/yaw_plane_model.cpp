#include "chassis/steering/yaw_plane_model.hpp"

#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::steering {
namespace {

// x' = A x + B delta_driver, x = (beta, r).
struct System {
  double a11, a12, a21, a22, b1, b2;
};

System Build(const BicycleParameters& p, const YawPlaneInput& in) {
  if (!(in.speed > 0.0)) throw InputError("the yaw-plane model needs a speed > 0");
  if (!(in.yaw_rate_feedback >= 0.0)) throw InputError("the yaw-rate feedback gain must be >= 0 s");
  UndersteerGradient(p);  // checks the parameters
  if (!(p.yaw_inertia > 0.0)) throw InputError("the yaw-plane model needs a yaw inertia > 0");
  const double m = p.mass, V = in.speed, I = p.yaw_inertia, a = p.cg_to_front_axle, b = p.cg_to_rear_axle();
  const double cf = p.cornering_stiffness_front, cr = p.cornering_stiffness_rear, k = in.rear_steer_ratio;
  System s;
  // Driver steer u: delta_f = u - k_r r, delta_r = k delta_f.
  const double bf = cf + cr * k;          // lateral force per unit delta_f
  const double mf = a * cf - b * cr * k;  // yaw moment per unit delta_f
  s.a11 = -(cf + cr) / (m * V);
  s.a12 = (b * cr - a * cf) / (m * V * V) - 1.0 - bf * in.yaw_rate_feedback / (m * V);
  s.a21 = (b * cr - a * cf) / I;
  s.a22 = -(a * a * cf + b * b * cr) / (I * V) - mf * in.yaw_rate_feedback / I;
  s.b1 = bf / (m * V);
  s.b2 = mf / I;
  return s;
}

}  // namespace

YawPlaneSteady SteadyResponse(const BicycleParameters& p, const YawPlaneInput& in) {
  const System s = Build(p, in);
  const double det = s.a11 * s.a22 - s.a12 * s.a21;
  if (!(std::abs(det) > 0.0)) throw InputError("the yaw-plane model has no steady state at this speed");
  YawPlaneSteady r;
  // A x = -B u.
  r.sideslip_gain = (-s.b1 * s.a22 + s.a12 * s.b2) / det;
  r.yaw_rate_gain = (-s.a11 * s.b2 + s.a21 * s.b1) / det;
  r.lateral_acceleration_gain = in.speed * r.yaw_rate_gain;
  return r;
}

YawPlaneModes Modes(const BicycleParameters& p, const YawPlaneInput& in) {
  const System s = Build(p, in);
  const double tr = s.a11 + s.a22, det = s.a11 * s.a22 - s.a12 * s.a21;
  YawPlaneModes m;
  m.stable = tr < 0.0 && det > 0.0;
  if (det > 0.0) {
    m.natural_frequency = std::sqrt(det);
    m.damping_ratio = -tr / (2.0 * *m.natural_frequency);
  }
  return m;
}

std::vector<StepPoint> StepResponse(const BicycleParameters& p, const YawPlaneInput& in, double duration,
                                    double dt, int every) {
  if (!(duration > 0.0) || !(dt > 0.0) || every < 1 || duration / dt > 1e7)
    throw InputError("the step response needs a duration > 0 and a step 0 < dt with at most 1e7 steps");
  const System s = Build(p, in);
  auto f = [&](double beta, double r, double& db, double& dr) {
    db = s.a11 * beta + s.a12 * r + s.b1;
    dr = s.a21 * beta + s.a22 * r + s.b2;
  };
  std::vector<StepPoint> out{{0.0, 0.0, 0.0}};
  double beta = 0.0, r = 0.0;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 1; i <= steps; ++i) {
    double k1b, k1r, k2b, k2r, k3b, k3r, k4b, k4r;
    f(beta, r, k1b, k1r);
    f(beta + 0.5 * dt * k1b, r + 0.5 * dt * k1r, k2b, k2r);
    f(beta + 0.5 * dt * k2b, r + 0.5 * dt * k2r, k3b, k3r);
    f(beta + dt * k3b, r + dt * k3r, k4b, k4r);
    beta += dt / 6.0 * (k1b + 2 * k2b + 2 * k3b + k4b);
    r += dt / 6.0 * (k1r + 2 * k2r + 2 * k3r + k4r);
    if (i % every == 0) out.push_back({i * dt, r, beta});
  }
  return out;
}

std::array<double, 2> StraightLineCounterSteer(const BicycleParameters& p, double M) {
  UndersteerGradient(p);
  const double L = p.wheelbase;
  const double delta = -(M / L) * (1.0 / p.cornering_stiffness_front + 1.0 / p.cornering_stiffness_rear);
  const double beta = -M / (L * p.cornering_stiffness_rear);
  return {delta, beta};
}

}  // namespace chassis::steering
