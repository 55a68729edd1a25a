#include "chassis/nvh/silencer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

SilencerElement Pipe(double length, double diameter) {
  SilencerElement e;
  e.length = length;
  e.diameter = diameter;
  return e;
}

// A simple expansion chamber (50 mm pipes, 150 mm x 300 mm chamber: m = 9) without flow reproduces the closed form
// TL = 10 log10(1 + 1/4 (m - 1/m)^2 sin^2 kL) at every frequency (identity of the four-pole product, to rounding).
TEST(Silencer, ExpansionChamberMatchesTheClosedForm) {
  SilencerOptions o;
  o.sound_speed = 343.0;
  const SilencerResult r = AnalyseSilencer({Pipe(0.5, 0.05), Pipe(0.3, 0.15), Pipe(0.5, 0.05)}, o);
  ASSERT_EQ(r.frequency.size(), 600u);
  for (std::size_t i = 0; i < r.frequency.size(); ++i) {
    const double kl = 2.0 * kPi * r.frequency[i] / 343.0 * 0.3;
    EXPECT_NEAR(r.transmission_loss[i], ExpansionChamberTransmissionLoss(9.0, kl), 1e-9) << r.frequency[i];
  }
  // Its maximum is 10 log10(1 + (m - 1/m)^2 / 4) = 13.03 dB, at kL = pi/2 (f = c / (4 L) = 285.8 Hz).
  EXPECT_NEAR(r.max_transmission_loss, 10.0 * std::log10(1.0 + 0.25 * std::pow(9.0 - 1.0 / 9.0, 2)), 0.01);
  EXPECT_NEAR(r.frequency_of_max, 343.0 / 1.2, 3.0);
  EXPECT_NEAR(r.cut_on_frequency, 1.8412 * 343.0 / (kPi * 0.15), 1e-9);
}

// A straight pipe has no transmission loss, with or without mean flow (|e^(-j M kc L)| = 1), and no insertion loss
// against itself.
TEST(Silencer, StraightPipeIsTransparent) {
  SilencerOptions o;
  o.inlet_flow_speed = 50.0;
  const SilencerResult r = AnalyseSilencer({Pipe(1.0, 0.05)}, o);
  for (std::size_t i = 0; i < r.frequency.size(); ++i) {
    EXPECT_NEAR(r.transmission_loss[i], 0.0, 1e-9);
    EXPECT_NEAR(r.insertion_loss[i], 0.0, 1e-9);
  }
}

// With mean flow the chamber's pass bands (TL = 0) move to kc L = n pi, f_n = n c (1 - M^2) / (2 L) (Munjal 1987,
// section 3.3), M the chamber's Mach number. Checked by evaluating at f_1.
TEST(Silencer, MeanFlowShiftsThePassBands) {
  SilencerOptions o;
  o.sound_speed = 343.0;
  o.inlet_flow_speed = 34.3;  // Mach 0.1 in the inlet pipe, 0.1/9 in the chamber (continuity)
  const double m_chamber = 0.1 / 9.0;
  const double f1 = 343.0 * (1.0 - m_chamber * m_chamber) / (2.0 * 0.3);
  o.lowest = f1;
  o.highest = f1 * 1.0001;
  o.points = 2;
  const SilencerResult r = AnalyseSilencer({Pipe(0.5, 0.05), Pipe(0.3, 0.15), Pipe(0.5, 0.05)}, o);
  EXPECT_NEAR(r.transmission_loss.front(), 0.0, 1e-6);
  EXPECT_NEAR(r.inlet_mach, 0.1, 1e-12);
}

// A side branch of impedance Z on a pipe of impedance Y gives TL = 20 log10 |1 + Y / (2 Z)| (closed form of the
// shunt between anechoic pipes). Quarter-wave tube 0.25 m: Z = -j (c/S_b) cot(k l), infinite TL at c/(4 l) = 343 Hz.
// Helmholtz resonator: Z = j(w l / S_n - c^2 / (w V)), resonant at c/(2 pi) sqrt(S_n / (l V)).
TEST(Silencer, SideBranchesMatchTheirClosedForms) {
  const double c = 343.0, d = 0.05, y = c / (kPi * d * d / 4.0);
  SilencerOptions o;
  o.sound_speed = c;
  o.lowest = 50.0;
  o.highest = 1000.0;
  o.points = 200;
  SilencerElement qw;
  qw.kind = SilencerElementKind::kQuarterWave;
  qw.length = 0.25;
  qw.diameter = 0.04;
  const SilencerResult q = AnalyseSilencer({Pipe(0.3, d), qw, Pipe(0.3, d)}, o);
  const double sb = kPi * 0.04 * 0.04 / 4.0;
  for (std::size_t i = 0; i < q.frequency.size(); ++i) {
    const double k = 2.0 * kPi * q.frequency[i] / c;
    const std::complex<double> z(0.0, -(c / sb) / std::tan(k * 0.25));
    EXPECT_NEAR(q.transmission_loss[i], std::min(200.0, 20.0 * std::log10(std::abs(1.0 + y / (2.0 * z)))), 1e-6);
  }
  EXPECT_NEAR(q.frequency_of_max, c / (4.0 * 0.25), 5.0);
  SilencerElement hr;
  hr.kind = SilencerElementKind::kHelmholtz;
  hr.length = 0.05;
  hr.diameter = 0.03;
  hr.volume = 2e-3;
  const SilencerResult h = AnalyseSilencer({Pipe(0.3, d), hr, Pipe(0.3, d)}, o);
  const double fr = c / (2.0 * kPi) * std::sqrt(kPi * 0.03 * 0.03 / 4.0 / (0.05 * 2e-3));
  EXPECT_NEAR(h.frequency_of_max, fr, 0.02 * fr);
  EXPECT_GT(h.max_transmission_loss, 30.0);
}

// An extended outlet tube of length l inside the chamber: its closed annulus is a quarter-wave branch, and the TL is
// unbounded at c / (4 l) = 857.5 Hz for l = 0.1 m (Munjal 1987, section 3.5).
TEST(Silencer, ExtendedTubeActsAsAQuarterWaveBranch) {
  SilencerElement ext;
  ext.kind = SilencerElementKind::kExtendedTube;
  ext.length = 0.1;
  ext.diameter = 0.05;
  ext.outer_diameter = 0.15;
  SilencerOptions o;
  o.sound_speed = 343.0;
  o.lowest = 800.0;
  o.highest = 900.0;
  o.points = 401;
  const SilencerResult r = AnalyseSilencer({Pipe(0.5, 0.05), Pipe(0.3, 0.15), ext, Pipe(0.5, 0.05)}, o);
  EXPECT_NEAR(r.frequency_of_max, 343.0 / 0.4, 1.0);
  EXPECT_GT(r.max_transmission_loss, 40.0);
}

TEST(Silencer, BadInput) {
  EXPECT_THROW(AnalyseSilencer({}), InputError);
  SilencerElement hr;
  hr.kind = SilencerElementKind::kHelmholtz;
  EXPECT_THROW(AnalyseSilencer({hr}), InputError);  // must begin with a pipe
  try {
    AnalyseSilencer({Pipe(-1.0, 0.05)});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "silencer.elements[0].length = -1 m is outside the allowed range (0, 20] m");
  }
  SilencerOptions o;
  o.inlet_flow_speed = 200.0;
  EXPECT_THROW(AnalyseSilencer({Pipe(1.0, 0.05)}, o), InputError);
}

}  // namespace
}  // namespace chassis::nvh
