// chassis sound analyse RECORDING [--calibration CAL.wav | --sensitivity "X Pa"]: the sound level meter of a
// recording (book section 5.4; IEC 61672-1, IEC 61260-1): overall levels, the third-octave or octave spectrum by a
// class 1 filter bank with the FFT band levels beside it, the level against time and the narrow-band spectrum.
// The calculators (add, background, room, field) are in sound_calculators.cpp.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "analysis_options.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/acoustic_weighting.hpp"
#include "chassis/nvh/band_spectrum.hpp"
#include "chassis/nvh/filter_bank.hpp"
#include "chassis/nvh/recording.hpp"
#include "chassis/nvh/sound_level_meter.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "sound_cli.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct AnalyseArgs {
  CommonArgs common;
  std::string recording;
  std::string calibration;
  std::string calibrator_level = "94 dB";
  std::string sensitivity;
  int channel = 1;
  std::string bands = "third";
  std::string weighting = "A";
  std::string time_weighting = "F";
  std::string interval = "0.125 s";
  std::string lowest = "20 Hz", highest = "20 kHz";
};

report::Report AnalyseReport(const AnalyseArgs& a) {
  if (a.channel < 1 || a.channel > 64)
    throw InputError("--channel " + std::to_string(a.channel) + " is outside the allowed range [1, 64]");
  const nvh::Recording rec = nvh::ReadRecording(a.recording, a.channel - 1);
  // Calibration: a CSV is in Pa; a sound file needs a calibrator recording or a sensitivity.
  double k = 1.0;
  std::string method = "the recording is in Pa (CSV)";
  if (!a.calibration.empty() && !a.sensitivity.empty())
    throw InputError("give --calibration or --sensitivity, not both");
  if (rec.in_pascal && (!a.calibration.empty() || !a.sensitivity.empty()))
    throw InputError(a.recording + ": a CSV recording is in Pa already; it takes no --calibration or --sensitivity");
  if (!rec.in_pascal) {
    if (!a.calibration.empty()) {
      const double level = ParseLevelOption("--calibrator-level", a.calibrator_level, 60.0, 140.0);
      k = nvh::CalibrationFromCalibrator(nvh::ReadRecording(a.calibration, a.channel - 1), level);
      method = "calibrator recording " + a.calibration + " at " + text::FormatNumber(level) + " dB";
    } else if (!a.sensitivity.empty()) {
      k = ParseBoundedOption("--sensitivity", a.sensitivity, D::kPressure, Range::Positive(1e6), "Pa");
      method = "sensitivity: full scale = " + FormatQuantity(k, D::kPressure, "Pa");
    } else {
      throw InputError(a.recording + ": a sound file holds numbers relative to full scale; give --calibration "
                       "CAL.wav (a 94 dB calibrator recorded with the same chain) or --sensitivity \"X Pa\" (the "
                       "pressure of full scale)");
    }
  }
  const std::vector<double> p = nvh::ToPressure(rec, k);
  nvh::SoundLevelOptions o;
  o.frequency = nvh::ParseFrequencyWeighting(a.weighting);
  o.time = nvh::ParseTimeWeighting(a.time_weighting);
  o.level_interval = ParseBoundedOption("--interval", a.interval, D::kTime, Range::Closed(1e-3, 10.0), "s");
  const nvh::SoundLevels l = nvh::MeasureSoundLevels(p, rec.sample_rate, o);

  if (a.bands != "third" && a.bands != "octave")
    throw InputError("--bands " + a.bands + ": give third (third octaves) or octave");
  nvh::FilterBankOptions fo;
  fo.bands_per_octave = a.bands == "third" ? 3 : 1;
  fo.lowest = ParseBoundedOption("--lowest", a.lowest, D::kFrequency, Range::Closed(10.0, 1e5), "Hz");
  fo.highest = ParseBoundedOption("--highest", a.highest, D::kFrequency, Range::Closed(fo.lowest, 1e5), "Hz");
  // The highest band whose upper edge stays below 0.49 fs (at 44.1 kHz the 20 kHz third octave does not fit).
  std::vector<nvh::OctaveBand> all = nvh::FractionalOctaveBands(fo.bands_per_octave, fo.lowest, fo.highest);
  while (!all.empty() && all.back().upper >= 0.49 * rec.sample_rate) all.pop_back();
  if (all.empty())
    throw InputError("no band between --lowest and --highest fits below 0.49 times the sample rate " +
                     text::FormatNumber(rec.sample_rate) + " Hz");
  const bool trimmed = all.back().nominal < fo.highest * 0.99;
  fo.highest = all.back().nominal;
  const nvh::FilterBank bank = nvh::DesignFilterBank(rec.sample_rate, fo);
  const std::vector<double> bands = nvh::BandMeanSquares(bank, p);
  const nvh::BandSpectrum fft = nvh::FftBandLevels(p, rec.sample_rate, bank.bands);

  const std::string w(nvh::WeightingName(o.frequency)), t(nvh::TimeWeightingName(o.time));
  report::Report rep;
  rep.title = "Sound levels of " + rec.source + " (IEC 61672-1 class 1 meter, IEC 61260-1 bands)";
  auto& j = rep.data;
  j.Text("format", rec.format)
      .Add("sample_rate", rec.sample_rate, D::kFrequency, "Hz")
      .Integer("channel", a.channel)
      .Integer("channels", rec.channels)
      .Add("duration", l.duration, D::kTime, "s")
      .Number("calibration_Pa_per_unit", k, 8)
      .Text("calibration", method)
      .Number("L" + w + "eq_dB", l.leq, 5)
      .Number("LZeq_dB", l.leq_z, 5)
      .Number("LCeq_dB", l.leq_c, 5)
      .Number("L" + w + "E_dB", l.sel, 5)
      .Number("L" + w + t + "max_dB", l.max, 5)
      .Number("L" + w + t + "min_dB", l.min, 5)
      .Number("LCpeak_dB", l.peak, 5)
      .Number("L" + w + "10_dB", l.l10, 5)
      .Number("L" + w + "50_dB", l.l50, 5)
      .Number("L" + w + "90_dB", l.l90, 5)
      .Add("fft_resolution", fft.resolution, D::kFrequency, "Hz")
      .Integer("fft_segments", static_cast<std::int64_t>(fft.segments));
  rep.AddHeadline("L" + w + "eq,T", {"L" + w + "eq_dB"}, "dB over " + FormatQuantity(l.duration, D::kTime, "s"))
      .AddHeadline("LZeq, LCeq", {"LZeq_dB", "LCeq_dB"}, "dB")
      .AddHeadline("L" + w + t + "max, L" + w + t + "min", {"L" + w + t + "max_dB", "L" + w + t + "min_dB"}, "dB")
      .AddHeadline("LCpeak", {"LCpeak_dB"}, "dB")
      .AddHeadline("Sound exposure level L" + w + "E", {"L" + w + "E_dB"}, "dB")
      .AddHeadline("L" + w + "10, L" + w + "50, L" + w + "90",
                   {"L" + w + "10_dB", "L" + w + "50_dB", "L" + w + "90_dB"}, "dB")
      .AddHeadline("Calibration", {"calibration_Pa_per_unit"}, "Pa per full-scale unit (" + method + ")");

  auto& rows = j.Rows("bands");
  std::vector<double> z_levels;
  for (std::size_t i = 0; i < bank.bands.size(); ++i) {
    const nvh::OctaveBand& b = bank.bands[i];
    const double lz = nvh::MeanSquareLevel(bands[i]);
    z_levels.push_back(lz);
    rows.Row()
        .Add("nominal_frequency", b.nominal, D::kFrequency, "Hz")
        .Add("mid_frequency", b.mid, D::kFrequency, "Hz")
        .Add("lower_frequency", b.lower, D::kFrequency, "Hz")
        .Add("upper_frequency", b.upper, D::kFrequency, "Hz")
        .Number("level_dB", lz, 4)
        .Number("level_" + w + "_dB", lz + nvh::AnalogueWeightingDb(o.frequency, b.mid), 4)
        .Number("fft_level_dB", nvh::MeanSquareLevel(fft.mean_square[i]), 4);
  }
  rep.tables.push_back({std::string(a.bands == "third" ? "Third-octave" : "Octave") +
                            " band levels (Z: filter bank; " + w + ": the same with the weighting at mid-band; FFT: "
                            "narrow-band spectrum summed over the band)",
                        "bands",
                        {{"nominal_frequency", "band (Hz)"},
                         {"level_dB", "LZ (dB)"},
                         {"level_" + w + "_dB", "L" + w + " (dB)"},
                         {"fft_level_dB", "FFT LZ (dB)"}}});
  rep.curves.push_back({"spectrum", "Band levels against the nominal mid-band frequency", "bands", "nominal_frequency",
                        {"level_dB", "level_" + w + "_dB"}, "band level (dB re 20 uPa)", {}, {}});
  auto& trace = j.Rows("level_time");
  for (std::size_t i = 0; i < l.time.size(); ++i)
    trace.Row().Add("time", l.time[i], D::kTime, "s").Number("level_dB", l.level[i], 4);
  rep.curves.push_back({"level", "L" + w + t + " against time", "level_time", "time", {"level_dB"},
                        "L" + w + t + " (dB re 20 uPa)", {}, {}});
  // Narrow band: the PSD in dB re (20 uPa)^2/Hz, at most 2000 points (every k-th bin).
  auto& narrow = j.Rows("narrowband");
  const std::size_t stride = std::max<std::size_t>(1, fft.psd.size() / 2000);
  for (std::size_t i = 0; i < fft.psd.size(); i += stride)
    narrow.Row().Add("frequency", fft.frequency[i], D::kFrequency, "Hz").Number("psd_dB_per_Hz",
                                                                               nvh::MeanSquareLevel(fft.psd[i]), 4);
  rep.curves.push_back({"narrowband", "Narrow-band spectrum (Welch, Hann, half overlap)", "narrowband", "frequency",
                        {"psd_dB_per_Hz"}, "PSD (dB re (20 uPa)^2/Hz)", {}, {}});
  if (trimmed)
    rep.warnings.push_back("the bands stop at " + text::FormatNumber(fo.highest) + " Hz: higher ones do not fit below "
                           "0.49 times the sample rate");
  if (l.peak > 0.0 && !rec.in_pascal) {
    double m = 0.0;
    for (double v : rec.samples) m = std::max(m, std::abs(v));
    if (m >= 0.999) rep.warnings.push_back("the recording reaches full scale: it may be clipped");
  }
  rep.assumptions.push_back("frequency weighting " + w + " and time weighting " + t + " as IEC 61672-1 (digital, "
                            "class 1 to 10 kHz); bands by order-3 Butterworth filters (class 1, IEC 61260-1)");
  rep.assumptions.push_back("band levels are the Leq of each band over the whole recording; the meter starts from "
                            "rest, L" + w + t + "min and the percentiles skip its first 10 time constants");
  return rep;
}

void AddAnalyse(CLI::App& sound) {
  auto* c = sound.add_subcommand("analyse",
                                 "Sound level meter of a recording (WAV, FLAC or CSV time,pressure): Leq, SEL, Lmax, "
                                 "Lmin, LCpeak, L10/L50/L90, third-octave or octave spectrum, level against time");
  auto a = std::make_shared<AnalyseArgs>();
  c->add_option("recording", a->recording, "Recording: WAV, FLAC (libsndfile) or CSV (time s, pressure Pa)")
      ->required();
  c->add_option("--calibration", a->calibration, "Calibrator recording (same chain) of --calibrator-level");
  c->add_option("--calibrator-level", a->calibrator_level, "Level of the calibrator, [60, 140] dB")
      ->capture_default_str();
  c->add_option("--sensitivity", a->sensitivity, "Pressure of full scale (sample value 1), e.g. \"25 Pa\"");
  c->add_option("--channel", a->channel, "Channel of the file, from 1")->capture_default_str();
  c->add_option("--bands", a->bands, "third or octave")->capture_default_str();
  c->add_option("--weighting", a->weighting, "Frequency weighting A, C or Z")->capture_default_str();
  c->add_option("--time-weighting", a->time_weighting, "Time weighting F, S or I")->capture_default_str();
  c->add_option("--interval", a->interval, "Interval of the level-against-time curve")->capture_default_str();
  c->add_option("--lowest", a->lowest, "Lowest band (nominal)")->capture_default_str();
  c->add_option("--highest", a->highest, "Highest band (nominal)")->capture_default_str();
  AddOutputOptions(c, a->common);
  c->callback([a] {
    report::Report rep = AnalyseReport(*a);
    rep.sources.push_back(report::SourceFile("recording", a->recording));
    if (!a->calibration.empty()) rep.sources.push_back(report::SourceFile("calibrator recording", a->calibration));
    Emit(rep, a->common);
  });
}

void Register(CLI::App& app) {
  auto* sound = app.add_subcommand("sound",
                                   "Acoustics (book sections 5.2-5.4): the sound level meter of a recording and "
                                   "calculators. Subcommands: analyse, add, background, room, field");
  sound->require_subcommand(1, 1);
  AddAnalyse(*sound);
}

const CommandRegistration kRegistration(110, Register);

}  // namespace
}  // namespace chassis::cli
