#pragma once
/// @file
/// The full car in ride (book section 3.13): seven degrees of freedom, the body's heave z (at the sprung CG, up),
/// pitch theta (front up) and roll phi (left side up), and the four wheels. With the corners at x_i ahead of and
/// y_i left of the sprung CG, the body above corner i moves z + x_i theta + y_i phi and the suspension compresses by
/// d_i = z_ui - (z + x_i theta + y_i phi). Each corner has a wheel rate, a damper (at the wheel) and its tyre; an
/// anti-roll bar of roll stiffness K_bar on an axle of track t adds the force (K_bar / t^2)(d_i - d_j) at each of its
/// wheels i, j (so that it resists roll, d_L = -d_R = t phi / 2, with the moment K_bar phi, and nothing in heave).
///   M z'' = sum F_i,   I_y theta'' = sum x_i F_i,   I_x phi'' = sum y_i F_i,   m_ui z_ui'' = F_ti - F_i (dynamic parts)
/// Corners are numbered FL, FR, RL, RR.

#include <array>
#include <string>
#include <vector>

#include "chassis/ride/quarter_car_simulation.hpp"

namespace chassis::ride {

/// One axle, per wheel unless said otherwise.
struct FullCarAxle {
  double wheel_rate = 25e3;      ///< N/m at each wheel, (0, 1e7]
  double tyre_rate = 200e3;      ///< N/m of each tyre, (0, 1e8]
  double tyre_damping = 0.0;     ///< N s/m of each tyre, [0, 1e5]
  double unsprung_mass = 40.0;   ///< kg at each wheel, (0, 1000]
  double bar_roll_stiffness = 0.0;  ///< N m/rad of the axle's anti-roll bar, [0, 1e7]
  DamperCharacteristic damper = LinearDamper(1500.0);  ///< at the wheel (wheel velocity and force)
  TravelStops stops;             ///< bump and rebound stops at the wheel
};

struct FullCarParameters {
  double sprung_mass = 1200.0;    ///< M in kg, (0, 50000]
  double pitch_inertia = 2000.0;  ///< I_y about the sprung CG, kg m^2, > 0
  double roll_inertia = 500.0;    ///< I_x, kg m^2, > 0
  double cg_to_front = 1.2;       ///< a in m from the sprung CG to the front axle, > 0
  double cg_to_rear = 1.4;        ///< b in m, > 0
  double track_front = 1.5;       ///< m, (0.3, 3.5]
  double track_rear = 1.5;        ///< m
  FullCarAxle front, rear;
};

/// @throws chassis::InputError naming the parameter and its allowed range
void CheckFullCar(const FullCarParameters& p);

/// Corner positions {x, y} from the sprung CG, FL, FR, RL, RR.
std::array<std::array<double, 2>, 4> CornerPositions(const FullCarParameters& p);

/// One undamped mode of the seven-degree-of-freedom car.
struct FullCarMode {
  double frequency = 0.0;  ///< Hz
  std::string dominant;    ///< "heave", "pitch", "roll", "front wheel hop", "rear wheel hop"
  std::array<double, 7> shape{};  ///< [z, theta, phi, z_FL, z_FR, z_RL, z_RR], largest displacement 1
};

/// The undamped modes (Eigen, on M^-1/2 K M^-1/2), by frequency.
/// @throws chassis::InputError via CheckFullCar
std::vector<FullCarMode> FullCarModes(const FullCarParameters& p);

}  // namespace chassis::ride
