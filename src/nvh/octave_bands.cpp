#include "chassis/nvh/octave_bands.hpp"

#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

double OctaveRatio() { return std::pow(10.0, 0.3); }

namespace {

void CheckFraction(int b) {
  if (b < 1 || b > 24)
    throw InputError("bands per octave = " + std::to_string(b) + " is outside the allowed range [1, 24] (1: octaves, 3: "
                     "third octaves)");
}

// The exponent of G of band x: x/b for odd b, (2x + 1)/(2b) for even b.
double Exponent(int b, int x) { return b % 2 == 1 ? static_cast<double>(x) / b : (2.0 * x + 1.0) / (2.0 * b); }

double Nominal(int b, int x, double mid) {
  static const double kR10[] = {1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0};
  if (b == 1 || b == 3) {
    const int third = b == 1 ? 3 * x : x;  // index on the third-octave series: fm = 1000 10^(third/10)
    const int decade = third >= 0 ? third / 10 : -((-third + 9) / 10);
    const int m = third - 10 * decade;
    return kR10[m] * std::pow(10.0, 3 + decade);
  }
  // Other fractions: three significant digits of the exact value (IEC 61260-1 Annex E rounds so for b > 3).
  const double scale = std::pow(10.0, std::floor(std::log10(mid)) - 2);
  return std::round(mid / scale) * scale;
}

}  // namespace

OctaveBand FractionalOctaveBand(int b, int x) {
  CheckFraction(b);
  const double g = OctaveRatio();
  OctaveBand band;
  band.index = x;
  band.mid = 1000.0 * std::pow(g, Exponent(b, x));
  band.lower = band.mid * std::pow(g, -1.0 / (2.0 * b));
  band.upper = band.mid * std::pow(g, 1.0 / (2.0 * b));
  band.nominal = Nominal(b, x, band.mid);
  return band;
}

std::vector<OctaveBand> FractionalOctaveBands(int b, double lowest, double highest) {
  CheckFraction(b);
  detail::CheckPositive("lowest band frequency", lowest, 1e6, "Hz");
  detail::CheckRange("highest band frequency", highest, lowest, 1e6, "Hz");
  const double g = OctaveRatio();
  const double half = std::pow(g, 1.0 / (2.0 * b));
  // Band indices from the logarithm: fm = 1000 G^e, e = x/b (or (2x+1)/(2b)).
  const double to_x = b / std::log(g);
  const int first = static_cast<int>(std::floor(std::log(lowest / half / 1000.0) * to_x)) - 1;
  const int last = static_cast<int>(std::ceil(std::log(highest * half / 1000.0) * to_x)) + 1;
  if (last - first > 400)
    throw InputError("band range " + text::FormatNumber(lowest) + " Hz .. " + text::FormatNumber(highest) +
                     " Hz at 1/" + std::to_string(b) + " octave has more than 400 bands");
  std::vector<OctaveBand> bands;
  for (int x = first; x <= last; ++x) {
    const OctaveBand band = FractionalOctaveBand(b, x);
    if (band.mid >= lowest / half * (1.0 - 1e-9) && band.mid <= highest * half * (1.0 + 1e-9)) bands.push_back(band);
  }
  return bands;
}

std::vector<MaskPoint> ClassOneMask(int b) {
  CheckFraction(b);
  const double g = OctaveRatio();
  // Octave-filter breakpoints G^(k/8) (k = 0..4) and G^1..G^4, with their class 1 limits.
  const double exponents[] = {0.0, 0.125, 0.25, 0.375, 0.5, 1.0, 2.0, 3.0, 4.0};
  const double min_att[] = {-0.3, -0.3, -0.3, -0.3, 2.0, 17.5, 42.0, 61.0, 70.0};
  const double max_att[] = {0.3, 0.4, 0.6, 1.3, 5.0, 1e9, 1e9, 1e9, 1e9};
  const double scale = (std::pow(g, 1.0 / (2.0 * b)) - 1.0) / (std::sqrt(g) - 1.0);
  std::vector<MaskPoint> upper;
  for (int k = 0; k < 9; ++k) {
    const double omega1 = std::pow(g, exponents[k]);
    upper.push_back({1.0 + scale * (omega1 - 1.0), min_att[k], max_att[k]});
  }
  std::vector<MaskPoint> mask;
  for (int k = 8; k >= 1; --k) mask.push_back({1.0 / upper[k].omega, upper[k].min_attenuation, upper[k].max_attenuation});
  mask.insert(mask.end(), upper.begin(), upper.end());
  return mask;
}

}  // namespace chassis::nvh
