#include "chassis/ride/road_roughness.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {
namespace {

constexpr double kMicro = 1e-6;  // the table is in 10^-6 m^3
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> ClassNames() {
  std::vector<std::string> names;
  for (const auto& c : RoadClassTable()) names.emplace_back(1, c.letter);
  return names;
}

}  // namespace

const std::array<RoadClassLimits, 8>& RoadClassTable() {
  static const std::array<RoadClassLimits, 8> table = {{
      {RoadClass::kA, 'A', 0.0, 16 * kMicro, 32 * kMicro},
      {RoadClass::kB, 'B', 32 * kMicro, 64 * kMicro, 128 * kMicro},
      {RoadClass::kC, 'C', 128 * kMicro, 256 * kMicro, 512 * kMicro},
      {RoadClass::kD, 'D', 512 * kMicro, 1024 * kMicro, 2048 * kMicro},
      {RoadClass::kE, 'E', 2048 * kMicro, 4096 * kMicro, 8192 * kMicro},
      {RoadClass::kF, 'F', 8192 * kMicro, 16384 * kMicro, 32768 * kMicro},
      {RoadClass::kG, 'G', 32768 * kMicro, 65536 * kMicro, 131072 * kMicro},
      {RoadClass::kH, 'H', 131072 * kMicro, 262144 * kMicro, kInf},
  }};
  return table;
}

const RoadClassLimits& Limits(RoadClass c) { return RoadClassTable()[static_cast<std::size_t>(c)]; }

std::string RoadClassName(RoadClass c) { return std::string(1, Limits(c).letter); }

RoadClass ParseRoadClass(std::string_view text) {
  std::string word;
  for (char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch))) word += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (const char* prefix : {"ISO8608", "ISO", "CLASS"})
    if (word.rfind(prefix, 0) == 0 && word.size() > std::string_view(prefix).size())
      word = word.substr(std::string_view(prefix).size());
  if (word.size() == 1)
    for (const auto& c : RoadClassTable())
      if (c.letter == word[0]) return c.road_class;
  throw InputError("unknown road class '" + std::string(text) + "': give an ISO 8608 class, one of " +
                   text::Join(ClassNames()));
}

RoadClass ClassifyRoughness(double gd_n0) {
  if (!(gd_n0 > 0.0) || !std::isfinite(gd_n0))
    throw InputError("degree of roughness G_d(n0) = " + text::FormatNumber(gd_n0) +
                     " m^3 must be positive and finite");
  for (const auto& c : RoadClassTable())
    if (gd_n0 < c.upper) return c.road_class;
  return RoadClass::kH;
}

RoadSpectrum IsoRoadSpectrum(RoadClass c) {
  return RoadSpectrum{Limits(c).geometric_mean, kIsoReferenceSpatialFrequency, kIsoWaviness};
}

RoadSpectrum BookRoadSpectrum(double kappa) {
  if (!(kappa > 0.0) || !std::isfinite(kappa))
    throw InputError("road roughness coefficient kappa = " + text::FormatNumber(kappa) +
                     " must be positive and finite (book Eq. 3.72, S(n) = kappa n^-2.5)");
  // S(n0) = kappa n0^-2.5 at the ISO reference frequency, so the same curve is written in the ISO form.
  return RoadSpectrum{kappa * std::pow(kIsoReferenceSpatialFrequency, -2.5), kIsoReferenceSpatialFrequency, 2.5};
}

void CheckRoadSpectrum(const RoadSpectrum& s) {
  if (!(s.gd_n0 > 0.0) || !std::isfinite(s.gd_n0) || s.gd_n0 > 1.0)
    throw InputError("road spectrum G_d(n0) = " + text::FormatNumber(s.gd_n0) + " m^3 is outside (0, 1] m^3");
  if (!(s.n0 > 0.0) || !std::isfinite(s.n0) || s.n0 > 100.0)
    throw InputError("road spectrum reference frequency n0 = " + text::FormatNumber(s.n0) +
                     " cycles/m is outside (0, 100] cycles/m");
  if (!(s.waviness >= 0.5 && s.waviness <= 5.0))
    throw InputError("road spectrum waviness w = " + text::FormatNumber(s.waviness) + " is outside [0.5, 5]");
}

double SpatialPsd(const RoadSpectrum& s, double n) {
  if (!(n > 0.0) || !std::isfinite(n))
    throw InputError("spatial frequency " + text::FormatNumber(n) + " cycles/m must be > 0");
  return s.gd_n0 * std::pow(n / s.n0, -s.waviness);
}

double TemporalPsd(const RoadSpectrum& s, double f, double speed) {
  if (!(speed > 0.0) || !std::isfinite(speed))
    throw InputError("speed " + ShownText(speed, units::Dimension::kSpeed, "km/h") +
                     ": a spectral analysis of road excitation needs a speed > 0");
  if (!(f > 0.0) || !std::isfinite(f)) throw InputError("frequency " + text::FormatNumber(f) + " Hz must be > 0");
  return SpatialPsd(s, f / speed) / speed;
}

double ElevationVariance(const RoadSpectrum& s, double n1, double n2) {
  if (!(n1 > 0.0) || !(n2 > n1) || !std::isfinite(n2))
    throw InputError("spatial frequency band [" + text::FormatNumber(n1) + ", " + text::FormatNumber(n2) +
                     "] cycles/m must satisfy 0 < n1 < n2");
  // Integral of G0 (n/n0)^-w: G0 n0^w [n^(1-w) / (1-w)] between the limits; w = 1 is the logarithm.
  const double w = s.waviness;
  if (std::abs(w - 1.0) < 1e-12) return s.gd_n0 * s.n0 * std::log(n2 / n1);
  return s.gd_n0 * std::pow(s.n0, w) * (std::pow(n2, 1.0 - w) - std::pow(n1, 1.0 - w)) / (1.0 - w);
}

void ExplainRoadSpectrum(const RoadSpectrum& s, double speed, Explanation& explain) {
  explain.Section("Road roughness");
  const RoadClass c = ClassifyRoughness(s.gd_n0);
  const RoadClassLimits& lim = Limits(c);
  explain.Add({"Displacement PSD of the road", "ISO 8608; book Eq. 3.72 for w = 2.5", "G_d(n) = G_d(n0) (n / n0)^-w",
               {{"n0", s.n0, "cycles/m"}, {"w", s.waviness, ""}}, {"G_d(n0)", s.gd_n0 * 1e6, "1e-6 m^3"},
               "ISO 8608 class " + RoadClassName(c) + " (limits " + text::FormatNumber(lim.lower * 1e6) + " to " +
                   (std::isfinite(lim.upper) ? text::FormatNumber(lim.upper * 1e6) : std::string("infinity")) +
                   " 1e-6 m^3)"});
  const double var = ElevationVariance(s, kIsoBandLow, kIsoBandHigh);
  explain.Add({"R.m.s. elevation in the ISO band", "closed-form integral of the power law",
               "sigma_z^2 = integral of G_d(n) dn from n1 to n2",
               {{"n1", kIsoBandLow, "cycles/m"}, {"n2", kIsoBandHigh, "cycles/m"}},
               {"sigma_z", std::sqrt(var) * 1e3, "mm"}, ""});
  if (speed > 0.0)
    explain.Add({"Temporal PSD at the vehicle speed",
                 "f = n v, G_d(f) df = G_d(n) dn",
                 "G_d(f) = G_d(f / v) / v",
                 {Shown("v", speed, units::Dimension::kSpeed, "km/h"), {"f at n0", s.n0 * speed, "Hz"}},
                 {"G_d(f at n0)", TemporalPsd(s, s.n0 * speed, speed) * 1e6, "1e-6 m^2/Hz"},
                 ""});
}

}  // namespace chassis::ride
