#pragma once
/// @file
/// Random road profiles of a given spectrum by spectral synthesis (harmonic superposition, e.g.
/// Cebon, Handbook of Vehicle-Road Interaction, 1999, ch. 2): the elevation is a sum of harmonics at the frequencies
/// n_k = k / (N dx) of the profile,
///   z(x) = sum_k A_k cos(2 pi n_k x + phi_k),   A_k = sqrt(2 G_d(n_k) dn),   dn = 1 / (N dx),
/// with independent phases phi_k uniform in [0, 2 pi), evaluated with one FFTW inverse real transform. The variance
/// of the profile is sum G_d(n_k) dn, the discrete form of the integral of the PSD over the band. With
/// `random_amplitudes` the A_k are Rayleigh-distributed instead (a Gaussian process, whose periodogram scatters as
/// chi-square with 2 degrees of freedom). The profile is periodic over N dx.
///
/// Left and right tracks: the right track is built from the left one and an independent one with the same PSD,
///   Z_R(n) = rho(n) Z_L(n) + sqrt(1 - rho(n)^2) Z_I(n),
/// so that both have the PSD G_d and the cross-spectrum is rho(n) G_d(n). For an isotropic surface with w = 2
/// (Robson, J. Sound Vib. 66, 1979; Cebon 1999 ch. 2) rho(n) = nu K_1(nu), nu = 2 pi n B, with B the track width and K_1 the
/// modified Bessel function of the second kind: long waves are common to both tracks, short waves independent.

#include <cstdint>

#include "chassis/ride/road_profile.hpp"
#include "chassis/ride/road_roughness.hpp"

namespace chassis::ride {

struct SynthesisOptions {
  double length = 1000.0;       ///< m of road, > 0 (rounded up to an even number of samples)
  double spacing = 0.05;        ///< m between samples, > 0; the band must lie below 1 / (2 spacing)
  double n_min = kIsoBandLow;   ///< cycles/m, lowest spatial frequency synthesised, > 0
  double n_max = kIsoBandHigh;  ///< cycles/m, highest, > n_min and <= 1 / (2 spacing)
  std::uint64_t seed = 1;       ///< the same seed gives the same profile (std::mt19937_64)
  bool random_amplitudes = false;  ///< Rayleigh amplitudes (Gaussian process) instead of exact ones
};

/// Checks the options.
/// @throws chassis::InputError naming the field and its allowed range
void CheckSynthesisOptions(const SynthesisOptions& o);

/// A random profile with the spectrum `s` in the band [n_min, n_max]; N + 1 samples with the last equal to the first
/// (one period), starting at x = 0.
/// @throws chassis::InputError from CheckRoadSpectrum and CheckSynthesisOptions
RoadProfile GenerateProfile(const RoadSpectrum& s, const SynthesisOptions& o);

/// The variance the synthesis puts into the band: sum of G_d(n_k) dn over the harmonics used, in m^2. With exact
/// amplitudes this is the variance of the profile (Parseval), to rounding.
double SynthesisVariance(const RoadSpectrum& s, const SynthesisOptions& o);

/// How the two wheel tracks are related.
enum class TrackCoherence {
  kIsotropic,    ///< rho(n) = nu K_1(nu), nu = 2 pi n B (isotropic surface, w = 2)
  kIdentical,    ///< rho = 1: both tracks the same (pure heave input)
  kIndependent,  ///< rho = 0: uncorrelated tracks
};

/// The coherency rho(n) = G_LR(n) / G_d(n) of the isotropic model, nu K_1(nu) with nu = 2 pi n B; 1 at n = 0.
/// @param n            cycles/m, >= 0
/// @param track_width  B in m, >= 0
double IsotropicCoherency(double n, double track_width);

struct TwoTrackProfile {
  RoadProfile left;
  RoadProfile right;
  double track_width = 0.0;  ///< m
};

/// Left and right tracks with the spectrum `s` and the chosen coherence; the left track equals GenerateProfile(s, o).
/// @param track_width  B in m, in (0, 5]
/// @throws chassis::InputError on bad options or track width
TwoTrackProfile GenerateTwoTracks(const RoadSpectrum& s, double track_width, const SynthesisOptions& o,
                                  TrackCoherence coherence = TrackCoherence::kIsotropic);

}  // namespace chassis::ride
