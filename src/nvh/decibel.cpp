#include "chassis/nvh/decibel.hpp"

#include <cmath>
#include <complex>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/sound_field.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

using detail::CheckPositive;
using detail::CheckRange;

namespace {

constexpr double kMinLevel = -100.0;
constexpr double kMaxLevel = 250.0;
constexpr double kPlaneWaveImpedance = kReferencePressure * kReferencePressure / kReferenceIntensity;  // 400

void CheckLevel(const char* name, double level) { CheckRange(name, level, kMinLevel, kMaxLevel, "dB"); }

// 10 log10 of an energy sum; a sum below the floor's energy is the floor.
double EnergyToLevel(double energy) {
  const double floor = std::pow(10.0, kMinLevel / 10.0);
  return 10.0 * std::log10(energy > floor ? energy : floor);
}

}  // namespace

double PressureLevel(double rms_pressure) {
  CheckPositive("rms pressure", rms_pressure, 1e6, "Pa");
  return 20.0 * std::log10(rms_pressure / kReferencePressure);
}

double PressureFromLevel(double level) {
  CheckLevel("sound pressure level", level);
  return kReferencePressure * std::pow(10.0, level / 20.0);
}

double IntensityLevel(double intensity) {
  CheckPositive("intensity", intensity, 1e12, "W/m^2");
  return 10.0 * std::log10(intensity / kReferenceIntensity);
}

double PowerLevel(double power) {
  CheckPositive("sound power", power, 1e12, "W");
  return 10.0 * std::log10(power / kReferencePower);
}

double PowerFromLevel(double level) {
  CheckLevel("sound power level", level);
  return kReferencePower * std::pow(10.0, level / 10.0);
}

double IntensityMinusPressureLevel(double impedance) {
  CheckPositive("characteristic impedance", impedance, 1e4, "Pa s/m");
  return 10.0 * std::log10(kPlaneWaveImpedance / impedance);
}

double AddLevels(const std::vector<double>& levels) {
  if (levels.empty()) throw InputError("adding levels: give at least one level");
  double energy = 0.0;
  for (double l : levels) {
    CheckLevel("level", l);
    energy += std::pow(10.0, l / 10.0);
  }
  return EnergyToLevel(energy);
}

double AddCoherent(const std::vector<Tone>& tones) {
  if (tones.empty()) throw InputError("adding tones: give at least one tone");
  std::complex<double> sum = 0.0;
  for (const Tone& t : tones) {
    CheckLevel("tone level", t.level);
    if (!std::isfinite(t.phase)) throw InputError("tone phase is not a number");
    sum += std::polar(std::pow(10.0, t.level / 20.0), t.phase);
  }
  return EnergyToLevel(std::norm(sum));
}

BackgroundCorrection SubtractBackground(double total, double background) {
  CheckLevel("total level", total);
  CheckLevel("background level", background);
  if (!(background < total))
    throw InputError("background level " + text::FormatNumber(background) + " dB is not below the total level " +
                     text::FormatNumber(total) + " dB: nothing is left of the source");
  BackgroundCorrection c;
  c.difference = total - background;
  // Ls = Lt + 10 log10(1 - 10^(-d/10)), in the form that keeps its digits for a large difference d.
  c.correction = -10.0 * std::log10(-std::expm1(-c.difference * std::log(10.0) / 10.0));
  c.source_level = total - c.correction;
  c.valid = c.difference >= 6.0;
  return c;
}

double AverageLevel(const std::vector<double>& levels) {
  if (levels.empty()) throw InputError("averaging levels: give at least one level");
  return AddLevels(levels) - 10.0 * std::log10(static_cast<double>(levels.size()));
}

double InverseSquareLaw(double level, double r1, double r2) {
  CheckLevel("level", level);
  CheckPositive("distance r1", r1, 1e5, "m");
  CheckPositive("distance r2", r2, 1e5, "m");
  return level - 20.0 * std::log10(r2 / r1);
}

double DirectivityIndex(double q) {
  CheckRange("directivity factor Q", q, 1.0, 100.0, "");
  return 10.0 * std::log10(q);
}

double PowerLevelFromPressureLevel(double pressure_level, double distance, double q, double impedance) {
  CheckLevel("sound pressure level", pressure_level);
  CheckPositive("distance", distance, 1e5, "m");
  return pressure_level + 10.0 * std::log10(4.0 * kPi * distance * distance) - DirectivityIndex(q) +
         IntensityMinusPressureLevel(impedance);
}

double PressureLevelFromPowerLevel(double power_level, double distance, double q, double impedance) {
  CheckLevel("sound power level", power_level);
  CheckPositive("distance", distance, 1e5, "m");
  return power_level - 10.0 * std::log10(4.0 * kPi * distance * distance) + DirectivityIndex(q) -
         IntensityMinusPressureLevel(impedance);
}

double EquivalentLevel(const std::vector<double>& levels, const std::vector<double>& durations) {
  if (levels.empty() || levels.size() != durations.size())
    throw InputError("equivalent level: give one duration per level (" + std::to_string(levels.size()) +
                     " levels, " + std::to_string(durations.size()) + " durations)");
  double energy = 0.0, total = 0.0;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    CheckLevel("level", levels[i]);
    CheckRange("duration", durations[i], 0.0, 1e9, "s");
    energy += durations[i] * std::pow(10.0, levels[i] / 10.0);
    total += durations[i];
  }
  if (!(total > 0.0)) throw InputError("equivalent level: the durations add up to 0 s");
  return EnergyToLevel(energy / total);
}

double SoundExposureLevel(double equivalent_level, double duration) {
  CheckLevel("equivalent level", equivalent_level);
  CheckPositive("duration", duration, 1e7, "s");
  return equivalent_level + 10.0 * std::log10(duration);
}

}  // namespace chassis::nvh
