#pragma once
/// @file
/// Noise control by barriers and absorption (book section 5.5). Transmission loss TL = 10 log10(1 / tau) of a
/// limp panel of surface mass m (kg/m^2) by the mass law, with the actual rho c of the air:
///   normal incidence  TL0 = 10 log10(1 + (pi f m / (rho c))^2)   (about 20 log10(f m) - 42.3 dB at 413 rayl)
///   field incidence   TLf = TL0 - 5 dB                           (incidence 0..78 deg; Beranek and Ver, Noise and
///                                                                 Vibration Control Engineering, 1992, ch. 9)
/// i.e. 6 dB more per doubling of mass or frequency. A stiff panel departs from it at the critical (coincidence)
/// frequency, where the bending wave speed equals the speed of sound:
///   f_c = c^2 / (2 pi) sqrt(m / B),  B = E h^3 / (12 (1 - nu^2))    (1 mm of steel: 12.4 kHz)
/// and a double wall (two leaves m1, m2, an air gap d) has its mass-air-mass resonance at
///   f0 = 1/(2 pi) sqrt(rho c^2 (m1 + m2) / (d m1 m2))               (about 60 sqrt((m1 + m2)/(d m1 m2)) Hz)
/// below which it is no better than one leaf of m1 + m2. A composite wall transmits the area-weighted mean of its
/// parts' transmission coefficients, tau = sum S_i tau_i / sum S_i, so that a leak (tau = 1) of a small fraction of
/// the area caps its TL at about -10 log10(fraction). The noise reduction coefficient NRC is the mean of the
/// absorption coefficients at 250, 500, 1000 and 2000 Hz, rounded to the nearest 0.05 (ASTM C423).

#include <vector>

namespace chassis::nvh {

/// Mass-law transmission loss at normal incidence in dB.
/// @param surface_mass  m in kg/m^2, in (0, 1e4]
/// @param frequency     f in Hz, in (0, 1e6]
/// @param impedance     rho c in Pa s/m, in (0, 1e4]
/// @throws chassis::InputError when a parameter is out of range
double MassLawNormal(double surface_mass, double frequency, double impedance);

/// Field-incidence mass law, TL0 - 5 dB (clipped at 0 dB).
double MassLawField(double surface_mass, double frequency, double impedance);

/// A homogeneous plate.
struct Plate {
  double thickness = 1e-3;       ///< h in m, in (0, 1]
  double density = 7850.0;       ///< kg/m^3, in (0, 3e4]
  double youngs_modulus = 210e9; ///< E in Pa, in (0, 1e12]
  double poisson_ratio = 0.3;    ///< nu, in [0, 0.5)
};

/// Critical frequency f_c in Hz.
/// @param sound_speed  c in m/s, in (0, 2000]
double CriticalFrequency(const Plate& plate, double sound_speed);

/// Coincidence frequency at incidence angle theta (from the normal): f_c / sin^2 theta, in Hz.
/// @param angle  theta in rad, in (0, pi/2]
double CoincidenceFrequency(const Plate& plate, double sound_speed, double angle);

/// Mass-air-mass resonance of a double wall in Hz.
/// @param m1, m2     leaf surface masses in kg/m^2, each in (0, 1e4]
/// @param gap        air gap d in m, in (0, 10]
/// @param density    rho of the air in kg/m^3, in (0, 100]
/// @param sound_speed  c in m/s
double MassAirMassResonance(double m1, double m2, double gap, double density, double sound_speed);

/// One part of a composite wall.
struct WallElement {
  double area = 1.0;               ///< S_i in m^2, in (0, 1e6]
  double transmission_loss = 30.0; ///< TL_i in dB, in [0, 200]; 0 for an open leak
};

/// Composite transmission loss -10 log10(sum S_i tau_i / sum S_i) in dB.
/// @throws chassis::InputError on an empty list or an element out of range
double CompositeTransmissionLoss(const std::vector<WallElement>& elements);

/// Noise reduction coefficient from the absorption coefficients at 250, 500, 1000 and 2000 Hz (each in [0, 1.2]:
/// reverberation-room values may exceed 1), rounded to the nearest 0.05.
double NoiseReductionCoefficient(double a250, double a500, double a1000, double a2000);

}  // namespace chassis::nvh
