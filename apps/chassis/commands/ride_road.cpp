// chassis ride road: road roughness (book section 3.12.1): the ISO 8608 class spectra (or the book's
// S(n) = kappa n^-2.5), the temporal spectrum at a speed, a generated profile and the classification of a
// generated or measured profile.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/road_profile_file.hpp"
#include "chassis/ride/road_classification.hpp"
#include "chassis/ride/road_synthesis.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;
constexpr double kKmh = 3.6;

struct Args {
  CommonArgs common;
  std::string road_class, kappa, speed, length, spacing, classify, track_width;
  std::uint64_t seed = 1;
  int points = 100;
  bool random_amplitudes = false;
};

nlohmann::json ClassificationJson(const ride::RoadClassification& c) {
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& b : c.bands) bands.push_back({{"n_cycles_per_m", b.centre}, {"psd_m3", b.psd}, {"bins", b.bins}});
  return {{"road_class", ride::RoadClassName(c.road_class)},
          {"psd_n0_m3", c.gd_n0},
          {"fitted_psd_n0_m3", c.fitted_gd_n0},
          {"fitted_waviness", c.fitted_waviness},
          {"rms_elevation_mm", c.rms_elevation * 1e3},
          {"welch_segments", c.segments},
          {"bands", bands}};
}

void AddClassification(Report& rep, const std::string& what, const ride::RoadClassification& c) {
  AddSummary(rep, what + ": class", 0, "");
  rep.summary.back().second = ride::RoadClassName(c.road_class) + " (G_d(n0) = " + Cell(c.gd_n0 * 1e6, 4) +
                              "e-6 m^3 with w = 2; free fit w = " + Cell(c.fitted_waviness, 3) + ")";
  AddSummary(rep, what + ": r.m.s. elevation", c.rms_elevation * 1e3, "mm");
  TextTable t{what + ": one-third-octave bands", {"n cycles/m", "PSD 1e-6 m^3", "bins"}, {}};
  for (const auto& b : c.bands) t.rows.push_back({Cell(b.centre, 3), Cell(b.psd * 1e6, 4), std::to_string(b.bins)});
  rep.tables.push_back(std::move(t));
}

void Run(const Args& a) {
  Report rep;
  Explanation* explain = a.common.explain ? &rep.explanation : nullptr;
  auto& j = rep.json;
  if (!a.classify.empty()) {
    // A measured profile: classify it, nothing else.
    if (!a.road_class.empty() || !a.kappa.empty()) throw InputError("--classify takes no --class or --kappa");
    const double spacing = a.spacing.empty() ? 0.0 : Positive("--spacing", a.spacing, Dimension::kLength);
    const ride::RoadProfile p = io::ReadRoadProfileCsv(a.classify, spacing);
    const ride::RoadClassification c = ride::ClassifyProfile(p, {}, explain);
    rep.title = "Road profile " + a.classify;
    j["file"] = a.classify;
    j["length_m"] = ride::ProfileLength(p);
    j["spacing_m"] = p.spacing;
    j["classification"] = ClassificationJson(c);
    j["road_class"] = ride::RoadClassName(c.road_class);
    j["psd_n0_m3"] = c.gd_n0;
    AddClassification(rep, "Measured profile", c);
    Curve psd{"psd", "Welch PSD of the profile", {"n_cycles_per_m", "psd_m3"}, {}, 0, {1}, "PSD (m^3)"};
    for (std::size_t i = 0; i < c.frequency.size(); ++i) psd.rows.push_back({c.frequency[i], c.psd[i]});
    rep.curves.push_back(std::move(psd));
    Emit(rep, a.common);
    return;
  }
  if (a.road_class.empty() == a.kappa.empty())
    throw InputError("give --class A..H (ISO 8608) or --kappa (book Eq. 3.72), or --classify FILE");
  ride::RoadSpectrum s;
  std::string name;
  if (!a.road_class.empty()) {
    const ride::RoadClass c = ride::ParseRoadClass(a.road_class);
    s = ride::IsoRoadSpectrum(c);
    name = "ISO 8608 class " + ride::RoadClassName(c);
    const auto& lim = ride::Limits(c);
    j["road_class"] = ride::RoadClassName(c);
    j["class_lower_m3"] = lim.lower;
    j["class_upper_m3"] = std::isfinite(lim.upper) ? nlohmann::json(lim.upper) : nlohmann::json(nullptr);
  } else {
    const double kappa = ParseOption("--kappa", a.kappa, Dimension::kDimensionless);
    s = ride::BookRoadSpectrum(kappa);
    name = "S(n) = " + Cell(kappa) + " n^-2.5 (book Eq. 3.72)";
    j["kappa"] = kappa;
    j["road_class"] = ride::RoadClassName(ride::ClassifyRoughness(s.gd_n0));
  }
  double speed = 0.0;
  if (!a.speed.empty()) {
    speed = ParseOption("--speed", a.speed, Dimension::kSpeed);
    if (!(speed > 0.0)) throw InputError("--speed " + a.speed + ": the temporal spectrum needs a speed > 0");
  }
  if (explain) ride::ExplainRoadSpectrum(s, speed, *explain);
  if (a.points < 2 || a.points > 100000)
    throw InputError("--points " + std::to_string(a.points) + " is outside [2, 100000]");

  rep.title = "Road roughness: " + name;
  j["psd_n0_m3"] = s.gd_n0;
  j["n0_cycles_per_m"] = s.n0;
  j["waviness"] = s.waviness;
  const double var = ride::ElevationVariance(s, ride::kIsoBandLow, ride::kIsoBandHigh);
  j["rms_elevation_mm"] = std::sqrt(var) * 1e3;
  AddSummary(rep, "G_d(n0) at n0 = 0.1 cycles/m", s.gd_n0 * 1e6, "1e-6 m^3");
  AddSummary(rep, "Waviness w", s.waviness, "");
  AddSummary(rep, "R.m.s. elevation, 0.011-2.83 cycles/m", std::sqrt(var) * 1e3, "mm");

  TextTable classes{"ISO 8608 classes: G_d(n0) in 1e-6 m^3", {"class", "lower", "mean", "upper"}, {}};
  nlohmann::json jc = nlohmann::json::array();
  for (const auto& c : ride::RoadClassTable()) {
    classes.rows.push_back({std::string(1, c.letter), Cell(c.lower * 1e6), Cell(c.geometric_mean * 1e6),
                            std::isfinite(c.upper) ? Cell(c.upper * 1e6) : "-"});
    jc.push_back({{"class", std::string(1, c.letter)}, {"lower_m3", c.lower}, {"mean_m3", c.geometric_mean},
                  {"upper_m3", std::isfinite(c.upper) ? nlohmann::json(c.upper) : nlohmann::json(nullptr)}});
  }
  j["classes"] = jc;
  rep.tables.push_back(std::move(classes));

  Curve spatial{"spatial", "Spatial displacement PSD", {"n_cycles_per_m", "psd_m3"}, {}, 0, {1}, "PSD (m^3)"};
  nlohmann::json js = {{"n_cycles_per_m", nlohmann::json::array()}, {"psd_m3", nlohmann::json::array()}};
  for (int i = 0; i < a.points; ++i) {
    const double n = ride::kIsoBandLow * std::pow(ride::kIsoBandHigh / ride::kIsoBandLow, double(i) / (a.points - 1));
    spatial.rows.push_back({n, ride::SpatialPsd(s, n)});
    js["n_cycles_per_m"].push_back(n);
    js["psd_m3"].push_back(ride::SpatialPsd(s, n));
  }
  j["spatial_spectrum"] = js;
  rep.curves.push_back(std::move(spatial));
  if (speed > 0.0) {
    j["speed_kmh"] = speed * kKmh;
    Curve temporal{"temporal", "Temporal displacement PSD at the speed", {"frequency_Hz", "psd_m2_per_Hz"}, {}, 0, {1},
                   "PSD (m^2/Hz)"};
    nlohmann::json jt = {{"frequency_Hz", nlohmann::json::array()}, {"psd_m2_per_Hz", nlohmann::json::array()}};
    for (int i = 0; i < a.points; ++i) {
      const double n = ride::kIsoBandLow * std::pow(ride::kIsoBandHigh / ride::kIsoBandLow, double(i) / (a.points - 1));
      const double f = n * speed;
      temporal.rows.push_back({f, ride::TemporalPsd(s, f, speed)});
      jt["frequency_Hz"].push_back(f);
      jt["psd_m2_per_Hz"].push_back(ride::TemporalPsd(s, f, speed));
    }
    j["temporal_spectrum"] = jt;
    rep.summary.emplace_back("Temporal band at " + Cell(speed * kKmh) + " km/h",
                             Cell(ride::kIsoBandLow * speed, 3) + " to " + Cell(ride::kIsoBandHigh * speed, 3) + " Hz");
    rep.curves.push_back(std::move(temporal));
  }

  if (!a.length.empty()) {
    // A generated profile, and the check that it belongs to its class.
    ride::SynthesisOptions o;
    o.length = Positive("--length", a.length, Dimension::kLength);
    o.spacing = a.spacing.empty() ? 0.05 : Positive("--spacing", a.spacing, Dimension::kLength);
    o.seed = a.seed;
    o.random_amplitudes = a.random_amplitudes;
    Curve profile{"profile", "Generated road profile", {"distance_m", "height_mm"}, {}, 0, {1}, "height (mm)"};
    ride::RoadProfile left;
    if (!a.track_width.empty()) {
      const double b = Positive("--track-width", a.track_width, Dimension::kLength);
      const auto two = ride::GenerateTwoTracks(s, b, o);
      left = two.left;
      profile.columns = {"distance_m", "left_mm", "right_mm"};
      for (std::size_t i = 0; i < left.heights.size(); ++i)
        profile.rows.push_back({ride::SampleDistance(left, i), two.left.heights[i] * 1e3, two.right.heights[i] * 1e3});
      profile.y_columns = {1, 2};
      j["track_width_m"] = b;
      j["generated_right_rms_mm"] = ride::Statistics(two.right).rms * 1e3;
    } else {
      left = ride::GenerateProfile(s, o);
      for (std::size_t i = 0; i < left.heights.size(); ++i)
        profile.rows.push_back({ride::SampleDistance(left, i), left.heights[i] * 1e3});
    }
    const double synth = std::sqrt(ride::SynthesisVariance(s, o));
    j["generated_length_m"] = ride::ProfileLength(left);
    j["generated_rms_mm"] = ride::Statistics(left).rms * 1e3;
    j["synthesis_rms_mm"] = synth * 1e3;
    j["seed"] = a.seed;
    rep.curves.push_back(std::move(profile));
    try {
      const ride::RoadClassification c = ride::ClassifyProfile(left, {}, explain);
      j["classification"] = ClassificationJson(c);
      AddClassification(rep, "Generated profile", c);
    } catch (const InputError& e) {
      rep.warnings.push_back(std::string("the generated profile is too short to classify: ") + e.what());
    }
  }
  Emit(rep, a.common);
}

}  // namespace

void AddRoad(CLI::App& ride) {
  auto* c = ride.add_subcommand("road",
                                "Road roughness (book 3.12.1): ISO 8608 class spectra, temporal PSD at a speed, "
                                "generated profiles and the classification of a profile");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("--class,--road", a->road_class, "ISO 8608 class A (very good) to H (very poor)");
  c->add_option("--kappa", a->kappa, "Or the book's S(n) = kappa n^-2.5 (Eq. 3.72), kappa in m^3 (cycles/m)^2.5");
  c->add_option("--speed", a->speed, "Speed for the temporal spectrum, e.g. \"80 km/h\"");
  c->add_option("--length", a->length, "Generate a profile of this length, e.g. \"1 km\" (curve profile)");
  c->add_option("--spacing", a->spacing,
                "Sample spacing of a generated profile (default 0.05 m) or of a measured one (default: its own)");
  c->add_option("--seed", a->seed, "Seed of the generated profile")->capture_default_str();
  c->add_flag("--random-amplitudes", a->random_amplitudes, "Rayleigh amplitudes (a Gaussian process)");
  c->add_option("--track-width", a->track_width, "Generate left and right tracks this far apart (isotropic coherence)");
  c->add_option("--classify", a->classify, "Classify a measured profile CSV (distance_m, height_m or height_mm)");
  c->add_option("--points", a->points, "Points of the spectrum curves")->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
