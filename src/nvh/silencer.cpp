#include "chassis/nvh/silencer.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

namespace {

using Complex = std::complex<double>;
constexpr Complex kJ(0.0, 1.0);

struct Matrix {
  Complex a = 1.0, b = 0.0, c = 0.0, d = 1.0;
};

Matrix operator*(const Matrix& x, const Matrix& y) {
  return {x.a * y.a + x.b * y.c, x.a * y.b + x.b * y.d, x.c * y.a + x.d * y.c, x.c * y.b + x.d * y.d};
}

double Area(double diameter) { return kPi * diameter * diameter / 4.0; }

void CheckElement(const SilencerElement& e, std::size_t i) {
  const std::string key = "silencer.elements[" + std::to_string(i) + "]" + (e.name.empty() ? "" : " (" + e.name + ")");
  detail::CheckPositive((key + ".length").c_str(), e.length, 20.0, "m");
  detail::CheckPositive((key + ".diameter").c_str(), e.diameter, 5.0, "m");
  if (e.kind == SilencerElementKind::kExtendedTube && !(e.outer_diameter > e.diameter && e.outer_diameter <= 5.0))
    throw InputError(key + ".outer_diameter = " + text::FormatNumber(e.outer_diameter) +
                     " m must exceed the tube's diameter " + text::FormatNumber(e.diameter) +
                     " m (it is the chamber around the extended tube), at most 5 m");
  if (e.kind == SilencerElementKind::kHelmholtz) detail::CheckPositive((key + ".volume").c_str(), e.volume, 10.0, "m^3");
}

// The element's matrix at angular frequency w; `mach` is the element's own mean-flow Mach number (pipes).
Matrix ElementMatrix(const SilencerElement& e, double w, double c, double mach) {
  const double k = w / c;
  switch (e.kind) {
    case SilencerElementKind::kPipe: {
      const double y = c / Area(e.diameter), kc = k / (1.0 - mach * mach), x = kc * e.length;
      const Complex phase = std::exp(-kJ * mach * x);
      return {phase * std::cos(x), phase * kJ * y * std::sin(x), phase * kJ * std::sin(x) / y, phase * std::cos(x)};
    }
    case SilencerElementKind::kExtendedTube:
    case SilencerElementKind::kQuarterWave: {
      const double s = e.kind == SilencerElementKind::kExtendedTube
                           ? Area(e.outer_diameter) - Area(e.diameter)
                           : Area(e.diameter);
      // 1/Z = j (S/c) tan(k l): finite at every frequency (Z = 0 at the quarter-wave resonances).
      return {1.0, 0.0, kJ * (s / c) * std::tan(k * e.length), 1.0};
    }
    case SilencerElementKind::kHelmholtz: {
      const Complex z = kJ * (w * e.length / Area(e.diameter) - c * c / (w * e.volume));
      return {1.0, 0.0, 1.0 / z, 1.0};
    }
  }
  return {};
}

}  // namespace

double ExpansionChamberTransmissionLoss(double m, double kl) {
  detail::CheckPositive("area ratio", m, 1e4, "");
  const double s = std::sin(kl);
  return 10.0 * std::log10(1.0 + 0.25 * (m - 1.0 / m) * (m - 1.0 / m) * s * s);
}

SilencerResult AnalyseSilencer(const std::vector<SilencerElement>& chain, const SilencerOptions& o) {
  if (chain.size() < 1 || chain.front().kind != SilencerElementKind::kPipe ||
      chain.back().kind != SilencerElementKind::kPipe)
    throw InputError("silencer: the chain of elements must begin with the inlet pipe and end with the outlet pipe");
  for (std::size_t i = 0; i < chain.size(); ++i) CheckElement(chain[i], i);
  detail::CheckPositive("silencer.sound_speed", o.sound_speed, 2000.0, "m/s");
  detail::CheckPositive("silencer.density", o.density, 100.0, "kg/m^3");
  detail::CheckPositive("silencer.lowest", o.lowest, 1e5, "Hz");
  detail::CheckRange("silencer.highest", o.highest, o.lowest * 1.0001, 1e5, "Hz");
  if (o.points < 2 || o.points > 20000)
    throw InputError("silencer.points = " + std::to_string(o.points) + " is outside the allowed range [2, 20000]");
  detail::CheckRange("silencer.inlet_flow_speed", o.inlet_flow_speed, 0.0, 0.3 * o.sound_speed, "m/s");
  const double c = o.sound_speed;
  const double s_in = Area(chain.front().diameter), s_out = Area(chain.back().diameter);
  // Mach numbers of the pipes by continuity.
  std::vector<double> mach(chain.size(), 0.0);
  double widest = 0.0;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (chain[i].kind != SilencerElementKind::kPipe) continue;
    widest = std::max(widest, chain[i].diameter);
    mach[i] = o.inlet_flow_speed / c * s_in / Area(chain[i].diameter);
    if (mach[i] >= 0.3)
      throw InputError("silencer.elements[" + std::to_string(i) + "]: the mean flow reaches Mach " +
                       text::FormatNumber(mach[i], 3) + " in this pipe; the method holds below 0.3");
  }
  SilencerResult r;
  r.inlet_mach = mach.front();
  r.outlet_mach = mach.back();
  r.cut_on_frequency = 1.8412 * c / (kPi * widest);
  double length = 0.0;
  for (const SilencerElement& e : chain)
    if (e.kind == SilencerElementKind::kPipe) length += e.length;
  const double y1 = c / s_in, yn = c / s_out;
  const double radius_out = chain.back().diameter / 2.0, radius_in = chain.front().diameter / 2.0;
  for (int i = 0; i < o.points; ++i) {
    const double f = o.lowest * std::pow(o.highest / o.lowest, static_cast<double>(i) / (o.points - 1));
    const double w = 2.0 * kPi * f, k = w / c;
    Matrix t;
    for (std::size_t e = 0; e < chain.size(); ++e) t = t * ElementMatrix(chain[e], w, c, mach[e]);
    const double tl = 20.0 * std::log10((1.0 + r.inlet_mach) / (1.0 + r.outlet_mach) * std::sqrt(yn / y1) *
                                        std::abs(t.a + t.b / yn + y1 * t.c + (y1 / yn) * t.d) / 2.0);
    // Insertion loss: the straight reference pipe of the inlet's area and the silencer's length.
    SilencerElement ref;
    ref.length = length;
    ref.diameter = chain.front().diameter;
    const Matrix w0 = ElementMatrix(ref, w, c, r.inlet_mach);
    const Complex zr_out = yn * Complex(0.25 * (k * radius_out) * (k * radius_out), 0.61 * k * radius_out);
    const Complex zr_ref = y1 * Complex(0.25 * (k * radius_in) * (k * radius_in), 0.61 * k * radius_in);
    const Complex zs = y1;
    const Complex with = t.a * zr_out + t.b + t.c * zs * zr_out + t.d * zs;
    const Complex without = w0.a * zr_ref + w0.b + w0.c * zs * zr_ref + w0.d * zs;
    const double il = 20.0 * std::log10(std::abs(with) / std::abs(without));
    r.frequency.push_back(f);
    r.transmission_loss.push_back(std::clamp(tl, -200.0, 200.0));
    r.insertion_loss.push_back(std::clamp(il, -200.0, 200.0));
    if (r.transmission_loss.back() > r.max_transmission_loss || i == 0) {
      r.max_transmission_loss = r.transmission_loss.back();
      r.frequency_of_max = f;
    }
  }
  return r;
}

}  // namespace chassis::nvh
