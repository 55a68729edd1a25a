#include "chassis/ride/road_synthesis.hpp"

#include <boost/math/special_functions/bessel.hpp>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "ride/fft.hpp"

namespace chassis::ride {
namespace {

// Uniform in [0, 1) from the raw 64-bit output, so the sequence depends on std::mt19937_64 alone (whose output
// the standard fixes), not on a library's distribution implementation.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Standard normal pair by Box-Muller.
  std::complex<double> NormalPair() {
    const double u1 = 1.0 - (*this)();  // in (0, 1]
    const double u2 = (*this)();
    const double r = std::sqrt(-2.0 * std::log(u1));
    return {r * std::cos(2.0 * kPi * u2), r * std::sin(2.0 * kPi * u2)};
  }

 private:
  std::mt19937_64 engine_;
};

std::size_t SampleCount(const SynthesisOptions& o) {
  auto n = static_cast<std::size_t>(std::ceil(o.length / o.spacing - 1e-9));
  if (n % 2) ++n;
  return std::max<std::size_t>(n, 4);
}

// The Fourier coefficients of one random track: Y_k = (A_k / 2) e^(i phi_k), so that the FFTW backward transform
// gives sum A_k cos(2 pi k j / N + phi_k).
std::vector<std::complex<double>> RandomCoefficients(const RoadSpectrum& s, const SynthesisOptions& o,
                                                     std::size_t n, Uniform& random) {
  std::vector<std::complex<double>> y(n / 2 + 1);
  const double dn = 1.0 / (static_cast<double>(n) * o.spacing);
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double nk = static_cast<double>(k) * dn;
    // Draw for every k, inside the band or not, so that the band does not shift the random sequence.
    const std::complex<double> g = random.NormalPair();
    const double phase = 2.0 * kPi * random();
    if (nk < o.n_min || nk > o.n_max) continue;
    const double g_dn = SpatialPsd(s, nk) * dn;
    if (o.random_amplitudes) {
      // g has E|g|^2 = 2; Y = sqrt(G dn) g / 2 has E|Y|^2 = G dn / 2, so that E[A^2] = 4 E|Y|^2 = 2 G dn.
      y[k] = 0.5 * std::sqrt(g_dn) * g;
    } else {
      y[k] = 0.5 * std::sqrt(2.0 * g_dn) * std::polar(1.0, phase);
    }
  }
  return y;
}

RoadProfile ToProfile(const std::vector<std::complex<double>>& y, std::size_t n, double spacing) {
  RoadProfile p;
  p.spacing = spacing;
  p.heights = detail::RealBackward(y, n);
  p.heights.push_back(p.heights.front());  // close the period
  return p;
}

}  // namespace

void CheckSynthesisOptions(const SynthesisOptions& o) {
  if (!(o.spacing > 0.0) || !(o.spacing <= 10.0))
    throw InputError("road spacing " + text::FormatNumber(o.spacing) + " m is outside (0, 10] m");
  if (!(o.length > 0.0) || !std::isfinite(o.length))
    throw InputError("road length " + text::FormatNumber(o.length) + " m must be > 0");
  if (o.length / o.spacing > 1e8)
    throw InputError("road of " + text::FormatNumber(o.length) + " m at " + text::FormatNumber(o.spacing) +
                     " m spacing would need more than 10^8 samples; use a coarser spacing or a shorter road");
  if (!(o.n_min > 0.0) || !(o.n_max > o.n_min) || !std::isfinite(o.n_max))
    throw InputError("spatial frequency band [" + text::FormatNumber(o.n_min) + ", " + text::FormatNumber(o.n_max) +
                     "] cycles/m must satisfy 0 < n_min < n_max");
  const double nyquist = 0.5 / o.spacing;
  if (o.n_max > nyquist * (1.0 + 1e-12))
    throw InputError("highest spatial frequency " + text::FormatNumber(o.n_max) +
                     " cycles/m is above the Nyquist frequency 1 / (2 spacing) = " + text::FormatNumber(nyquist) +
                     " cycles/m; use a spacing of at most " + text::FormatNumber(0.5 / o.n_max) + " m");
  if (o.n_max < 1.0 / o.length)
    throw InputError("the band [" + text::FormatNumber(o.n_min) + ", " + text::FormatNumber(o.n_max) +
                     "] cycles/m lies below 1 / length = " + text::FormatNumber(1.0 / o.length) +
                     " cycles/m: the road is too short to hold a single wave; make it longer");
}

RoadProfile GenerateProfile(const RoadSpectrum& s, const SynthesisOptions& o) {
  CheckRoadSpectrum(s);
  CheckSynthesisOptions(o);
  const std::size_t n = SampleCount(o);
  Uniform random(o.seed);
  return ToProfile(RandomCoefficients(s, o, n, random), n, o.spacing);
}

double SynthesisVariance(const RoadSpectrum& s, const SynthesisOptions& o) {
  CheckRoadSpectrum(s);
  CheckSynthesisOptions(o);
  const std::size_t n = SampleCount(o);
  const double dn = 1.0 / (static_cast<double>(n) * o.spacing);
  double var = 0.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double nk = static_cast<double>(k) * dn;
    if (nk >= o.n_min && nk <= o.n_max) var += SpatialPsd(s, nk) * dn;
  }
  return var;
}

double IsotropicCoherency(double n, double track_width) {
  const double nu = 2.0 * kPi * std::abs(n) * std::abs(track_width);
  if (nu < 1e-12) return 1.0;
  if (nu > 700.0) return 0.0;  // K_1 underflows; nu K_1(nu) ~ sqrt(pi nu / 2) e^-nu is 0 to double precision
  return nu * boost::math::cyl_bessel_k(1, nu);
}

TwoTrackProfile GenerateTwoTracks(const RoadSpectrum& s, double track_width, const SynthesisOptions& o,
                                  TrackCoherence coherence) {
  CheckRoadSpectrum(s);
  CheckSynthesisOptions(o);
  if (!(track_width > 0.0) || track_width > 5.0)
    throw InputError("track width " + text::FormatNumber(track_width) + " m is outside (0, 5] m");
  const std::size_t n = SampleCount(o);
  Uniform random(o.seed);
  const auto left = RandomCoefficients(s, o, n, random);
  // The independent track continues the same random sequence, so the pair depends on one seed.
  const auto independent = RandomCoefficients(s, o, n, random);
  std::vector<std::complex<double>> right(left.size());
  const double dn = 1.0 / (static_cast<double>(n) * o.spacing);
  for (std::size_t k = 0; k < left.size(); ++k) {
    double rho = 0.0;
    switch (coherence) {
      case TrackCoherence::kIsotropic: rho = IsotropicCoherency(static_cast<double>(k) * dn, track_width); break;
      case TrackCoherence::kIdentical: rho = 1.0; break;
      case TrackCoherence::kIndependent: rho = 0.0; break;
    }
    right[k] = rho * left[k] + std::sqrt(std::max(0.0, 1.0 - rho * rho)) * independent[k];
  }
  TwoTrackProfile t;
  t.left = ToProfile(left, n, o.spacing);
  t.right = ToProfile(right, n, o.spacing);
  t.track_width = track_width;
  return t;
}

}  // namespace chassis::ride
