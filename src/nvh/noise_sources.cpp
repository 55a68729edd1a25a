#include "chassis/nvh/noise_sources.hpp"

#include <algorithm>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

double FiringFrequency(int cylinders, double speed, int strokes) {
  if (cylinders < 1 || cylinders > 32)
    throw InputError("cylinders = " + std::to_string(cylinders) + " is outside the allowed range [1, 32]");
  if (strokes != 2 && strokes != 4) throw InputError("strokes = " + std::to_string(strokes) + ": give 2 or 4");
  detail::CheckPositive("engine speed", speed, 2000.0, "rad/s");
  const double revs = speed / (2.0 * kPi);
  return cylinders * revs * (strokes == 4 ? 0.5 : 1.0);
}

double EngineOrderFrequency(double order, double speed) {
  detail::CheckPositive("engine order", order, 100.0, "");
  detail::CheckPositive("engine speed", speed, 2000.0, "rad/s");
  return order * speed / (2.0 * kPi);
}

std::vector<double> GearMeshFrequencies(int teeth, double shaft_speed, int harmonics, int sidebands) {
  if (teeth < 1 || teeth > 1000)
    throw InputError("teeth = " + std::to_string(teeth) + " is outside the allowed range [1, 1000]");
  if (harmonics < 1 || harmonics > 20)
    throw InputError("harmonics = " + std::to_string(harmonics) + " is outside the allowed range [1, 20]");
  if (sidebands < 0 || sidebands > 10)
    throw InputError("sidebands = " + std::to_string(sidebands) + " is outside the allowed range [0, 10]");
  detail::CheckPositive("shaft speed", shaft_speed, 1e4, "rad/s");
  const double shaft = shaft_speed / (2.0 * kPi), mesh = teeth * shaft;
  std::vector<double> f;
  for (int h = 1; h <= harmonics; ++h)
    for (int k = -sidebands; k <= sidebands; ++k)
      if (h * mesh + k * shaft > 0.0) f.push_back(h * mesh + k * shaft);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

double SpeechInterferenceLevel(double l500, double l1000, double l2000, double l4000) {
  for (const double l : {l500, l1000, l2000, l4000}) detail::CheckRange("octave-band level", l, -100.0, 250.0, "dB");
  return (l500 + l1000 + l2000 + l4000) / 4.0;
}

}  // namespace chassis::nvh
