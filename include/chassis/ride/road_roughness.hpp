#pragma once
/// @file
/// Road surface roughness as a displacement power spectral density (book section 3.12.1): the ISO 8608 classes A-H,
/// the book's power law S(n) = kappa n^-2.5 (Eq. 3.72), and the conversion between the spatial PSD (per cycle/m)
/// and the temporal PSD seen by a vehicle at a speed (per Hz).
///
/// Conventions: n is the spatial frequency in cycles/m (wavelength 1/n), f = n v the temporal frequency in Hz at
/// speed v. PSDs are one-sided: the variance of the elevation is the integral of G_d(n) dn over n > 0. G_d(n) is in
/// m^3 (m^2 per cycle/m), G_d(f) in m^2/Hz.

#include <array>
#include <string>
#include <string_view>

#include "chassis/core/explain.hpp"

namespace chassis::ride {

/// ISO 8608:2016 road classes, from very good (A) to very poor (H).
enum class RoadClass { kA, kB, kC, kD, kE, kF, kG, kH };

/// The reference spatial frequency of ISO 8608, n0 = 0.1 cycles/m (a 10 m wavelength).
inline constexpr double kIsoReferenceSpatialFrequency = 0.1;

/// The ISO 8608 waviness (exponent) of the class spectra, w = 2.
inline constexpr double kIsoWaviness = 2.0;

/// The spatial frequency band in which ISO 8608 classifies roads, 0.011 <= n <= 2.83 cycles/m (wavelengths of
/// about 91 m down to 0.35 m).
inline constexpr double kIsoBandLow = 0.011;
inline constexpr double kIsoBandHigh = 2.83;

/// One ISO 8608 class: its degree of roughness G_d(n0) in m^3 at n0 = 0.1 cycles/m.
struct RoadClassLimits {
  RoadClass road_class;
  char letter;           ///< 'A'..'H'
  double lower;          ///< m^3, lower class limit (0 for class A)
  double geometric_mean; ///< m^3, the class's representative value
  double upper;          ///< m^3, upper class limit (infinity for class H)
};

/// The ISO 8608 (1995 and 2016 editions) classification of G_d(n0), in 10^-6 m^3: class A 16 (upper limit 32),
/// B 64 (32-128), C 256 (128-512), D 1024 (512-2048), E 4096 (2048-8192), F 16384 (8192-32768),
/// G 65536 (32768-131072), H 262144 (above 131072). Each class spans a factor of 4; the limits are the geometric
/// means of neighbouring class values.
const std::array<RoadClassLimits, 8>& RoadClassTable();

/// The limits of one class.
const RoadClassLimits& Limits(RoadClass c);

/// "A".."H".
std::string RoadClassName(RoadClass c);

/// Parses a class letter, "A".."H" (case-insensitive, optionally "ISO C" or "class C").
/// @throws chassis::InputError naming the classes there are, e.g. "unknown road class 'Q': give one of A, B, ... H"
RoadClass ParseRoadClass(std::string_view text);

/// The class whose limits contain G_d(n0): lower <= G_d(n0) < upper.
/// @param gd_n0  degree of roughness in m^3, > 0 and finite
/// @throws chassis::InputError when gd_n0 is not positive and finite
RoadClass ClassifyRoughness(double gd_n0);

/// A power-law road spectrum G_d(n) = G_d(n0) (n / n0)^-w. The ISO 8608 classes use w = 2; the book's Eq. 3.72,
/// S(n) = kappa n^-2.5, is the case w = 2.5 with G_d(n0) = kappa n0^-2.5.
struct RoadSpectrum {
  double gd_n0 = 256e-6;                          ///< m^3 at n0, > 0 (default: ISO class C)
  double n0 = kIsoReferenceSpatialFrequency;      ///< cycles/m, > 0
  double waviness = kIsoWaviness;                 ///< w, dimensionless, in [0.5, 5]
};

/// The ISO 8608 spectrum of a class at its geometric-mean roughness, w = 2.
RoadSpectrum IsoRoadSpectrum(RoadClass c);

/// The book's road spectrum S(n) = kappa n^-2.5 (Eq. 3.72).
/// @param kappa  roughness coefficient in m^3 (cycles/m)^2.5, i.e. S in m^3 at n = 1 cycle/m; > 0 and finite.
///               The ISO class C mean corresponds to kappa = 256e-6 * 0.1^2.5 = 8.1e-7.
/// @throws chassis::InputError when kappa is not positive and finite
RoadSpectrum BookRoadSpectrum(double kappa);

/// Checks a spectrum's fields.
/// @throws chassis::InputError naming the field and its allowed range
void CheckRoadSpectrum(const RoadSpectrum& s);

/// Spatial displacement PSD G_d(n) = G_d(n0) (n/n0)^-w in m^3.
/// @param n  spatial frequency in cycles/m, > 0
double SpatialPsd(const RoadSpectrum& s, double n);

/// Temporal displacement PSD at speed v: G_d(f) = G_d(n) / v with n = f / v, in m^2/Hz (the same variance spread
/// over f = n v, so G_d(f) df = G_d(n) dn).
/// @param f      temporal frequency in Hz, > 0
/// @param speed  v in m/s, > 0
/// @throws chassis::InputError when the speed is not positive (a spectral analysis needs motion)
double TemporalPsd(const RoadSpectrum& s, double f, double speed);

/// Variance of the elevation in the band n1..n2, the integral of G_d(n) dn (closed form of the power law),
/// in m^2. Its square root is the r.m.s. elevation.
/// @param n1, n2  band limits in cycles/m, 0 < n1 < n2
/// @throws chassis::InputError on an empty or non-positive band
double ElevationVariance(const RoadSpectrum& s, double n1, double n2);

/// Records the spectrum of a class (or a power law) and its r.m.s. elevation in the ISO band in a calculation note.
void ExplainRoadSpectrum(const RoadSpectrum& s, double speed, Explanation& explain);

}  // namespace chassis::ride
