#pragma once
/// @file
/// Axle loads by d'Alembert's principle (book section 1.5.2.2, Eqs. 1.25-1.31): the pseudo-force -m a at the
/// centre of gravity turns the accelerating vehicle into a statics problem, so moments may be taken about any
/// point, and each contact line gives one axle load directly. This is the second, independent method against
/// which the Newtonian solution (straight_line_loads.hpp) is tested.

#include "chassis/core/explain.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

/// Moments about the front contact line give the rear load and moments about the rear contact line the front
/// load (book Eqs. 1.28-1.31 there on the level; here with the grade and lift):
///   N_2 = [m g cos(theta) a + (m g sin(theta) + m a) h + D h_a] / L - L_r      (Eqs. 1.28-1.29)
///   N_1 = [m g cos(theta) b - (m g sin(theta) + m a) h - D h_a] / L - L_f      (Eqs. 1.30-1.31)
/// Rolling resistance and the tractive force act in the ground plane and have no moment about either line.
/// The transfer is m g b / L - N_1, positive rearwards (the m a h and D h_a terms the book points out).
/// @param v             a validated vehicle
/// @param acceleration  a in m/s^2 along the road, positive forwards
/// @param speed         road speed in m/s, >= 0, for drag and lift
/// @param road          grade (positive uphill) and headwind
AxleLoads DAlembertAxleLoads(const Vehicle& v, double acceleration, double speed,
                             const RoadConditions& road = {}, Explanation* explain = nullptr);

}  // namespace chassis::mechanics
