#include "chassis/nvh/digital_filter.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"

namespace chassis::nvh {

Biquad Bilinear(const AnalogueSection& s, double sample_rate) {
  // Substituting s = K (1 - z^-1)/(1 + z^-1), K = 2 fs, and multiplying through by (1 + z^-1)^2.
  const double k = 2.0 * sample_rate, k2 = k * k;
  const double a0 = s.d2 * k2 + s.d1 * k + s.d0;
  Biquad q;
  q.b0 = (s.n2 * k2 + s.n1 * k + s.n0) / a0;
  q.b1 = 2.0 * (s.n0 - s.n2 * k2) / a0;
  q.b2 = (s.n2 * k2 - s.n1 * k + s.n0) / a0;
  q.a1 = 2.0 * (s.d0 - s.d2 * k2) / a0;
  q.a2 = (s.d2 * k2 - s.d1 * k + s.d0) / a0;
  return q;
}

std::complex<double> Response(const std::vector<Biquad>& cascade, double frequency, double sample_rate) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * frequency / sample_rate);  // z^-1
  const std::complex<double> z2 = z1 * z1;
  std::complex<double> h = 1.0;
  for (const Biquad& q : cascade) h *= (q.b0 + q.b1 * z1 + q.b2 * z2) / (1.0 + q.a1 * z1 + q.a2 * z2);
  return h;
}

double ResponseDb(const std::vector<Biquad>& cascade, double frequency, double sample_rate) {
  const double m = std::abs(Response(cascade, frequency, sample_rate));
  return m > 1e-20 ? 20.0 * std::log10(m) : -400.0;
}

std::complex<double> Response(const AnalogueSection& s, double frequency) {
  const std::complex<double> jw(0.0, 2.0 * kPi * frequency);
  return (s.n2 * jw * jw + s.n1 * jw + s.n0) / (s.d2 * jw * jw + s.d1 * jw + s.d0);
}

void FilterInPlace(const std::vector<Biquad>& cascade, std::vector<double>& x) {
  for (const Biquad& q : cascade) {
    double s1 = 0.0, s2 = 0.0;
    for (double& v : x) {
      const double in = v;
      const double y = q.b0 * in + s1;
      s1 = q.b1 * in - q.a1 * y + s2;
      s2 = q.b2 * in - q.a2 * y;
      v = y;
    }
  }
}

}  // namespace chassis::nvh
