#pragma once
/// @file
/// The full-car ride model of a vehicle file: the vehicle's mass and dimensions (mechanics::Vehicle) and its
/// [suspension.front] / [suspension.rear] sections (suspension::SuspensionParameters) give the seven-degree-of-
/// freedom model of full_car.hpp. The rates come from the suspension analysis (suspension::AnalyseSuspension): the
/// wheel rate, the anti-roll bar's roll stiffness, the damper's characteristic referred to the wheel through its
/// motion ratio (force MR F_d(MR v), so rates scale by MR^2 and knee velocities by 1 / MR), the bump stop, the tyre
/// rate and the unsprung mass per wheel. The sprung mass is the total less the four unsprung masses, its CG moved
/// accordingly; the body inertias, which a vehicle file does not give, are estimated unless given (notes say so).

#include <optional>
#include <string>
#include <vector>

#include "chassis/mechanics/vehicle.hpp"
#include "chassis/ride/full_car.hpp"
#include "chassis/suspension/suspension_parameters.hpp"

namespace chassis::ride {

struct VehicleRideOptions {
  std::optional<double> pitch_inertia;  ///< kg m^2; default M_s a_s b_s (dynamic index 1)
  std::optional<double> roll_inertia;   ///< kg m^2; default M_s (0.42 t_mean)^2 (radius of gyration 0.42 track)
};

struct VehicleRide {
  FullCarParameters car;
  std::vector<std::string> notes;  ///< assumptions taken (estimated inertias, dampers approximated as linear, ...)
};

/// @throws chassis::InputError naming the vehicle-file key when a value the ride model needs is missing (tyre_rate,
///         a damper) or out of range
/// @throws chassis::SolverError from the suspension analysis of a linkage that cannot be assembled
VehicleRide FullCarFromVehicle(const mechanics::Vehicle& v, const suspension::SuspensionParameters& s,
                               const VehicleRideOptions& o = {});

}  // namespace chassis::ride
