#pragma once
/// @file
/// Spring rate, wheel rate and ride rate (book Sect. 3.9). A spring of rate k_s whose length changes by MR
/// per unit wheel travel (the motion ratio; c/b for the simple lever of book Fig. 3.9-type arms, the
/// kinematic value of kinematic_sweep.hpp for a real linkage) gives, by virtual work, the wheel rate
///   k_w = k_s MR^2                                          (the simple lever: k_w = k_s (c/b)^2)
/// (the preload term F_s dMR/ds is left out, as usual). The tyre of vertical stiffness k_t acts in series:
///   k_r = k_w k_t / (k_w + k_t)                             (ride rate)
/// and a sprung mass m per corner on the ride rate has the natural frequency f = sqrt(k_r / m) / (2 pi). The
/// wheel rate needed for a target frequency f (book Sect. 3.9.1) inverts both:
///   k_r = (2 pi f)^2 m,  k_w = k_r k_t / (k_t - k_r).
/// Springs at both wheels of an axle of track t resist body roll with K_s = k_w t^2 / 2 (N m/rad): each wheel
/// moves t phi / 2 and pushes with k_w t phi / 2 on a lever t / 2.

#include <optional>

namespace chassis::suspension {

/// k_w = k_s MR^2 in N/m.
/// @param spring_rate   k_s in N/m, (0, 1e7]
/// @param motion_ratio  MR in [0.05, 3]
/// @throws chassis::InputError when a parameter is outside its range
double WheelRate(double spring_rate, double motion_ratio);

/// The spring rate for a wheel rate, k_s = k_w / MR^2.
/// @throws chassis::InputError as WheelRate
double SpringRateForWheelRate(double wheel_rate, double motion_ratio);

/// k_r = k_w k_t / (k_w + k_t) in N/m.
/// @param wheel_rate  k_w in N/m, (0, 1e8]
/// @param tyre_rate   k_t in N/m, (0, 1e8]
/// @throws chassis::InputError when a rate is not positive
double RideRate(double wheel_rate, double tyre_rate);

/// f = sqrt(k / m) / (2 pi) in Hz.
/// @param rate  k in N/m, (0, 1e8];  @param mass  m in kg, (0, 1e5]
/// @throws chassis::InputError when a parameter is outside its range
double NaturalFrequency(double rate, double mass);

/// The wheel rate for a natural frequency f of a corner mass m on it and, when given, a tyre k_t in series.
/// @param frequency  f in Hz, (0, 10]
/// @throws chassis::InputError when a parameter is outside its range or the tyre alone is too soft for f
double WheelRateForFrequency(double frequency, double mass, std::optional<double> tyre_rate = std::nullopt);

/// Roll stiffness of an axle's springs, K_s = k_w t^2 / 2, in N m/rad.
/// @param track  t in m, (0.3, 3.5]
/// @throws chassis::InputError when a parameter is outside its range
double SpringRollStiffness(double wheel_rate, double track);

}  // namespace chassis::suspension
