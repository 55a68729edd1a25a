#pragma once
/// @file
/// Drive-by (pass-by) noise of M and N category vehicles by ISO 362-1:2015 (book section 5.7.1), the method of
/// UN Regulation No. 51, 03 series. With the rated power P_n (kW) and the mass in running order m_ro (kg):
///   power-to-mass ratio  PMR = P_n / m_ro 1000                       (kW/t)
///   reference acceleration  a_wot,ref = 1.59 log10(PMR) - 1.41       (PMR >= 25)
///                           a_wot,ref = a_urban                      (PMR < 25)
///   urban acceleration      a_urban   = 0.63 log10(PMR) - 0.09        (m/s^2)
/// Gears: one gear whose wide-open-throttle acceleration a_wot,i is within +/-5 % of a_wot,ref (and at most 2 m/s^2),
/// else the two gears i, i+1 that bracket it, combined with the gear weighting factor
///   k = (a_wot,ref - a_wot,i+1) / (a_wot,i - a_wot,i+1),
///   L_wot,rep = L_wot,i+1 + k (L_wot,i - L_wot,i+1),  L_crs,rep the same with the constant-speed levels;
/// the partial power factor k_P = 1 - a_urban / a_wot,test (one gear) or 1 - a_urban / a_wot,ref (two gears), and
///   L_urban = L_wot,rep - k_P (L_wot,rep - L_crs,rep).
/// Limits of UN R51.03 (paragraph 6.2.2, the same as EU Regulation 540/2014 Annex III) for M1 and N1, phase 1
/// (new types from 1 July 2016), phase 2 (2020) and phase 3 (2024), in dB(A), L_urban rounded to the integer:
///   M1  PMR <= 120: 72, 70, 68;  120 < PMR <= 160: 73, 71, 69;  PMR > 160: 75, 73, 71;
///       PMR > 200 with at most four seats and the R point at most 450 mm above the ground: 75, 74, 72
///   N1  m <= 2500 kg: 72, 71, 69;  m > 2500 kg: 74, 73, 71.
/// (The other categories' limits are not tabulated here.)

#include <vector>

namespace chassis::nvh {

/// PMR in kW/t.
/// @param rated_power  P_n in W, in (0, 2e6]
/// @param mass         m_ro in kg, in (0, 1e5]
double PowerToMassRatio(double rated_power, double mass);

/// a_wot,ref in m/s^2 for a PMR in kW/t, in (0, 2000].
double ReferenceAcceleration(double pmr);
/// a_urban in m/s^2.
double UrbanAcceleration(double pmr);

/// The averaged results of one gear (the four runs of the standard, left and right, averaged by the caller).
struct GearTest {
  double acceleration = 1.0;   ///< a_wot,i in m/s^2 (> 0, at most 10)
  double level_wot = 70.0;     ///< L_wot,i in dB(A)
  double level_crs = 65.0;     ///< L_crs,i in dB(A)
};

struct DriveByResult {
  double pmr = 0.0;
  double reference_acceleration = 0.0;  ///< a_wot,ref, m/s^2
  double urban_acceleration = 0.0;      ///< a_urban, m/s^2
  int gears_used = 1;                   ///< 1, or 2 (bracketing)
  double gear_weighting = 1.0;          ///< k
  double partial_power_factor = 0.0;    ///< k_P
  double level_wot = 0.0, level_crs = 0.0;  ///< L_wot,rep and L_crs,rep in dB(A)
  double level_urban = 0.0;             ///< L_urban in dB(A)
};

/// L_urban from the tests of one gear (within 5 % of a_wot,ref) or two bracketing gears (the first the lower gear,
/// a_wot,1 >= a_wot,ref >= a_wot,2).
/// @throws chassis::InputError on other than one or two gears, a single gear outside +/-5 % of a_wot,ref, two gears
///         that do not bracket it, or a value out of range
DriveByResult UrbanLevel(double pmr, const std::vector<GearTest>& gears);

enum class DriveByCategory { kM1, kN1 };
enum class DriveByPhase { kPhase1, kPhase2, kPhase3 };

/// The limit in dB(A).
/// @param pmr          kW/t (M1)
/// @param mass         technically permissible maximum laden mass in kg (N1)
/// @param sports_m1    M1 with PMR > 200, at most four seats and the R point at most 450 mm above the ground
int DriveByLimit(DriveByCategory category, DriveByPhase phase, double pmr, double mass, bool sports_m1 = false);

}  // namespace chassis::nvh
