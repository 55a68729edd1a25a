#include "chassis/nvh/filter_bank.hpp"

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

constexpr int kGroup = 4;
constexpr int kMaxSections = 8;
constexpr double kBandRatio = 0.2;       // a band's upper edge at most this times its stage's rate
constexpr double kDecimatorCutoff = 0.16;  // times the rate of the stage the low-pass runs at
constexpr int kDecimatorOrder = 8;
constexpr int kMaxStages = 16;

// The sections of one Butterworth band-pass between f1 and f2 (pre-warped) at rate fs.
std::vector<Biquad> BandPass(double f1, double f2, int order, double fs) {
  const double w1 = 2.0 * fs * std::tan(kPi * f1 / fs), w2 = 2.0 * fs * std::tan(kPi * f2 / fs);
  const double w0_sq = w1 * w2, bw = w2 - w1;
  std::vector<Biquad> sections;
  // Prototype poles p_k = exp(j pi (2k + N - 1) / (2N)), k = 1..N; those with Im >= 0 (the rest are conjugates).
  for (int k = 1; k <= order; ++k) {
    const std::complex<double> p = std::polar(1.0, kPi * (2.0 * k + order - 1.0) / (2.0 * order));
    if (p.imag() < -1e-12) continue;
    const std::complex<double> half = p * bw / 2.0;
    const std::complex<double> root = std::sqrt(half * half - w0_sq);
    std::vector<std::complex<double>> poles = {half + root};
    if (p.imag() > 1e-12) poles.push_back(half - root);  // a complex prototype pole gives two band-pass poles
    for (const std::complex<double>& q : poles)
      sections.push_back(Bilinear(AnalogueSection{0.0, bw, 0.0, 1.0, -2.0 * q.real(), std::norm(q)}, fs));
  }
  return sections;
}

// The Butterworth low-pass of the decimators, at a rate of 1 (its coefficients are the same at every stage).
std::vector<Biquad> Decimator() {
  const double wc = 2.0 * std::tan(kPi * kDecimatorCutoff);  // pre-warped, fs = 1
  std::vector<Biquad> sections;
  for (int k = 0; k < kDecimatorOrder / 2; ++k) {
    const double theta = kPi * (2.0 * k + 1.0) / (2.0 * kDecimatorOrder);
    sections.push_back(Bilinear(AnalogueSection{0.0, 0.0, wc * wc, 1.0, 2.0 * wc * std::sin(theta), wc * wc}, 1.0));
  }
  return sections;
}

// Folds a frequency into [0, rate/2] as sampling at `rate` does.
double Fold(double f, double rate) {
  f = std::fmod(f, rate);
  return f > rate / 2.0 ? rate - f : f;
}

}  // namespace

double BandResponseDb(const FilterBank& bank, std::size_t band, double frequency) {
  double rate = bank.sample_rate, f = Fold(frequency, rate), gain_db = 0.0;
  for (int k = 0; k < bank.stages[band]; ++k) {
    gain_db += ResponseDb(bank.decimator, f / rate, 1.0);
    rate /= 2.0;
    f = Fold(f, rate);
  }
  return gain_db + ResponseDb(bank.filters[band], f, rate);
}

namespace {

// Whether a band meets the mask at every breakpoint below 0.45 fs (through the decimators and their aliasing).
bool InsideMask(const FilterBank& bank, std::size_t band, const std::vector<MaskPoint>& mask) {
  for (const MaskPoint& m : mask) {
    const double f = bank.bands[band].mid * m.omega;
    if (f > 0.45 * bank.sample_rate) continue;
    const double attenuation = -BandResponseDb(bank, band, f);
    if (attenuation < m.min_attenuation || attenuation > m.max_attenuation) return false;
  }
  return true;
}

// Up to four bands of one stage, run together (independent recursions interleave); their states persist from block
// to block. Sections beyond a band's count are pass-through (b0 = 1).
struct Group {
  int stage = 0, sections = 0;
  std::size_t count = 0;
  double c[kGroup][kMaxSections][5] = {};
  double s1[kGroup][kMaxSections] = {}, s2[kGroup][kMaxSections] = {};
  double acc[kGroup] = {};
};

template <int sections>
void RunBlock(Group& g, const double* x, std::size_t n) {
  double s1[kGroup][sections], s2[kGroup][sections], c[kGroup][sections][5], acc[kGroup];
  for (int j = 0; j < kGroup; ++j) {
    acc[j] = g.acc[j];
    for (int k = 0; k < sections; ++k) {
      s1[j][k] = g.s1[j][k], s2[j][k] = g.s2[j][k];
      for (int m = 0; m < 5; ++m) c[j][k][m] = g.c[j][k][m];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    double v[kGroup] = {x[i], x[i], x[i], x[i]};
    for (int k = 0; k < sections; ++k)
      for (int j = 0; j < kGroup; ++j) {
        const double y = c[j][k][0] * v[j] + s1[j][k];
        s1[j][k] = c[j][k][1] * v[j] - c[j][k][3] * y + s2[j][k];
        s2[j][k] = c[j][k][2] * v[j] - c[j][k][4] * y;
        v[j] = y;
      }
    for (int j = 0; j < kGroup; ++j) acc[j] += v[j] * v[j];
  }
  for (int j = 0; j < kGroup; ++j) {
    g.acc[j] = acc[j];
    for (int k = 0; k < sections; ++k) g.s1[j][k] = s1[j][k], g.s2[j][k] = s2[j][k];
  }
}

void Run(Group& g, const double* x, std::size_t n) {
  switch (g.sections) {  // the section count as a constant, so that the loops unroll
    case 1: RunBlock<1>(g, x, n); break;
    case 2: RunBlock<2>(g, x, n); break;
    case 3: RunBlock<3>(g, x, n); break;
    case 4: RunBlock<4>(g, x, n); break;
    case 5: RunBlock<5>(g, x, n); break;
    case 6: RunBlock<6>(g, x, n); break;
    case 7: RunBlock<7>(g, x, n); break;
    default: RunBlock<8>(g, x, n); break;
  }
}

// Low-pass and keep every second sample; the state and the phase persist from block to block. Returns the count.
struct DecimatorState {
  double s1[kDecimatorOrder / 2] = {}, s2[kDecimatorOrder / 2] = {};
  bool keep = false;  // whether the next low-passed sample is kept (the second of each pair)
};

std::size_t Decimate(const std::vector<Biquad>& q, DecimatorState& st, const double* x, std::size_t n, double* out) {
  constexpr int m = kDecimatorOrder / 2;
  double b0[m], b1[m], b2[m], a1[m], a2[m], s1[m], s2[m];
  for (int k = 0; k < m; ++k)
    b0[k] = q[k].b0, b1[k] = q[k].b1, b2[k] = q[k].b2, a1[k] = q[k].a1, a2[k] = q[k].a2, s1[k] = st.s1[k],
    s2[k] = st.s2[k];
  std::size_t count = 0;
  bool keep = st.keep;
  for (std::size_t i = 0; i < n; ++i) {
    double v = x[i];
    for (int k = 0; k < m; ++k) {
      const double y = b0[k] * v + s1[k];
      s1[k] = b1[k] * v - a1[k] * y + s2[k];
      s2[k] = b2[k] * v - a2[k] * y;
      v = y;
    }
    if (keep) out[count++] = v;
    keep = !keep;
  }
  for (int k = 0; k < m; ++k) st.s1[k] = s1[k], st.s2[k] = s2[k];
  st.keep = keep;
  return count;
}

}  // namespace

FilterBank DesignFilterBank(double sample_rate, const FilterBankOptions& o) {
  detail::CheckRange("sample rate", sample_rate, 1000.0, 1e6, "Hz");
  if (o.order < 1 || o.order > kMaxSections)
    throw InputError("filter order = " + std::to_string(o.order) + " is outside the allowed range [1, 8]");
  FilterBank bank;
  bank.sample_rate = sample_rate;
  bank.bands = FractionalOctaveBands(o.bands_per_octave, o.lowest, o.highest);
  bank.decimator = Decimator();
  const std::vector<MaskPoint> mask = ClassOneMask(o.bands_per_octave);
  for (std::size_t i = 0; i < bank.bands.size(); ++i) {
    const OctaveBand& band = bank.bands[i];
    if (band.upper >= 0.49 * sample_rate)
      throw InputError("the band at " + text::FormatNumber(band.nominal) + " Hz reaches " +
                       text::FormatNumber(band.upper) + " Hz, above 0.49 times the sample rate " +
                       text::FormatNumber(sample_rate) + " Hz: lower the highest band or sample faster");
    // The stage: the lowest rate fs / 2^k at which the band's upper edge is at most 0.2 of the rate.
    int stage = 0;
    while (stage + 1 < kMaxStages && band.upper <= kBandRatio * sample_rate / std::pow(2.0, stage + 1)) ++stage;
    bank.stages.push_back(stage);
    const double rate = sample_rate / std::pow(2.0, stage);
    // The bilinear map widens a band's lower skirt in relative terms near the Nyquist frequency; where that takes
    // the filter outside the class 1 mask, the order is raised until it is inside.
    int order = o.order;
    bank.filters.push_back(BandPass(band.lower, band.upper, order, rate));
    while (order < kMaxSections && !InsideMask(bank, i, mask))
      bank.filters.back() = BandPass(band.lower, band.upper, ++order, rate);
  }
  return bank;
}

std::vector<double> BandMeanSquares(const FilterBank& bank, const std::vector<double>& signal) {
  const std::size_t bands = bank.bands.size();
  std::vector<double> ms(bands, 0.0);
  if (signal.empty() || bands == 0) return ms;
  const int stages = *std::max_element(bank.stages.begin(), bank.stages.end()) + 1;
  // Groups of up to four bands of one stage and one section count (so that no slot runs sections it does not
  // need), each group's slot j holding band members[g][j].
  std::vector<Group> groups;
  std::vector<std::vector<std::size_t>> members;
  for (int s = 0; s < stages; ++s)
    for (int n = 1; n <= kMaxSections; ++n)
      for (std::size_t b = 0; b < bands; ++b) {
        if (bank.stages[b] != s || static_cast<int>(bank.filters[b].size()) != n) continue;
        if (groups.empty() || groups.back().stage != s || groups.back().sections != n ||
            groups.back().count == kGroup) {
          Group g;
          g.stage = s;
          g.sections = n;
          for (auto& slot : g.c)
            for (auto& section : slot) section[0] = 1.0;  // unused slots and sections pass their input through
          groups.push_back(g);
          members.emplace_back();
        }
        Group& g = groups.back();
        const std::size_t j = g.count++;
        members.back().push_back(b);
        for (std::size_t k = 0; k < bank.filters[b].size(); ++k) {
          const Biquad& q = bank.filters[b][k];
          g.c[j][k][0] = q.b0, g.c[j][k][1] = q.b1, g.c[j][k][2] = q.b2, g.c[j][k][3] = q.a1, g.c[j][k][4] = q.a2;
        }
      }
  // Blocks of 8192 input samples through the stages; each stage's block is the decimated previous one.
  constexpr std::size_t kBlock = 8192;
  std::vector<std::vector<double>> buffers(static_cast<std::size_t>(stages), std::vector<double>(kBlock));
  std::vector<DecimatorState> decimators(static_cast<std::size_t>(stages));
  std::vector<std::size_t> samples(static_cast<std::size_t>(stages), 0);
  for (std::size_t start = 0; start < signal.size(); start += kBlock) {
    const double* in = signal.data() + start;
    std::size_t n = std::min(kBlock, signal.size() - start);
    for (int s = 0; s < stages; ++s) {
      for (Group& g : groups)
        if (g.stage == s) Run(g, in, n);
      samples[static_cast<std::size_t>(s)] += n;
      if (s + 1 < stages) {
        double* out = buffers[static_cast<std::size_t>(s + 1)].data();
        n = Decimate(bank.decimator, decimators[static_cast<std::size_t>(s)], in, n, out);
        in = out;
      }
    }
  }
  for (std::size_t gi = 0; gi < groups.size(); ++gi)
    for (std::size_t j = 0; j < members[gi].size(); ++j) {
      const std::size_t n = samples[static_cast<std::size_t>(groups[gi].stage)];
      ms[members[gi][j]] = n > 0 ? groups[gi].acc[j] / static_cast<double>(n) : 0.0;
    }
  return ms;
}

}  // namespace chassis::nvh
