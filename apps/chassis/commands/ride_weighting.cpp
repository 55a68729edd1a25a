// chassis ride weighting: the frequency weightings of ISO 2631-1 (and BS 6841), and the evaluation of a
// measured acceleration (book section 3.12.2): weighted r.m.s., running r.m.s. and MTVV, VDV, crest factor,
// comfort.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/csv.hpp"
#include "chassis/ride/frequency_weighting.hpp"
#include "chassis/ride/vibration_evaluation.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;

struct Args {
  CommonArgs common;
  std::string weighting = "Wk", frequencies, signal, column, settle = "0 s", tau = "1 s";
  double factor = 1.0;
};

// The nominal one-third-octave bands of ISO 2631-1 Tables 3 and 4 (band numbers -17 to 26).
std::vector<double> NominalBands() {
  return {0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1,  0.125, 0.16, 0.2, 0.25, 0.315, 0.4,  0.5,
          0.63, 0.8,   1.0,    1.25, 1.6,  2.0,   2.5,  3.15, 4.0,   5.0,  6.3, 8.0,  10,    12.5, 16,
          20,   25,    31.5,   40,   50,   63,    80,   100,  125,   160,  200, 250,  315,   400};
}

void AddSignal(report::Report& rep, const Args& a, ride::Weighting w, Explanation* explain) {
  const io::CsvTable t = io::ReadCsv(a.signal);
  const std::size_t tc = t.Column("time_s");
  const std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t ac =
      a.column.empty() ? t.FindColumn({"acceleration_m_s2", "a_m_s2", "az_m_s2"}) : t.Column(a.column);
  if (ac == npos)
    throw InputError(a.signal +
                     ": no acceleration column; name it acceleration_m_s2 or choose one with --column (the "
                     "header has " +
                     text::Join(t.header) + ")");
  if (t.rows.size() < 16) throw InputError(a.signal + ": the signal has fewer than 16 samples");
  std::vector<double> acc;
  acc.reserve(t.rows.size());
  for (const auto& r : t.rows) acc.push_back(r[ac]);
  const double dt = (t.rows.back()[tc] - t.rows.front()[tc]) / static_cast<double>(t.rows.size() - 1);
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const double step = t.rows[i][tc] - t.rows[i - 1][tc];
    if (!(step > 0.0) || std::abs(step - dt) > 0.01 * dt)
      throw InputError(a.signal + ":" + std::to_string(t.lines[i]) +
                       ": time_s must increase at a uniform step (" + text::FormatNumber(dt) +
                       " s); resample the signal first");
  }
  ride::VibrationOptions o;
  o.settle_time = ParseOption("--settle", a.settle, Dimension::kTime);
  o.integration_time = Positive("--integration-time", a.tau, Dimension::kTime);
  o.multiplying_factor = a.factor;
  const ride::VibrationEvaluation e = ride::EvaluateVibration(acc, 1.0 / dt, w, o, explain);
  rep.sources.push_back(report::SourceFile("acceleration signal", a.signal));
  rep.data.Text("signal", a.signal)
      .Add("sample_rate", 1.0 / dt, Dimension::kFrequency, "Hz")
      .Add("duration", e.duration, Dimension::kTime, "s")
      .Add("weighted_acceleration_rms", e.weighted_rms, Dimension::kAcceleration, "m/s^2")
      .Add("peak", e.peak, Dimension::kAcceleration, "m/s^2")
      .Number("crest_factor", e.crest_factor)
      .Add("mtvv", e.mtvv, Dimension::kAcceleration, "m/s^2")
      .Add("mtvv_time", e.mtvv_time, Dimension::kTime, "s")
      .Add("vdv", e.vdv, Dimension::kVibrationDose, "m/s^1.75")
      .LegacyKey("vdv_m_s175")
      .Number("mtvv_ratio", e.mtvv_ratio)
      .Number("vdv_ratio", e.vdv_ratio)
      .Flag("additional_methods_needed", e.additional_methods)
      .Texts("comfort", e.comfort);
  rep.AddHeadline("Weighted r.m.s. a_w", {"weighted_acceleration_rms"},
                  "(" + text::Join(e.comfort, " / ") + ", ISO 2631-1 Annex C)")
      .AddHeadline("Crest factor", {"crest_factor"})
      .AddHeadline("MTVV (tau " + ShownText(o.integration_time, Dimension::kTime, "s", 4) + ")", {"mtvv"})
      .AddHeadline("VDV", {"vdv"});
  if (e.additional_methods)
    rep.warnings.push_back(
        "crest factor above 9 or MTVV / a_w above 1.5 or VDV / (a_w T^1/4) above 1.75: ISO 2631-1 "
        "asks for the MTVV or VDV besides a_w");
  if (!ViewRows(a.common)) return;
  auto& running = rep.data.Rows("running_rms_curve");
  for (std::size_t i = 0; i < e.running_rms.size(); ++i)
    running.Row()
        .Add("time", o.settle_time + static_cast<double>(i) * dt, Dimension::kTime, "s")
        .Add("running_rms", e.running_rms[i], Dimension::kAcceleration, "m/s^2");
  rep.curves.push_back({"running-rms",
                        "Running r.m.s. of the weighted acceleration",
                        "running_rms_curve",
                        "time",
                        {"running_rms"},
                        "m/s^2",
                        {},
                        {}});
}

void Run(const Args& a) {
  const ride::Weighting w = ride::ParseWeighting(a.weighting);
  const ride::WeightingParameters& p = ride::Parameters(w);
  const std::vector<double> f =
      a.frequencies.empty() ? NominalBands() : FrequencyList("--frequencies", a.frequencies);
  if (!(a.factor > 0.0) || a.factor > 10.0)
    throw InputError("--factor " + text::FormatNumber(a.factor) + " is outside (0, 10]");
  report::Report rep;
  rep.title = "Frequency weighting " + p.name + " (" + p.source + "): " + p.use;
  Explanation* explain = WantsExplanation(a.common) ? &rep.explanation : nullptr;
  if (explain) ride::ExplainWeighting(w, a.frequencies.empty() ? std::vector<double>{} : f, *explain);
  auto& j = rep.data;
  j.Text("weighting", p.name).Text("source", p.source).Text("use", p.use);
  // A corner frequency at infinity (a filter stage the weighting does not have) is null.
  auto corner = [](double f) { return std::isfinite(f) ? std::optional(f) : std::nullopt; };
  j.Child("parameters")
      .Add("f1", corner(p.f1), Dimension::kFrequency, "Hz")
      .Add("f2", corner(p.f2), Dimension::kFrequency, "Hz")
      .Number("Q1", p.q1)
      .Add("f3", corner(p.f3), Dimension::kFrequency, "Hz")
      .Add("f4", corner(p.f4), Dimension::kFrequency, "Hz")
      .Number("Q4", p.q4)
      .Add("f5", corner(p.f5), Dimension::kFrequency, "Hz")
      .Number("Q5", p.q5)
      .Add("f6", corner(p.f6), Dimension::kFrequency, "Hz")
      .Number("Q6", p.q6)
      .Number("K", p.gain);
  std::vector<double> weights, db, phase;
  for (double fi : f) {
    const std::complex<double> h = ride::WeightingResponse(w, fi);
    weights.push_back(std::abs(h));
    db.push_back(20.0 * std::log10(std::max(weights.back(), 1e-300)));
    phase.push_back(std::arg(h));
  }
  j.List("frequencies", f, Dimension::kFrequency, "Hz")
      .List("weights", weights, Dimension::kDimensionless, "")
      .List("weights_dB", db, Dimension::kDimensionless, "")
      .List("phase", phase, Dimension::kAngle, "deg");
  if (ViewRows(a.common)) {
    auto& rows = j.Rows("weighting_curve");
    for (std::size_t i = 0; i < f.size(); ++i)
      rows.Row()
          .Add("frequency", f[i], Dimension::kFrequency, "Hz")
          .Number("factor", weights[i])
          .Number("dB", db[i])
          .Add("phase", phase[i], Dimension::kAngle, "deg");
    rep.tables.push_back({"Weighting factors",
                          "weighting_curve",
                          {{"frequency", "f Hz"}, {"factor", "W"}, {"dB", "dB"}, {"phase", "phase deg"}}});
    rep.curves.push_back({"weighting",
                          "Weighting factor against frequency",
                          "weighting_curve",
                          "frequency",
                          {"factor"},
                          "factor",
                          {},
                          {}});
  }
  if (!a.signal.empty()) AddSignal(rep, a, w, explain);
  Emit(rep, a.common);
}

}  // namespace

void AddWeighting(CLI::App& ride) {
  auto* c =
      ride.add_subcommand("weighting",
                          "Human response to vibration (book 3.12.2): ISO 2631-1 weightings Wk Wd Wf Wc We "
                          "Wj (BS 6841 Wb Wg) and, with "
                          "--signal, a_w, MTVV, VDV, crest factor and comfort of a measured acceleration");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("weighting", a->weighting, "Wk, Wd, Wf, Wc, We, Wj (ISO 2631-1) or Wb, Wg (BS 6841)")
      ->capture_default_str();
  c->add_option(
      "--frequencies", a->frequencies,
      "Comma-separated frequencies in Hz, e.g. 0.5,1,2,4,8,16 (default: the one-third-octave bands)");
  c->add_option("--signal", a->signal,
                "Evaluate an acceleration CSV with columns time_s and acceleration_m_s2");
  c->add_option("--column", a->column, "Acceleration column of --signal (default acceleration_m_s2)");
  c->add_option("--settle", a->settle, "Time at the start of --signal left out")->capture_default_str();
  c->add_option("--integration-time", a->tau, "Running r.m.s. integration time tau")->capture_default_str();
  c->add_option("--factor", a->factor, "Multiplying factor k (ISO 2631-1 8.2: 1 for z, 1.4 for x, y health)")
      ->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
