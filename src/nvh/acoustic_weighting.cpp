#include "chassis/nvh/acoustic_weighting.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

std::string_view WeightingName(FrequencyWeighting w) {
  switch (w) {
    case FrequencyWeighting::kA: return "A";
    case FrequencyWeighting::kC: return "C";
    case FrequencyWeighting::kZ: return "Z";
  }
  return "Z";
}

FrequencyWeighting ParseFrequencyWeighting(std::string_view text) {
  if (text == "A" || text == "a") return FrequencyWeighting::kA;
  if (text == "C" || text == "c") return FrequencyWeighting::kC;
  if (text == "Z" || text == "z") return FrequencyWeighting::kZ;
  throw InputError("frequency weighting \"" + std::string(text) + "\": give A, C or Z (IEC 61672-1)");
}

WeightingPoles Iec61672Poles() {
  // IEC 61672-1:2013 Annex E, Eqs. E.2-E.6.
  const double fr = 1000.0, fl = std::pow(10.0, 1.5), fh = std::pow(10.0, 3.9), d = std::sqrt(0.5);
  const double b = (fr * fr + fl * fl * fh * fh / (fr * fr) - d * (fl * fl + fh * fh)) / (1.0 - d);
  const double c = fl * fl * fh * fh;
  const double f4_sq = (-b + std::sqrt(b * b - 4.0 * c)) / 2.0;
  const double fa = std::pow(10.0, 2.45);
  WeightingPoles p;
  p.f4 = std::sqrt(f4_sq);
  p.f1 = std::sqrt(c / f4_sq);  // the other root, (-b - sqrt(b^2 - 4c))/2, without the cancellation
  p.f2 = (3.0 - std::sqrt(5.0)) / 2.0 * fa;
  p.f3 = (3.0 + std::sqrt(5.0)) / 2.0 * fa;
  return p;
}

namespace {

// The unnormalised analogue gains (Eqs. E.1 and E.6 without the 1 kHz constants).
double RawGainDb(FrequencyWeighting w, double f, const WeightingPoles& p) {
  const double f2 = f * f;
  const double c = p.f4 * p.f4 * f2 / ((f2 + p.f1 * p.f1) * (f2 + p.f4 * p.f4));
  if (w == FrequencyWeighting::kC) return 20.0 * std::log10(c);
  const double a = c * f2 / std::sqrt((f2 + p.f2 * p.f2) * (f2 + p.f3 * p.f3));
  return 20.0 * std::log10(a);
}

// The cascade for given pole frequencies in rad/s, the high pole at w4; not yet normalised.
std::vector<Biquad> Cascade(FrequencyWeighting w, const WeightingPoles& p, double w4, double fs) {
  const double w1 = 2.0 * kPi * p.f1, w2 = 2.0 * kPi * p.f2, w3 = 2.0 * kPi * p.f3;
  std::vector<Biquad> q;
  q.push_back(Bilinear(AnalogueSection{1.0, 0.0, 0.0, 1.0, 2.0 * w1, w1 * w1}, fs));         // s^2 / (s + w1)^2
  q.push_back(Bilinear(AnalogueSection{0.0, 0.0, w4 * w4, 1.0, 2.0 * w4, w4 * w4}, fs));      // w4^2 / (s + w4)^2
  if (w == FrequencyWeighting::kA)
    q.push_back(Bilinear(AnalogueSection{1.0, 0.0, 0.0, 1.0, w2 + w3, w2 * w3}, fs));         // s^2/((s+w2)(s+w3))
  return q;
}

void Normalise(std::vector<Biquad>& q, double fs) {
  const double g = std::pow(10.0, -ResponseDb(q, 1000.0, fs) / 20.0);
  q.front().b0 *= g;
  q.front().b1 *= g;
  q.front().b2 *= g;
}

}  // namespace

double AnalogueWeightingDb(FrequencyWeighting w, double frequency) {
  detail::CheckPositive("frequency", frequency, 1e6, "Hz");
  if (w == FrequencyWeighting::kZ) return 0.0;
  const WeightingPoles p = Iec61672Poles();
  return RawGainDb(w, frequency, p) - RawGainDb(w, 1000.0, p);
}

std::vector<Biquad> DigitalWeighting(FrequencyWeighting w, double sample_rate) {
  detail::CheckRange("sample rate", sample_rate, 8000.0, 1e6, "Hz");
  if (w == FrequencyWeighting::kZ) return {};
  const WeightingPoles p = Iec61672Poles();
  // The check frequencies: exact third-octave mid-bands 1 kHz .. min(10 kHz, 0.21 fs).
  std::vector<double> check;
  for (int x = 0; x <= 10; ++x) {
    const double f = 1000.0 * std::pow(10.0, x / 10.0);
    if (f <= 0.21 * sample_rate) check.push_back(f);
  }
  auto worst = [&](double w4) {
    std::vector<Biquad> q = Cascade(w, p, w4, sample_rate);
    Normalise(q, sample_rate);
    double e = 0.0;
    for (double f : check) e = std::max(e, std::abs(ResponseDb(q, f, sample_rate) - AnalogueWeightingDb(w, f)));
    return e;
  };
  // Golden-section search for the high pole between its analogue value and its pre-warped value (the bilinear
  // map compresses frequencies, so the best placement lies between), 60 steps: far below the 0.01 dB that matters.
  const double analogue = 2.0 * kPi * p.f4;
  const double warped = 2.0 * sample_rate * std::tan(std::min(kPi * p.f4 / sample_rate, 0.49 * kPi));
  double lo = analogue, hi = std::max(warped, analogue * 1.0001);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double e1 = worst(x1), e2 = worst(x2);
  for (int i = 0; i < 60; ++i) {
    if (e1 < e2) {
      hi = x2, x2 = x1, e2 = e1, x1 = hi - g * (hi - lo), e1 = worst(x1);
    } else {
      lo = x1, x1 = x2, e1 = e2, x2 = lo + g * (hi - lo), e2 = worst(x2);
    }
  }
  std::vector<Biquad> q = Cascade(w, p, (lo + hi) / 2.0, sample_rate);
  Normalise(q, sample_rate);
  return q;
}

std::vector<double> ApplyWeighting(FrequencyWeighting w, const std::vector<double>& signal, double sample_rate) {
  const std::vector<Biquad> q = DigitalWeighting(w, sample_rate);
  std::vector<double> y = signal;
  FilterInPlace(q, y);
  return y;
}

}  // namespace chassis::nvh
