#pragma once
/// @file
/// Plane and spherical sound waves in air (book section 5.2): the speed of sound and the characteristic impedance
/// rho c from temperature and static pressure, wavelength and wavenumber, intensity from pressure, and the near and
/// far field of a point source. Air is a dry ideal gas: c = sqrt(gamma R T) with gamma = 1.4 and the specific gas
/// constant R = 287.05 J/(kg K); rho = p_s / (R T). The speed of sound does not depend on the static pressure; rho c
/// does. At 20 degC and 101.325 kPa: c = 343.2 m/s, rho = 1.204 kg/m^3, rho c = 413.3 Pa s/m.

namespace chassis::nvh {

/// Reference quantities of the decibel scales (book section 5.2.6; ISO 1683): p_ref = 20 uPa, I_ref = 1e-12 W/m^2,
/// W_ref = 1e-12 W.
inline constexpr double kReferencePressure = 20e-6;
inline constexpr double kReferenceIntensity = 1e-12;
inline constexpr double kReferencePower = 1e-12;
/// Ratio of specific heats of dry air.
inline constexpr double kAirHeatCapacityRatio = 1.4;
/// Specific gas constant of dry air in J/(kg K) (molar gas constant 8.314463 over molar mass 28.9647 g/mol).
inline constexpr double kAirGasConstant = 287.05;
/// 0 degC in K.
inline constexpr double kZeroCelsius = 273.15;

/// The state of the air a wave travels in.
struct AirState {
  double temperature = 293.15;  ///< K, in [173.15, 373.15] (-100 to 100 degC)
  double pressure = 101325.0;   ///< static pressure in Pa, in [1e3, 2e5]
};

/// @throws chassis::InputError naming the field, its value and the allowed range
void CheckAirState(const AirState& air);

/// Speed of sound c = sqrt(gamma R T) in m/s.
/// @param temperature  T in K, in [173.15, 373.15]
/// @throws chassis::InputError when T is out of range
double SpeedOfSound(double temperature);

/// Density of dry air rho = p_s / (R T) in kg/m^3.
double AirDensity(const AirState& air);

/// Characteristic impedance of air rho c in Pa s/m (rayl): the ratio of pressure to particle velocity in a plane
/// wave (book section 5.2.3).
double CharacteristicImpedance(const AirState& air);

/// Wavelength lambda = c / f in m.
/// @param frequency    f in Hz, in (0, 1e6]
/// @param sound_speed  c in m/s, in (0, 2000]
double Wavelength(double frequency, double sound_speed);

/// Wavenumber k = 2 pi f / c in rad/m.
double Wavenumber(double frequency, double sound_speed);

/// Intensity of a plane wave, or of a spherical wave at any distance from a point source,
/// I = p_rms^2 / (rho c) in W/m^2.
/// @param rms_pressure  p_rms in Pa, in [0, 1e6]
/// @param impedance     rho c in Pa s/m, in (0, 1e4]
double IntensityFromPressure(double rms_pressure, double impedance);

/// The inverse, p_rms = sqrt(I rho c) in Pa.
/// @param intensity  I in W/m^2, in [0, 1e9]
double PressureFromIntensity(double intensity, double impedance);

/// The field of a point source (monopole) at distance r: the specific acoustic impedance
///   z / (rho c) = j k r / (1 + j k r),
/// so that the particle velocity exceeds the plane-wave value p / (rho c) by sqrt(1 + 1/(k r)^2) and leads the
/// pressure by atan(1 / (k r)). The intensity is p_rms^2 / (rho c) at every r; in the near field (k r < 1) the
/// particle velocity, and with it a velocity-based estimate of intensity, is dominated by the reactive part.
struct SphericalWaveField {
  double kr = 0.0;                   ///< k r, dimensionless
  double impedance_ratio = 0.0;      ///< |z| / (rho c) = k r / sqrt(1 + (k r)^2), in (0, 1)
  double phase = 0.0;                ///< phase of u ahead of p in rad, atan(1 / (k r)), in (0, pi/2)
  double velocity_excess_db = 0.0;   ///< 20 log10(|u| rho c / |p|), >= 0 dB
  bool far_field = false;            ///< k r >= 2 pi (r at least one wavelength: excess below 0.11 dB)
};

/// The near/far field of a point source.
/// @param frequency    f in Hz, in (0, 1e6]
/// @param distance     r in m, in (0, 1e5]
/// @param sound_speed  c in m/s, in (0, 2000]
/// @throws chassis::InputError when a parameter is out of range
SphericalWaveField PointSourceField(double frequency, double distance, double sound_speed);

}  // namespace chassis::nvh
