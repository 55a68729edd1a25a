#pragma once
/// @file
/// Helical compression (coil) springs (book Sect. 3.4.1). Rate of a spring of wire diameter d, mean coil
/// diameter D and n active coils in a material of shear modulus G:
///   k = G d^4 / (8 n D^3)
/// (the torsion of the wire; Shigley's Mechanical Engineering Design, 9th ed., Eq. 10-9; Wahl, Mechanical
/// Springs). Shear stress at the inside of the coil under a force F, with the Wahl factor for curvature and
/// direct shear:
///   tau = K_W 8 F D / (pi d^3),  K_W = (4C - 1)/(4C - 4) + 0.615/C,  C = D/d (spring index)
/// Coils, solid length and end types (Shigley Table 10-1): total coils N_t = n (plain), n + 1 (plain and
/// ground), n + 2 (squared, or squared and ground); solid length L_s = d (N_t + 1) (plain, squared) or d N_t
/// (ground ends). Surge (first axial natural) frequency with both ends fixed: f = (1/2) sqrt(k / m_a), m_a
/// the mass of the active coils, rho (pi d^2 / 4) (pi D n) (Shigley Eq. 10-25).

#include <optional>

#include "chassis/core/explain.hpp"

namespace chassis::suspension {

enum class CoilEnds {
  kPlain,          ///< "plain"
  kPlainGround,    ///< "plain_ground"
  kSquared,        ///< "squared" (closed)
  kSquaredGround,  ///< "squared_ground" (closed and ground), the usual suspension spring
};

/// Rate of a coil spring, k = G d^4 / (8 n D^3), in N/m.
/// @param shear_modulus   G in Pa, (0, 500e9]; 79.3 GPa for spring steel
/// @param wire_diameter   d in m, (0, 0.1]
/// @param mean_diameter   D in m, (d, 1]
/// @param active_coils    n, (0, 100]
/// @throws chassis::InputError when a parameter is outside its range
double CoilSpringRate(double shear_modulus, double wire_diameter, double mean_diameter, double active_coils);

/// Active coils for a rate, n = G d^4 / (8 k D^3), the inverse of CoilSpringRate.
/// @param rate  k in N/m, (0, 1e8]; the others as CoilSpringRate
/// @throws chassis::InputError when a parameter is outside its range
double ActiveCoilsForRate(double rate, double shear_modulus, double wire_diameter, double mean_diameter);

/// The Wahl factor K_W for a spring index C = D/d, (1, 100]; design practice keeps C in [4, 12].
/// @throws chassis::InputError when C <= 1
double WahlFactor(double spring_index);

struct CoilSpringDesignInput {
  double rate = 0.0;              ///< k in N/m, (0, 1e8]
  double wire_diameter = 0.0;     ///< d in m, (0, 0.1]
  double mean_diameter = 0.0;     ///< D in m, (d, 1]
  double shear_modulus = 79.3e9;  ///< G in Pa, (0, 500e9]
  double density = 7850.0;        ///< rho in kg/m^3 of the wire, (0, 20000]
  CoilEnds ends = CoilEnds::kSquaredGround;
  std::optional<double> free_length;  ///< m, for the force and stress at solid, (solid length, 5]
  std::optional<double> force;        ///< N, a working load whose stress and deflection are wanted, (0, 1e6]
};

struct CoilSpringDesign {
  double active_coils = 0.0;                 ///< n
  double total_coils = 0.0;                  ///< N_t
  double spring_index = 0.0;                 ///< C = D / d
  double wahl_factor = 0.0;                  ///< K_W
  double stress_per_force = 0.0;             ///< tau / F in Pa/N
  double solid_length = 0.0;                 ///< L_s in m
  double active_mass = 0.0;                  ///< m_a in kg
  double surge_frequency = 0.0;              ///< f in Hz
  std::optional<double> force_at_solid;      ///< k (L_0 - L_s) in N, with a free length
  std::optional<double> stress_at_solid;     ///< Pa
  std::optional<double> working_deflection;  ///< F / k in m, with a force
  std::optional<double> working_stress;      ///< Pa
  Explanation explanation;
};

/// The design calculation: coils for the rate, stresses, solid length and surge frequency.
/// @throws chassis::InputError when an input is outside its range or the free length is not above the solid
/// length
CoilSpringDesign DesignCoilSpring(const CoilSpringDesignInput& in);

}  // namespace chassis::suspension
