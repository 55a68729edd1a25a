#pragma once
/// @file
/// Lateral load transfer in steady cornering (book Sect. 3.8), in three parts per axle, and the roll angle
/// gradient (book Eq. 3.18). The sprung mass m_s (CG at height h_s, a_s behind the front axle, b_s = L - a_s
/// ahead of the rear) rolls about the roll axis through the front and rear roll centres (heights h_f, h_r);
/// under its CG the axis is at h_ra = h_f + (h_r - h_f) a_s / L, so the roll moment arm is d = h_s - h_ra.
/// With the lateral acceleration A_y (the inertia force m A_y acts outwards):
///   roll angle             phi = m_s A_y d / (K_f + K_r - m_s g d)        (book Eq. 3.18: k_phi = phi / A_y)
///   elastic (roll moment)  dF_e,f = K_f phi / T_f                        (book Sect. 3.8.1)
///   geometric (sprung mass through the roll centre)  dF_s,f = m_s (b_s/L) A_y h_f / T_f     (book
///   Sect. 3.8.2) unsprung               dF_u,f = m_uf A_y h_uf / T_f                   (book Sect. 3.8.3)
/// and likewise at the rear with a_s/L, h_r, m_ur, h_ur, T_r; each dF is the load moved from the inner to the
/// outer wheel of the axle (book Sect. 3.8.4: the total is their sum). The term m_s g d in Eq. 3.18 is the
/// moment of the sprung weight displaced sideways by the roll; without it (option) phi = m_s A_y d / (K_f +
/// K_r). Moment balance, the property the tests check: sum over axles of dF T = m A_y h + m_s g d phi, which
/// is m A_y h (the rigid vehicle of chapter 1) when the roll stiffness is infinite.

#include "chassis/core/constants.hpp"
#include "chassis/core/explain.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::suspension {

/// The sprung part of the vehicle.
struct SprungMass {
  double mass = 0.0;              ///< m_s in kg, > 0
  double cg_height = 0.0;         ///< h_s in m above the ground, > 0
  double cg_to_front_axle = 0.0;  ///< a_s in m, in (0, L)
  double wheelbase = 0.0;         ///< L in m, > 0
};

/// What the load transfer needs of one axle.
struct AxleRoll {
  double track = 0.0;               ///< T in m, (0.3, 3.5]
  double roll_centre_height = 0.0;  ///< h_f or h_r in m above the ground, [-0.5, 1.5]
  double roll_stiffness = 0.0;      ///< K in N m/rad, springs and anti-roll bar together, (0, 1e9]
  double unsprung_mass = 0.0;       ///< m_u of the whole axle (both wheels) in kg, [0, 2000]
  double unsprung_cg_height = 0.0;  ///< h_u in m, [0, 1.5]
};

/// The sprung mass of a vehicle from its total mass and CG and the unsprung masses of the axles (front at x =
/// 0, rear at L): m_s = m - m_uf - m_ur, a_s = (m a - m_ur L) / m_s, h_s = (m h - m_uf h_uf - m_ur h_ur) /
/// m_s.
/// @throws chassis::InputError when the unsprung masses leave no sprung mass or put its CG off the wheelbase
SprungMass SprungMassOf(const mechanics::Vehicle& v, const AxleRoll& front, const AxleRoll& rear);

struct AxleLoadTransfer {
  double elastic = 0.0;               ///< N, through the roll stiffness
  double geometric = 0.0;             ///< N, through the roll centre
  double unsprung = 0.0;              ///< N, of the unsprung mass
  double total = 0.0;                 ///< N, onto the outer wheel (from the inner)
  double static_wheel_load = 0.0;     ///< N on each wheel of the axle at rest
  double outer_wheel_load = 0.0;      ///< N
  double inner_wheel_load = 0.0;      ///< N; negative means the inner wheel has lifted
  double roll_stiffness_share = 0.0;  ///< K / (K_f + K_r)
};

struct LateralLoadTransferOptions {
  bool roll_cg_shift = true;  ///< include m_s g d in Eq. 3.18 (the book does)
  double gravity = kStandardGravity;  ///< g in m/s^2 (the book's examples use 9.81)
};

struct LateralLoadTransfer {
  double lateral_acceleration = 0.0;  ///< A_y in m/s^2, >= 0 (the transfers are onto the outer wheels)
  SprungMass sprung;
  double roll_axis_height = 0.0;  ///< h_ra under the sprung CG, m
  double roll_moment_arm = 0.0;   ///< d in m
  double roll_stiffness = 0.0;    ///< K_f + K_r in N m/rad
  double roll_gradient = 0.0;     ///< k_phi = phi / A_y in rad per m/s^2 (multiply by g for rad/g)
  double roll_angle = 0.0;        ///< phi in rad (the body leans outwards)
  AxleLoadTransfer front, rear;
  Explanation explanation;
};

/// The three parts of the lateral load transfer of each axle and the roll angle at A_y.
/// @param lateral_acceleration  A_y in m/s^2, [0, 30]
/// @throws chassis::InputError when an input is out of range, or when the roll stiffness does not exceed m_s
/// g d
///         (the body would fall over on its springs)
LateralLoadTransfer AnalyseLateralLoadTransfer(const SprungMass& sprung, const AxleRoll& front,
                                               const AxleRoll& rear, double lateral_acceleration,
                                               const LateralLoadTransferOptions& o = {});

}  // namespace chassis::suspension
