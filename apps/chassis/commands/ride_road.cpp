// chassis ride road: road roughness (book section 3.12.1): the ISO 8608 class spectra (or the book's
// S(n) = kappa n^-2.5), the temporal spectrum at a speed, a generated profile and the classification of a
// generated or measured profile.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/road_profile_file.hpp"
#include "chassis/ride/road_classification.hpp"
#include "chassis/ride/road_synthesis.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using report::Object;
using units::Dimension;

struct Args {
  CommonArgs common;
  std::string road_class, kappa, speed, length, spacing, classify, track_width;
  std::uint64_t seed = 1;
  int points = 100;
  bool random_amplitudes = false;
};

// The classification of a profile (ISO 8608 Annex C): under `stem` in the data, its headlines and its bands'
// table.
void AddClassification(report::Report& rep, const std::string& stem, const std::string& what,
                       const ride::RoadClassification& c) {
  Object& o = rep.data.Child(stem);
  o.Text("road_class", ride::RoadClassName(c.road_class))
      .Add("psd_n0", c.gd_n0, Dimension::kRoadPsd, "m^3")
      .Add("fitted_psd_n0", c.fitted_gd_n0, Dimension::kRoadPsd, "m^3")
      .Number("fitted_waviness", c.fitted_waviness, 3)
      .Add("rms_elevation", c.rms_elevation, Dimension::kLength, "mm")
      .Integer("welch_segments", static_cast<std::int64_t>(c.segments));
  auto& bands = o.Rows("bands");
  for (const auto& b : c.bands)
    bands.Row()
        .Add("n", b.centre, Dimension::kSpatialFrequency, "cycles/m", 3)
        .Add("psd", b.psd, Dimension::kRoadPsd, "m^3")
        .Integer("bins", static_cast<std::int64_t>(b.bins));
  rep.AddHeadline(what + ": class",
                  {stem + ".road_class", {stem + ".psd_n0", "cm^3"}, stem + ".fitted_waviness"},
                  "{0} (G_d(n0) = {1} with w = 2; free fit w = {2})")
      .AddHeadline(what + ": r.m.s. elevation", {stem + ".rms_elevation"});
  rep.tables.push_back({what + ": one-third-octave bands",
                        stem + ".bands",
                        {{"n", "n cycles/m"}, {"psd", "PSD m^3"}, {"bins", "bins"}}});
}

// A spectrum over wavenumber or frequency as rows for the views: x against the PSD.
void AddSpectrumRows(Object& data, const std::string& stem, const std::string& x, Dimension xd,
                     const std::string& xu, const std::vector<double>& xs, Dimension psd_d,
                     const std::string& psd_u, const std::vector<double>& psd) {
  auto& rows = data.Rows(stem);
  for (std::size_t i = 0; i < xs.size(); ++i)
    rows.Row().Add(x, xs[i], xd, xu).Add("psd", psd[i], psd_d, psd_u);
}

void Run(const Args& a) {
  report::Report rep;
  Explanation* explain = WantsExplanation(a.common) ? &rep.explanation : nullptr;
  auto& j = rep.data;
  if (!a.classify.empty()) {
    // A measured profile: classify it, nothing else.
    if (!a.road_class.empty() || !a.kappa.empty()) throw InputError("--classify takes no --class or --kappa");
    const double spacing = a.spacing.empty() ? 0.0 : Positive("--spacing", a.spacing, Dimension::kLength);
    const ride::RoadProfile p = io::ReadRoadProfileCsv(a.classify, spacing);
    const ride::RoadClassification c = ride::ClassifyProfile(p, {}, explain);
    rep.title = "Road profile " + a.classify;
    rep.sources.push_back(report::SourceFile("road profile", a.classify));
    j.Text("file", a.classify)
        .Add("length", ride::ProfileLength(p), Dimension::kLength, "m")
        .Add("spacing", p.spacing, Dimension::kLength, "m")
        .Text("road_class", ride::RoadClassName(c.road_class))
        .Add("psd_n0", c.gd_n0, Dimension::kRoadPsd, "m^3");
    AddClassification(rep, "classification", "Measured profile", c);
    if (ViewRows(a.common)) {
      AddSpectrumRows(j, "psd_curve", "n", Dimension::kSpatialFrequency, "cycles/m", c.frequency,
                      Dimension::kRoadPsd, "m^3", c.psd);
      rep.curves.push_back(
          {"psd", "Welch PSD of the profile", "psd_curve", "n", {"psd"}, "PSD (m^3)", {}, {}});
    }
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
    j.Text("road_class", ride::RoadClassName(c))
        .Add("class_lower", lim.lower, Dimension::kRoadPsd, "m^3")
        .Add("class_upper", std::isfinite(lim.upper) ? std::optional(lim.upper) : std::nullopt,
             Dimension::kRoadPsd, "m^3");
  } else {
    const double kappa = ParseOption("--kappa", a.kappa, Dimension::kDimensionless);
    s = ride::BookRoadSpectrum(kappa);
    name = "S(n) = " + text::FormatNumber(kappa) + " n^-2.5 (book Eq. 3.72)";
    j.Number("kappa", kappa).Text("road_class", ride::RoadClassName(ride::ClassifyRoughness(s.gd_n0)));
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
  const double var = ride::ElevationVariance(s, ride::kIsoBandLow, ride::kIsoBandHigh);
  j.Add("psd_n0", s.gd_n0, Dimension::kRoadPsd, "m^3")
      .Add("n0", s.n0, Dimension::kSpatialFrequency, "cycles/m")
      .Number("waviness", s.waviness)
      .Add("rms_elevation", std::sqrt(var), Dimension::kLength, "mm");
  rep.AddHeadline("G_d(n0) at n0 = " + ShownText(s.n0, Dimension::kSpatialFrequency, "cycles/m", 4),
                  {{"psd_n0", "cm^3"}})
      .AddHeadline("Waviness w", {"waviness"})
      .AddHeadline("R.m.s. elevation, " + text::FormatNumber(ride::kIsoBandLow, 3) + "-" +
                       ShownText(ride::kIsoBandHigh, Dimension::kSpatialFrequency, "cycles/m", 3),
                   {"rms_elevation"});

  auto& classes = j.Rows("classes");
  for (const auto& c : ride::RoadClassTable())
    classes.Row()
        .Text("class", std::string(1, c.letter))
        .Add("lower", c.lower, Dimension::kRoadPsd, "m^3")
        .Add("mean", c.geometric_mean, Dimension::kRoadPsd, "m^3")
        .Add("upper", std::isfinite(c.upper) ? std::optional(c.upper) : std::nullopt, Dimension::kRoadPsd,
             "m^3");
  rep.tables.push_back({"ISO 8608 classes: G_d(n0) in m^3",
                        "classes",
                        {{"class", "class"}, {"lower", "lower"}, {"mean", "mean"}, {"upper", "upper"}}});

  // The spectra at `points` wavenumbers spaced evenly on a log scale over the ISO band.
  std::vector<double> n(static_cast<std::size_t>(a.points)), spatial(n.size()), f(n.size()),
      temporal(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    n[i] = ride::kIsoBandLow * std::pow(ride::kIsoBandHigh / ride::kIsoBandLow, double(i) / (a.points - 1));
    spatial[i] = ride::SpatialPsd(s, n[i]);
    f[i] = n[i] * speed;
    if (speed > 0.0) temporal[i] = ride::TemporalPsd(s, f[i], speed);
  }
  j.Child("spatial_spectrum")
      .List("n", n, Dimension::kSpatialFrequency, "cycles/m")
      .List("psd", spatial, Dimension::kRoadPsd, "m^3");
  if (ViewRows(a.common)) {
    AddSpectrumRows(j, "spatial_curve", "n", Dimension::kSpatialFrequency, "cycles/m", n, Dimension::kRoadPsd,
                    "m^3", spatial);
    rep.curves.push_back(
        {"spatial", "Spatial displacement PSD", "spatial_curve", "n", {"psd"}, "PSD (m^3)", {}, {}});
  }
  if (speed > 0.0) {
    j.Add("speed", speed, Dimension::kSpeed, "km/h");
    j.Child("temporal_spectrum")
        .List("frequency", f, Dimension::kFrequency, "Hz")
        .List("psd", temporal, Dimension::kDisplacementPsd, "m^2/Hz");
    rep.AddHeadline("Temporal band", {"speed"},
                    "at {0}: " + ShownText(f.front(), Dimension::kFrequency, "Hz", 3) + " to " +
                        ShownText(f.back(), Dimension::kFrequency, "Hz", 3));
    if (ViewRows(a.common)) {
      AddSpectrumRows(j, "temporal_curve", "frequency", Dimension::kFrequency, "Hz", f,
                      Dimension::kDisplacementPsd, "m^2/Hz", temporal);
      rep.curves.push_back({"temporal",
                            "Temporal displacement PSD at the speed",
                            "temporal_curve",
                            "frequency",
                            {"psd"},
                            "PSD (m^2/Hz)",
                            {},
                            {}});
    }
  }

  if (!a.length.empty()) {
    // A generated profile, and the check that it belongs to its class.
    ride::SynthesisOptions o;
    o.length = Positive("--length", a.length, Dimension::kLength);
    o.spacing = a.spacing.empty() ? 0.05 : Positive("--spacing", a.spacing, Dimension::kLength);
    o.seed = a.seed;
    o.random_amplitudes = a.random_amplitudes;
    ride::RoadProfile left, right;
    if (!a.track_width.empty()) {
      const double b = Positive("--track-width", a.track_width, Dimension::kLength);
      auto two = ride::GenerateTwoTracks(s, b, o);
      left = std::move(two.left);
      right = std::move(two.right);
      j.Add("track_width", b, Dimension::kLength, "m")
          .Add("generated_right_rms", ride::Statistics(right).rms, Dimension::kLength, "mm");
    } else {
      left = ride::GenerateProfile(s, o);
    }
    j.Add("generated_length", ride::ProfileLength(left), Dimension::kLength, "m")
        .Add("generated_rms", ride::Statistics(left).rms, Dimension::kLength, "mm")
        .Add("synthesis_rms", std::sqrt(ride::SynthesisVariance(s, o)), Dimension::kLength, "mm")
        .Integer("seed", static_cast<std::int64_t>(a.seed));
    if (ViewRows(a.common)) {
      // One track's heights as `height`; two tracks as `left` and `right`.
      auto& rows = j.Rows("profile_curve");
      const bool two = !right.heights.empty();
      const std::size_t every = SampleStride(a.common, left.heights.size());
      for (std::size_t i = 0; i < left.heights.size(); i += every) {
        auto& row = rows.Row().Add("distance", ride::SampleDistance(left, i), Dimension::kLength, "m");
        if (two)
          row.Add("left", left.heights[i], Dimension::kLength, "mm")
              .Add("right", right.heights[i], Dimension::kLength, "mm");
        else
          row.Add("height", left.heights[i], Dimension::kLength, "mm");
      }
      rep.curves.push_back(
          {"profile",
           "Generated road profile",
           "profile_curve",
           "distance",
           two ? std::vector<std::string>{"left", "right"} : std::vector<std::string>{"height"},
           "height (mm)",
           {},
           {}});
    }
    try {
      const ride::RoadClassification c = ride::ClassifyProfile(left, {}, explain);
      AddClassification(rep, "classification", "Generated profile", c);
    } catch (const InputError& e) {
      rep.warnings.push_back(std::string("the generated profile is too short to classify: ") + e.what());
    }
  }
  Emit(rep, a.common);
}

}  // namespace

void AddRoad(CLI::App& ride) {
  auto* c =
      ride.add_subcommand("road",
                          "Road roughness (book 3.12.1): ISO 8608 class spectra, temporal PSD at a speed, "
                          "generated profiles and the classification of a profile");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("--class,--road", a->road_class, "ISO 8608 class A (very good) to H (very poor)");
  c->add_option("--kappa", a->kappa,
                "Or the book's S(n) = kappa n^-2.5 (Eq. 3.72), kappa in m^3 (cycles/m)^2.5");
  c->add_option("--speed", a->speed, "Speed for the temporal spectrum, e.g. \"80 km/h\"");
  c->add_option("--length", a->length, "Generate a profile of this length, e.g. \"1 km\" (curve profile)");
  c->add_option(
      "--spacing", a->spacing,
      "Sample spacing of a generated profile (default 0.05 m) or of a measured one (default: its own)");
  c->add_option("--seed", a->seed, "Seed of the generated profile")->capture_default_str();
  c->add_flag("--random-amplitudes", a->random_amplitudes, "Rayleigh amplitudes (a Gaussian process)");
  c->add_option("--track-width", a->track_width,
                "Generate left and right tracks this far apart (isotropic coherence)");
  c->add_option("--classify", a->classify,
                "Classify a measured profile CSV (distance_m, height_m or height_mm)");
  c->add_option("--points", a->points, "Points of the spectrum curves")->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
