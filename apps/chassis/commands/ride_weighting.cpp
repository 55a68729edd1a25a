// chassis ride weighting: the frequency weightings of ISO 2631-1 (and BS 6841), and the evaluation of a measured
// acceleration (book section 3.12.2): weighted r.m.s., running r.m.s. and MTVV, VDV, crest factor, comfort.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>

#include "chassis/core/constants.hpp"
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
  return {0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5,
          0.63, 0.8,   1.0,    1.25, 1.6,  2.0,   2.5,  3.15, 4.0, 5.0,   6.3, 8.0, 10,   12.5,  16,
          20,   25,    31.5,   40,   50,   63,    80,   100,  125, 160,   200, 250, 315,  400};
}

void AddSignal(Report& rep, const Args& a, ride::Weighting w, Explanation* explain) {
  const io::CsvTable t = io::ReadCsv(a.signal);
  const std::size_t tc = t.Column("time_s");
  const std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t ac = a.column.empty() ? t.FindColumn({"acceleration_m_s2", "a_m_s2", "az_m_s2"}) : t.Column(a.column);
  if (ac == npos)
    throw InputError(a.signal + ": no acceleration column; name it acceleration_m_s2 or choose one with --column (the "
                     "header has " + text::Join(t.header) + ")");
  if (t.rows.size() < 16) throw InputError(a.signal + ": the signal has fewer than 16 samples");
  std::vector<double> acc;
  acc.reserve(t.rows.size());
  for (const auto& r : t.rows) acc.push_back(r[ac]);
  const double dt = (t.rows.back()[tc] - t.rows.front()[tc]) / static_cast<double>(t.rows.size() - 1);
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const double step = t.rows[i][tc] - t.rows[i - 1][tc];
    if (!(step > 0.0) || std::abs(step - dt) > 0.01 * dt)
      throw InputError(a.signal + ":" + std::to_string(t.lines[i]) + ": time_s must increase at a uniform step (" +
                       text::FormatNumber(dt) + " s); resample the signal first");
  }
  ride::VibrationOptions o;
  o.settle_time = ParseOption("--settle", a.settle, Dimension::kTime);
  o.integration_time = Positive("--integration-time", a.tau, Dimension::kTime);
  o.multiplying_factor = a.factor;
  const ride::VibrationEvaluation e = ride::EvaluateVibration(acc, 1.0 / dt, w, o, explain);
  auto& j = rep.json;
  j["signal"] = a.signal;
  j["sample_rate_Hz"] = 1.0 / dt;
  j["duration_s"] = e.duration;
  j["weighted_acceleration_rms_m_s2"] = e.weighted_rms;
  j["peak_m_s2"] = e.peak;
  j["crest_factor"] = e.crest_factor;
  j["mtvv_m_s2"] = e.mtvv;
  j["mtvv_time_s"] = e.mtvv_time;
  j["vdv_m_s175"] = e.vdv;
  j["mtvv_ratio"] = e.mtvv_ratio;
  j["vdv_ratio"] = e.vdv_ratio;
  j["additional_methods_needed"] = e.additional_methods;
  j["comfort"] = e.comfort;
  AddSummary(rep, "Weighted r.m.s. a_w", e.weighted_rms, "m/s^2");
  rep.summary.back().second += " (" + text::Join(e.comfort, " / ") + ", ISO 2631-1 Annex C)";
  AddSummary(rep, "Crest factor", e.crest_factor, "");
  AddSummary(rep, "MTVV (tau " + Cell(o.integration_time) + " s)", e.mtvv, "m/s^2");
  AddSummary(rep, "VDV", e.vdv, "m/s^1.75");
  if (e.additional_methods)
    rep.warnings.push_back("crest factor above 9 or MTVV / a_w above 1.5 or VDV / (a_w T^1/4) above 1.75: ISO 2631-1 "
                           "asks for the MTVV or VDV besides a_w");
  Curve running{"running-rms", "Running r.m.s. of the weighted acceleration", {"time_s", "running_rms_m_s2"}, {}, 0,
                {1}, "m/s^2"};
  for (std::size_t i = 0; i < e.running_rms.size(); ++i)
    running.rows.push_back({o.settle_time + static_cast<double>(i) * dt, e.running_rms[i]});
  rep.curves.push_back(std::move(running));
}

void Run(const Args& a) {
  const ride::Weighting w = ride::ParseWeighting(a.weighting);
  const ride::WeightingParameters& p = ride::Parameters(w);
  const std::vector<double> f = a.frequencies.empty() ? NominalBands() : FrequencyList("--frequencies", a.frequencies);
  if (!(a.factor > 0.0) || a.factor > 10.0)
    throw InputError("--factor " + text::FormatNumber(a.factor) + " is outside (0, 10]");
  Report rep;
  rep.title = "Frequency weighting " + p.name + " (" + p.source + "): " + p.use;
  Explanation* explain = a.common.explain ? &rep.explanation : nullptr;
  if (explain) ride::ExplainWeighting(w, a.frequencies.empty() ? std::vector<double>{} : f, *explain);
  auto& j = rep.json;
  j["weighting"] = p.name;
  j["source"] = p.source;
  j["use"] = p.use;
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["parameters"] = {{"f1_Hz", finite(p.f1)}, {"f2_Hz", finite(p.f2)}, {"Q1", p.q1},       {"f3_Hz", finite(p.f3)},
                     {"f4_Hz", finite(p.f4)}, {"Q4", p.q4},             {"f5_Hz", finite(p.f5)}, {"Q5", p.q5},
                     {"f6_Hz", finite(p.f6)}, {"Q6", p.q6},             {"K", p.gain}};
  j["frequencies_Hz"] = f;
  nlohmann::json weights = nlohmann::json::array(), db = nlohmann::json::array(), phase = nlohmann::json::array();
  TextTable t{"Weighting factors", {"f Hz", "W", "W x 1000", "dB", "phase deg"}, {}};
  Curve curve{"weighting", "Weighting factor against frequency", {"frequency_Hz", "factor", "dB", "phase_deg"}, {}, 0,
              {1}, "factor"};
  for (double fi : f) {
    const std::complex<double> h = ride::WeightingResponse(w, fi);
    const double mag = std::abs(h);
    const double d = 20.0 * std::log10(std::max(mag, 1e-300));
    weights.push_back(mag);
    db.push_back(d);
    phase.push_back(std::arg(h) * 180.0 / kPi);
    t.rows.push_back({Cell(fi), Cell(mag, 4), Cell(1000 * mag, 4), Cell(d, 4), Cell(std::arg(h) * 180.0 / kPi, 4)});
    curve.rows.push_back({fi, mag, d, std::arg(h) * 180.0 / kPi});
  }
  j["weights"] = weights;
  j["weights_dB"] = db;
  j["phase_deg"] = phase;
  rep.tables.push_back(std::move(t));
  rep.curves.push_back(std::move(curve));
  if (!a.signal.empty()) AddSignal(rep, a, w, explain);
  Emit(rep, a.common);
}

}  // namespace

void AddWeighting(CLI::App& ride) {
  auto* c = ride.add_subcommand(
      "weighting",
      "Human response to vibration (book 3.12.2): ISO 2631-1 weightings Wk Wd Wf Wc We Wj (BS 6841 Wb Wg) and, with "
      "--signal, a_w, MTVV, VDV, crest factor and comfort of a measured acceleration");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("weighting", a->weighting, "Wk, Wd, Wf, Wc, We, Wj (ISO 2631-1) or Wb, Wg (BS 6841)")
      ->capture_default_str();
  c->add_option("--frequencies", a->frequencies,
                "Comma-separated frequencies in Hz, e.g. 0.5,1,2,4,8,16 (default: the one-third-octave bands)");
  c->add_option("--signal", a->signal, "Evaluate an acceleration CSV with columns time_s and acceleration_m_s2");
  c->add_option("--column", a->column, "Acceleration column of --signal (default acceleration_m_s2)");
  c->add_option("--settle", a->settle, "Time at the start of --signal left out")->capture_default_str();
  c->add_option("--integration-time", a->tau, "Running r.m.s. integration time tau")->capture_default_str();
  c->add_option("--factor", a->factor, "Multiplying factor k (ISO 2631-1 8.2: 1 for z, 1.4 for x, y health)")
      ->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
