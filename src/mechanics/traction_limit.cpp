#include "chassis/mechanics/traction_limit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/drive_traction.hpp"

namespace chassis::mechanics {
namespace {

// Limit F from one axle carrying share s of F: s F = mu (N0 + sign k a), a = (F - TR) / m_eff.
// sign = -1 for the front axle (it unloads as the car accelerates), +1 for the rear.
double AxleLimit(double n0, double sign, double k, double share, double mu, double resistance, double m_eff) {
  if (share <= 0.0) return std::numeric_limits<double>::infinity();
  const double mu_s = mu / share;
  const double denominator = 1.0 - sign * mu_s * k / m_eff;
  if (denominator <= 0.0) return std::numeric_limits<double>::infinity();  // grip grows faster than demand
  return mu_s * (n0 - sign * k * resistance / m_eff) / denominator;
}

}  // namespace

TractionLimit DriveTractionLimit(const Vehicle& v, double effective_mass, double speed, const RoadConditions& road,
                                 double friction) {
  const double resistance = TractiveResistance(v, speed, road).total;
  const AxleLoads at_rest = DynamicAxleLoads(v, 0.0, speed, road);
  const double k = LoadTransferPerAcceleration(v);
  const double n_f = std::max(at_rest.front, 0.0);
  const double n_r = std::max(at_rest.rear, 0.0);

  const double share_front = DriveDistributionOf(v).front_share;
  const double front = AxleLimit(n_f, -1.0, k, share_front, friction, resistance, effective_mass);
  const double rear = AxleLimit(n_r, +1.0, k, 1.0 - share_front, friction, resistance, effective_mass);

  TractionLimit out;
  out.max_drive_force = std::max(std::min(front, rear), 0.0);
  out.acceleration = (out.max_drive_force - resistance) / effective_mass;
  // The front axle cannot carry less than nothing: a <= N_10 / k caps a rear-driven car (wheelie).
  if (k > 0.0 && out.acceleration > n_f / k) {
    out.front_lifts = true;
    out.acceleration = n_f / k;
    out.max_drive_force = resistance + effective_mass * out.acceleration;
  }
  return out;
}

LimitedDrive ApplyTractionLimit(const Vehicle& v, double tractive_effort, double effective_mass, double speed,
                                const RoadConditions& road, double friction, bool limit) {
  const double resistance = TractiveResistance(v, speed, road).total;
  const double m_c = ContactPatchMass(v);
  LimitedDrive d;
  d.acceleration = (tractive_effort - resistance) / effective_mass;
  d.contact_force = resistance + m_c * d.acceleration;
  d.tractive_effort = tractive_effort;
  if (limit) {
    const TractionLimit grip = DriveTractionLimit(v, m_c, speed, road, friction);
    if (d.contact_force > grip.max_drive_force) {
      d.traction_limited = true;
      d.contact_force = grip.max_drive_force;
      d.acceleration = grip.acceleration;
      d.tractive_effort = resistance + effective_mass * d.acceleration;
    }
  }
  return d;
}

}  // namespace chassis::mechanics
