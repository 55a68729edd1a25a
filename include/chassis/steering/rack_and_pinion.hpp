#pragma once
/// @file
/// Rack-and-pinion gear (book section 2.4.2): the pinion's pitch circle diameter PCD = z m (teeth times
/// module), the rack travel per pinion revolution c = pi PCD, the revolutions for a travel, and the
/// torque-force relation T = F (PCD / 2) / eta from the steering wheel to the rack.

namespace chassis::steering {

/// PCD = z m in m. @param teeth z, [5, 40]; @param module m in m, > 0
/// @throws chassis::InputError when a parameter is outside its range
double PinionPitchDiameter(int teeth, double module);

/// Rack travel per pinion revolution, c = pi PCD, in m. @param pcd in m, > 0
double RackGain(double pcd);

/// Pinion (steering-wheel) revolutions for a rack travel, N = travel / (pi PCD).
/// @param travel in m, >= 0; @param pcd in m, > 0
double PinionRevolutions(double travel, double pcd);

/// Steering-wheel torque in N m to drive the rack against a force: T = F (PCD / 2) / eta.
/// @param rack_force F in N; @param pcd in m, > 0; @param efficiency eta, (0, 1]
double PinionTorqueForRackForce(double rack_force, double pcd, double efficiency);

}  // namespace chassis::steering
