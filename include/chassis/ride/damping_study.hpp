#pragma once
/// @file
/// The quarter car's comfort against road holding (book section 3.13.1): on a given road and speed, sweeping the
/// damper rate (and the spring rate) traces how the Wk-weighted body acceleration (comfort), the dynamic tyre load
/// (road holding) and the suspension working space trade against one another. Plotted as a carpet (lines of
/// constant spring rate and of constant damping in the plane of tyre load against weighted acceleration), it shows
/// that the damping best for comfort is lower than the damping best for road holding, and that softer springs
/// improve both until the working space runs out. Every point is a spectral integration (quarter_car_response.hpp).
///
/// Wheel hop on cobbles: cobbles of pitch p excite the frequency v / p, which meets the wheel-hop frequency at
/// v = f_hop p.

#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/ride/quarter_car.hpp"
#include "chassis/ride/quarter_car_response.hpp"

namespace chassis::ride {

/// Speed at which cobbles (or any periodic road) of pitch p excite the wheel-hop mode: v = f_hop p, in m/s.
/// @param pitch  m, > 0
/// @throws chassis::InputError on a bad pitch or parameters
double WheelHopSpeed(const QuarterCarParameters& p, double pitch);

struct DampingStudyOptions {
  std::vector<double> spring_rates;   ///< N/m, each > 0; empty: the car's own
  std::vector<double> damper_rates;   ///< N/m s, each > 0; empty: 16 values from 0.1 to 2.5 times critical on the ride rate
  SpectralOptions spectral;           ///< speed, road band, weighting
};

/// One point of the carpet.
struct DampingPoint {
  double spring_rate = 0.0;           ///< N/m
  double damper_rate = 0.0;           ///< N s/m
  double damping_ratio = 0.0;         ///< C_s / (2 sqrt(K_ride M_s)), K_ride = K_s K_t / (K_s + K_t)
  double weighted_acceleration = 0.0; ///< m/s^2 (comfort)
  double body_acceleration = 0.0;     ///< m/s^2
  double dynamic_tyre_load = 0.0;     ///< N (road holding)
  double suspension_travel = 0.0;     ///< m (working space)
};

/// The optimum damping of one spring rate, found by golden-section search of the spectral r.m.s. in C_s.
struct DampingOptimum {
  double spring_rate = 0.0;        ///< N/m
  double comfort_damping = 0.0;    ///< N s/m minimising the weighted acceleration
  double comfort_value = 0.0;      ///< m/s^2 at that damping
  double road_holding_damping = 0.0;  ///< N s/m minimising the dynamic tyre load
  double road_holding_value = 0.0;    ///< N at that damping
};

struct DampingStudy {
  std::vector<DampingPoint> points;    ///< spring-major: all dampers of the first spring, then the next
  std::vector<DampingOptimum> optima;  ///< one per spring rate
};

/// The carpet and the optima on a road.
/// @throws chassis::InputError on bad parameters, rates, or a speed that is not positive
DampingStudy StudyDamping(const QuarterCarParameters& p, const RoadSpectrum& road, const DampingStudyOptions& o = {},
                          Explanation* explain = nullptr);

}  // namespace chassis::ride
