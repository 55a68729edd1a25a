#pragma once
// Internal to the ride domain: one step of the linear quarter car by its exact discretisation (linear_step.hpp),
// which SimulateQuarterCar takes whenever the model is linear over the step (quarter_car_exact.cpp).

#include <array>
#include <cstddef>
#include <memory>

#include "chassis/ride/quarter_car_simulation.hpp"
#include "linear_step.hpp"

namespace chassis::ride::detail {

/// The system matrix F of the quarter car with damping c (N s/m) and the road as two more states, y' = F y with
/// y = [z_s, z_u, z_s', z_u', z_r, z_r'] and z_r' constant within a step (quarter_car.hpp's equations of motion).
SquareMatrix<6> QuarterCarRoadSystem(const QuarterCarParameters& p, double c);

/// The run a simulation's options ask for on `road`: its duration in s (o.duration, or to the end of the road when
/// 0) and its number of output samples at o.output_rate. Throws InputError when the start distance is off the road,
/// the duration is negative or not finite, or the run is not longer than the settling time.
struct RunLength {
  double duration = 0.0;
  std::size_t samples = 0;
};
RunLength CheckRunLength(const RoadProfile& road, const SimulationOptions& o);

/// The damping rate C_s in N s/m when the options leave the model linear (a damper of one rate both ways, no travel
/// stops, no semi-active control; the tyre may still lift off), else a negative number.
double LinearDamping(const QuarterCarParameters& p, const SimulationOptions& o);

/// The exact step of the linear quarter car (damping c, linear tyre) over a step of h seconds with the road linear
/// within it, y = [z_s, z_u, z_s', z_u', z_r, z_r'] at the start: x(h) = first four rows of exp(F h) y. Accepted
/// steps add y y^T to a running sum, from which the energy flows over all of them follow exactly (Van Loan).
class ExactQuarterCarStep {
 public:
  ExactQuarterCarStep(const QuarterCarParameters& p, double c, double h);
  ~ExactQuarterCarStep();

  /// The state after the whole step.
  std::array<double, 4> Step(const std::array<double, 6>& y) const {
    std::array<double, 4> n{};
    for (std::size_t i = 0; i < 4; ++i) {
      const auto& row = step_[i];
      n[i] = (row[0] * y[0] + row[1] * y[1]) + (row[2] * y[2] + row[3] * y[3]) + (row[4] * y[4] + row[5] * y[5]);
    }
    return n;
  }
  /// Adds an accepted whole step that started at y (its energy flows).
  void Accept(const std::array<double, 6>& y);
  /// The state after tau in (0, h] and, when `accept`, its energy flows added (a part step up to an event).
  std::array<double, 4> PartStep(const std::array<double, 6>& y, double tau, bool accept);

  /// Road work beyond the preload's, damper dissipation and tyre damping work over the accepted steps, J.
  std::array<double, 3> EnergyFlows();

 private:
  struct Matrices;
  std::array<std::array<double, 6>, 4> step_{};
  std::unique_ptr<Matrices> m_;
};

}  // namespace chassis::ride::detail
