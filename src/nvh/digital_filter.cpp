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

namespace {

// Up to `n` sections in one pass over the signal, the coefficients and states in locals (a store to the signal
// cannot alias them, so they stay in registers).
template <int n>
void Pass(const Biquad* q, double* x, std::size_t size) {
  double b0[n], b1[n], b2[n], a1[n], a2[n], s1[n] = {}, s2[n] = {};
  for (int k = 0; k < n; ++k) b0[k] = q[k].b0, b1[k] = q[k].b1, b2[k] = q[k].b2, a1[k] = q[k].a1, a2[k] = q[k].a2;
  for (std::size_t i = 0; i < size; ++i) {
    double v = x[i];
    for (int k = 0; k < n; ++k) {
      const double y = b0[k] * v + s1[k];
      s1[k] = b1[k] * v - a1[k] * y + s2[k];
      s2[k] = b2[k] * v - a2[k] * y;
      v = y;
    }
    x[i] = v;
  }
}

}  // namespace

void FilterInPlace(const std::vector<Biquad>& cascade, std::vector<double>& x) {
  std::size_t k = 0;
  for (; k + 3 <= cascade.size(); k += 3) Pass<3>(cascade.data() + k, x.data(), x.size());
  for (; k < cascade.size(); ++k) Pass<1>(cascade.data() + k, x.data(), x.size());
}

}  // namespace chassis::nvh
