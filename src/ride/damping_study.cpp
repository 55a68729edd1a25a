#include "chassis/ride/damping_study.hpp"

#include <cmath>
#include <functional>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {
namespace {

double CriticalOnRideRate(const QuarterCarParameters& p) {
  const double ride = p.spring_stiffness * p.tyre_stiffness / (p.spring_stiffness + p.tyre_stiffness);
  return 2.0 * std::sqrt(ride * p.sprung_mass);
}

// Golden-section search of a unimodal f on [a, b] to a relative width of 1e-4.
double Minimise(const std::function<double(double)>& f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  while (b - a > 1e-4 * (a + b)) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

double WheelHopSpeed(const QuarterCarParameters& p, double pitch) {
  if (!(pitch > 0.0) || pitch > 100.0)
    throw InputError("cobble pitch " + text::FormatNumber(pitch * 1e3) + " mm is outside (0, 100000] mm");
  return UndampedModes(p).wheel_hop.frequency * pitch;
}

DampingStudy StudyDamping(const QuarterCarParameters& p, const RoadSpectrum& road, const DampingStudyOptions& o,
                          Explanation* explain) {
  CheckQuarterCar(p);
  std::vector<double> springs = o.spring_rates.empty() ? std::vector<double>{p.spring_stiffness} : o.spring_rates;
  if (springs.size() > 50) throw InputError("a damping study takes at most 50 spring rates");
  for (double k : springs)
    if (!(k > 0.0) || k > 1e7)
      throw InputError("spring rate " + text::FormatNumber(k) + " N/m is outside (0, 1e7] N/m");
  DampingStudy r;
  for (double k : springs) {
    QuarterCarParameters q = p;
    q.spring_stiffness = k;
    const double cc = CriticalOnRideRate(q);
    std::vector<double> dampers = o.damper_rates;
    if (dampers.empty())
      for (int i = 0; i < 16; ++i) dampers.push_back(cc * 0.1 * std::pow(25.0, i / 15.0));
    if (dampers.size() > 200) throw InputError("a damping study takes at most 200 damper rates");
    for (double c : dampers) {
      if (!(c > 0.0) || c > 1e6)
        throw InputError("damper rate " + text::FormatNumber(c) + " N s/m is outside (0, 1e6] N s/m");
      q.damping = c;
      const QuarterCarRms s = SpectralRms(q, road, o.spectral);
      r.points.push_back({k, c, c / cc, s.weighted_acceleration, s.body_acceleration, s.dynamic_tyre_load,
                          s.suspension_travel});
    }
    // Optima between 0.02 and 3 times critical (both responses are unimodal in C_s there).
    auto at = [&](double c, bool comfort) {
      QuarterCarParameters t = q;
      t.damping = c;
      const QuarterCarRms s = SpectralRms(t, road, o.spectral);
      return comfort ? s.weighted_acceleration : s.dynamic_tyre_load;
    };
    DampingOptimum opt;
    opt.spring_rate = k;
    opt.comfort_damping = Minimise([&](double c) { return at(c, true); }, 0.02 * cc, 3.0 * cc);
    opt.comfort_value = at(opt.comfort_damping, true);
    opt.road_holding_damping = Minimise([&](double c) { return at(c, false); }, 0.02 * cc, 3.0 * cc);
    opt.road_holding_value = at(opt.road_holding_damping, false);
    r.optima.push_back(opt);
    if (explain) {
      explain->Section("Damping trade-off at K_s = " + text::FormatNumber(k / 1e3) + " kN/m");
      explain->Add({"Damping for the least weighted acceleration (comfort)", "spectral integration, golden section",
                    "min over C_s of a_w(C_s)", {{"c_c (ride rate)", cc, "N s/m"}},
                    {"C_s", opt.comfort_damping, "N s/m"},
                    "zeta = " + text::FormatNumber(opt.comfort_damping / cc, 3) + ", a_w = " +
                        text::FormatNumber(opt.comfort_value, 4) + " m/s^2"});
      explain->Add({"Damping for the least dynamic tyre load (road holding)", "spectral integration, golden section",
                    "min over C_s of sigma_F(C_s)", {{"c_c (ride rate)", cc, "N s/m"}},
                    {"C_s", opt.road_holding_damping, "N s/m"},
                    "zeta = " + text::FormatNumber(opt.road_holding_damping / cc, 3) + ", sigma_F = " +
                        text::FormatNumber(opt.road_holding_value, 4) + " N"});
    }
  }
  return r;
}

}  // namespace chassis::ride
