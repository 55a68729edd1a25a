#include "chassis/ride/frequency_weighting.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kButterworthQ = 0.70710678118654752440;  // 1/sqrt(2), ISO 2631-1 Q1 = Q2
constexpr double kBsQ = 0.71;                              // BS 6841 Q1 = Q2 as printed

// An analogue biquad (b2 s^2 + b1 s + b0) / (a2 s^2 + a1 s + a0) and the frequency it is pre-warped at.
struct AnalogSection {
  double b2, b1, b0, a2, a1, a0;
  double warp;  // rad/s
};

std::vector<AnalogSection> Sections(const WeightingParameters& p) {
  std::vector<AnalogSection> s;
  const double w1 = 2 * kPi * p.f1, w2 = 2 * kPi * p.f2;
  s.push_back({1.0, 0.0, 0.0, 1.0, w1 / p.q1, w1 * w1, w1});  // high pass
  s.push_back({0.0, 0.0, w2 * w2, 1.0, w2 / p.q1, w2 * w2, w2});  // low pass
  if (std::isfinite(p.f4)) {
    // (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2) = w4^2 (s/w3 + 1) / (s^2 + s w4/Q4 + w4^2)
    const double w3 = 2 * kPi * p.f3, w4 = 2 * kPi * p.f4;
    const double b1 = std::isfinite(p.f3) ? w4 * w4 / w3 : 0.0;
    s.push_back({0.0, b1, w4 * w4, 1.0, w4 / p.q4, w4 * w4, w4});
  }
  if (std::isfinite(p.f5)) {
    // (w5/w6)^2 (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2) = (s^2 + s w5/Q5 + w5^2) / (same with 6)
    const double w5 = 2 * kPi * p.f5, w6 = 2 * kPi * p.f6;
    const double scale = p.normalised_step ? 1.0 : (w6 * w6) / (w5 * w5);
    s.push_back({scale, scale * w5 / p.q5, scale * w5 * w5, 1.0, w6 / p.q6, w6 * w6, std::sqrt(w5 * w6)});
  }
  return s;
}

std::complex<double> Evaluate(const AnalogSection& a, std::complex<double> s) {
  return (a.b2 * s * s + a.b1 * s + a.b0) / (a.a2 * s * s + a.a1 * s + a.a0);
}

double HighestFrequency(const WeightingParameters& p) {
  double f = 0.0;
  for (double v : {p.f1, p.f2, p.f3, p.f4, p.f5, p.f6})
    if (std::isfinite(v)) f = std::max(f, v);
  return f;
}

// |H_t(j 2 pi f)|, 1 when the transition is absent.
double TransitionMagnitude(const WeightingParameters& p, double f) {
  if (!std::isfinite(p.f4) || !std::isfinite(f)) return 1.0;
  const std::complex<double> s(0.0, 2 * kPi * f);
  const double w4 = 2 * kPi * p.f4;
  const std::complex<double> num = std::isfinite(p.f3) ? 1.0 + s / (2 * kPi * p.f3) : std::complex<double>(1.0);
  return std::abs(num / (1.0 + s / (p.q4 * w4) + s * s / (w4 * w4)));
}

}  // namespace

const WeightingParameters& Parameters(Weighting w) {
  static const std::vector<WeightingParameters> table = {
      {Weighting::kWk, "Wk", "vertical (z) acceleration, seated, standing or recumbent; comfort and health",
       "ISO 2631-1:1997 Table A.2", 0.4, 100, kButterworthQ, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0, true},
      {Weighting::kWd, "Wd", "horizontal (x, y) acceleration; comfort and health", "ISO 2631-1:1997 Table A.2", 0.4,
       100, kButterworthQ, 2.0, 2.0, 0.63, kInf, 1.0, kInf, 1.0, 1.0, true},
      {Weighting::kWf, "Wf", "vertical acceleration; motion sickness", "ISO 2631-1:1997 Table A.2", 0.08, 0.63,
       kButterworthQ, kInf, 0.25, 0.86, 0.0625, 0.80, 0.1, 0.80, 1.0, true},
      {Weighting::kWc, "Wc", "seat-back x acceleration", "ISO 2631-1:1997 Table A.2", 0.4, 100, kButterworthQ, 8.0,
       8.0, 0.63, kInf, 1.0, kInf, 1.0, 1.0, true},
      {Weighting::kWe, "We", "rotational acceleration (roll, pitch, yaw) of a seat", "ISO 2631-1:1997 Table A.2",
       0.4, 100, kButterworthQ, 1.0, 1.0, 0.63, kInf, 1.0, kInf, 1.0, 1.0, true},
      {Weighting::kWj, "Wj", "vertical acceleration under the head, recumbent", "ISO 2631-1:1997 Table A.2", 0.4,
       100, kButterworthQ, kInf, kInf, 1.0, 3.75, 0.91, 5.32, 0.91, 1.0, true},
      {Weighting::kWb, "Wb", "vertical (z) acceleration, seated; comfort (BS 6841 predecessor of Wk)",
       "BS 6841:1987", 0.4, 100, kBsQ, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95, 0.4, false},
      {Weighting::kWg, "Wg", "vertical acceleration; activity interference (reading, writing)", "BS 6841:1987", 0.8,
       100, kBsQ, 1.5, 5.3, 0.68, kInf, 1.0, kInf, 1.0, 0.42, false},
  };
  return table[static_cast<std::size_t>(w)];
}

const std::vector<Weighting>& AllWeightings() {
  static const std::vector<Weighting> all = {Weighting::kWk, Weighting::kWd, Weighting::kWf, Weighting::kWc,
                                             Weighting::kWe, Weighting::kWj, Weighting::kWb, Weighting::kWg};
  return all;
}

std::string WeightingName(Weighting w) { return Parameters(w).name; }

Weighting ParseWeighting(std::string_view text) {
  std::string t(text);
  if (t.size() == 1) t = "W" + t;
  std::vector<std::string> names;
  for (Weighting w : AllWeightings()) {
    names.push_back(WeightingName(w));
    if (t.size() == 2 && std::toupper(static_cast<unsigned char>(t[0])) == 'W' &&
        std::tolower(static_cast<unsigned char>(t[1])) == WeightingName(w)[1])
      return w;
  }
  throw InputError("unknown frequency weighting '" + std::string(text) + "': give one of " + text::Join(names) +
                   " (ISO 2631-1; Wb and Wg from BS 6841)");
}

std::complex<double> WeightingResponse(Weighting w, double f) {
  if (!(f >= 0.0) || !std::isfinite(f))
    throw InputError("weighting frequency " + text::FormatNumber(f) + " Hz must be >= 0 and finite");
  const WeightingParameters& p = Parameters(w);
  const std::complex<double> s(0.0, 2.0 * kPi * f);
  std::complex<double> h = p.gain;
  for (const auto& section : Sections(p)) h *= Evaluate(section, s);
  return h;
}

double WeightingFactor(Weighting w, double f) { return std::abs(WeightingResponse(w, f)); }

WeightingFilter::WeightingFilter(Weighting w, double fs) {
  const WeightingParameters& p = Parameters(w);
  if (!(fs > 0.0) || !std::isfinite(fs) || HighestFrequency(p) >= 0.45 * fs)
    throw InputError("sample rate " + text::FormatNumber(fs) + " Hz is too low for weighting " + p.name +
                     ": its filters reach " + text::FormatNumber(HighestFrequency(p)) +
                     " Hz, so sample at more than " + text::FormatNumber(HighestFrequency(p) / 0.45, 4) + " Hz");
  gain_ = p.gain;
  for (const auto& a : Sections(p)) {
    // Bilinear transform s = c (1 - z^-1) / (1 + z^-1), c = w_p / tan(w_p / (2 fs)), exact at w_p.
    const double c = a.warp / std::tan(a.warp / (2.0 * fs));
    const double c2 = c * c;
    const double B0 = a.b2 * c2 + a.b1 * c + a.b0, B1 = 2.0 * (a.b0 - a.b2 * c2), B2 = a.b2 * c2 - a.b1 * c + a.b0;
    const double A0 = a.a2 * c2 + a.a1 * c + a.a0, A1 = 2.0 * (a.a0 - a.a2 * c2), A2 = a.a2 * c2 - a.a1 * c + a.a0;
    sections_.push_back({B0 / A0, B1 / A0, B2 / A0, A1 / A0, A2 / A0});
  }
}

double WeightingFilter::Step(double x) {
  // Transposed direct form II, section by section.
  double y = gain_ * x;
  for (auto& s : sections_) {
    const double in = y;
    y = s.b0 * in + s.z1;
    s.z1 = s.b1 * in - s.a1 * y + s.z2;
    s.z2 = s.b2 * in - s.a2 * y;
  }
  return y;
}

void WeightingFilter::Reset() {
  for (auto& s : sections_) s.z1 = s.z2 = 0.0;
}

std::vector<double> ApplyWeighting(const std::vector<double>& signal, double fs, Weighting w) {
  WeightingFilter filter(w, fs);
  std::vector<double> out(signal.size());
  for (std::size_t i = 0; i < signal.size(); ++i) {
    if (!std::isfinite(signal[i]))
      throw InputError("acceleration sample " + std::to_string(i) + " is not a finite number");
    out[i] = filter.Step(signal[i]);
  }
  return out;
}

void ExplainWeighting(Weighting w, const std::vector<double>& frequencies, Explanation& explain) {
  const WeightingParameters& p = Parameters(w);
  explain.Section("Frequency weighting " + p.name + " (" + p.source + ")");
  auto value = [](const std::string& symbol, double v) {
    return ExplainValue{symbol, std::isfinite(v) ? v : 0.0, std::isfinite(v) ? "Hz" : "(absent)"};
  };
  explain.Add({"Band limiting", p.source,
               "H_h = s^2 / (s^2 + w1 s / Q1 + w1^2), H_l = w2^2 / (s^2 + w2 s / Q1 + w2^2)",
               {value("f1", p.f1), value("f2", p.f2), {"Q1", p.q1, ""}}, {"K", p.gain, ""}, p.use});
  explain.Add({"Acceleration-velocity transition", p.source, "H_t = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)",
               {value("f3", p.f3), value("f4", p.f4), {"Q4", p.q4, ""}},
               {"|H_t(f4)|", TransitionMagnitude(p, p.f4), ""}, "a factor with f = infinity is absent (H = 1)"});
  explain.Add({"Upward step", p.source,
               std::string(p.normalised_step ? "H_s = (w5/w6)^2" : "H_s =") +
                   " (1 + s / (Q5 w5) + s^2 / w5^2) / (1 + s / (Q6 w6) + s^2 / w6^2)",
               {value("f5", p.f5), {"Q5", p.q5, ""}, value("f6", p.f6), {"Q6", p.q6, ""}},
               {"|H_s(0)|", std::isfinite(p.f5) ? (p.normalised_step ? p.f5 * p.f5 / (p.f6 * p.f6) : 1.0) : 1.0, ""},
               ""});
  for (double f : frequencies)
    explain.Add({"Weighting factor at " + text::FormatNumber(f) + " Hz", p.source, "|W(j 2 pi f)| = K |H_h H_l H_t H_s|",
                 {{"f", f, "Hz"}}, {"W", WeightingFactor(w, f), ""},
                 text::FormatNumber(20.0 * std::log10(std::max(WeightingFactor(w, f), 1e-300)), 4) + " dB"});
}

}  // namespace chassis::ride
