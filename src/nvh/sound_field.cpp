#include "chassis/nvh/sound_field.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

using detail::CheckPositive;
using detail::CheckRange;

void CheckAirState(const AirState& air) {
  CheckRange("air.temperature", air.temperature, 173.15, 373.15, "K");
  CheckRange("air.pressure", air.pressure, 1e3, 2e5, "Pa");
}

double SpeedOfSound(double temperature) {
  CheckRange("air.temperature", temperature, 173.15, 373.15, "K");
  return std::sqrt(kAirHeatCapacityRatio * kAirGasConstant * temperature);
}

double AirDensity(const AirState& air) {
  CheckAirState(air);
  return air.pressure / (kAirGasConstant * air.temperature);
}

double CharacteristicImpedance(const AirState& air) { return AirDensity(air) * SpeedOfSound(air.temperature); }

double Wavelength(double frequency, double sound_speed) {
  CheckPositive("frequency", frequency, 1e6, "Hz");
  CheckPositive("speed of sound", sound_speed, 2000.0, "m/s");
  return sound_speed / frequency;
}

double Wavenumber(double frequency, double sound_speed) { return 2.0 * kPi / Wavelength(frequency, sound_speed); }

double IntensityFromPressure(double rms_pressure, double impedance) {
  CheckRange("rms pressure", rms_pressure, 0.0, 1e6, "Pa");
  CheckPositive("characteristic impedance", impedance, 1e4, "Pa s/m");
  return rms_pressure * rms_pressure / impedance;
}

double PressureFromIntensity(double intensity, double impedance) {
  CheckRange("intensity", intensity, 0.0, 1e9, "W/m^2");
  CheckPositive("characteristic impedance", impedance, 1e4, "Pa s/m");
  return std::sqrt(intensity * impedance);
}

SphericalWaveField PointSourceField(double frequency, double distance, double sound_speed) {
  CheckPositive("distance", distance, 1e5, "m");
  SphericalWaveField f;
  f.kr = Wavenumber(frequency, sound_speed) * distance;
  f.impedance_ratio = f.kr / std::hypot(1.0, f.kr);
  f.phase = std::atan(1.0 / f.kr);
  f.velocity_excess_db = -20.0 * std::log10(f.impedance_ratio);
  f.far_field = f.kr >= 2.0 * kPi;
  return f;
}

}  // namespace chassis::nvh
