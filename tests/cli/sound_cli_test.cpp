// chassis sound analyse|add|background|room|field end to end: the calibrated levels of the example recordings and of
// a CSV tone against closed forms, the calculators against the book's relations, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

const std::string kExamples = std::string(CHASSIS_SOURCE_DIR) + "/examples/nvh/";

// The calibrator recording analysed with itself as the calibration reads its own 94 dB (identity, to the filter
// start-up: 0.01 dB), in the 1 kHz band too (the band filter is 0 dB at mid-band; 0.05 dB for its skirts and the
// FFT's Hann leakage).
TEST(SoundCli, CalibratorReadsItsOwnLevel) {
  const CliRun r = Chassis("sound analyse " + kExamples + "cal94.wav --calibration " + kExamples + "cal94.wav --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["LZeq_dB"].get<double>(), 94.0, 0.01);
  EXPECT_NEAR(j["LAeq_dB"].get<double>(), 94.0, 0.02);
  // 0.25 of full scale at 94 dB: 20 uPa 10^(94/20) / (0.25 / sqrt 2) = 5.670 Pa per unit (16-bit rounding: 1e-4).
  EXPECT_NEAR(j["calibration_Pa_per_unit"].get<double>(), 20e-6 * std::pow(10.0, 4.7) / (0.25 / std::sqrt(2.0)), 1e-3);
  bool found = false;
  for (const auto& b : j["bands"])
    if (b["nominal_frequency_Hz"].get<double>() == 1000.0) {
      found = true;
      EXPECT_NEAR(b["level_dB"].get<double>(), 94.0, 0.05);
      EXPECT_NEAR(b["fft_level_dB"].get<double>(), 94.0, 0.05);
    }
  EXPECT_TRUE(found);
  // 16 kHz sampling: the bands stop at 6.3 kHz (its upper edge 7.08 kHz below 0.49 fs) and the report says so.
  EXPECT_EQ(j["bands"].back()["nominal_frequency_Hz"].get<double>(), 6300.0);
}

// The idle recording (examples/nvh/make_recordings.py): its firing frequency 26.7 Hz lies in the 25 Hz band, the
// loudest third octave; with --sensitivity the level scales by 20 log10 of the ratio (identity).
TEST(SoundCli, IdleRecordingSpectrumAndSensitivity) {
  const auto a = nlohmann::json::parse(
      Chassis("sound analyse " + kExamples + "idle.wav --calibration " + kExamples + "cal94.wav --json").out);
  double loudest = -1e9, at = 0.0;
  for (const auto& b : a["bands"])
    if (b["level_dB"].get<double>() > loudest) loudest = b["level_dB"].get<double>(), at = b["nominal_frequency_Hz"];
  EXPECT_EQ(at, 25.0);
  const double k = a["calibration_Pa_per_unit"].get<double>();
  const auto b = nlohmann::json::parse(
      Chassis("sound analyse " + kExamples + "idle.wav --sensitivity \"" + std::to_string(2 * k) + " Pa\" --json").out);
  EXPECT_NEAR(b["LZeq_dB"].get<double>() - a["LZeq_dB"].get<double>(), 20.0 * std::log10(2.0), 1e-4);
  EXPECT_LT(a["LAeq_dB"].get<double>(), a["LZeq_dB"].get<double>() - 20.0);  // A weighting at 27-200 Hz
}

// A CSV tone of 1 Pa rms at 1 kHz (8 kHz sampling): LZeq = 20 log10(1 / 20e-6) = 93.98 dB; the curves come as CSV.
TEST(SoundCli, CsvRecordingInPascal) {
  const std::string path = Scratch("tone.csv");
  {
    std::ofstream f(path);
    f.precision(10);
    f << "time_s,pressure_Pa\n";
    for (int i = 0; i < 16000; ++i) f << i / 8000.0 << "," << std::sqrt(2.0) * std::sin(2 * M_PI * 1000 * i / 8000.0) << "\n";
  }
  const CliRun r = Chassis("sound analyse " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["LZeq_dB"].get<double>(), 93.98, 0.01);
  const CliRun c = Chassis("sound analyse " + path + " --csv --curve spectrum");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out.substr(0, c.out.find('\n')).substr(0, 21), "nominal_frequency_Hz,");
  std::remove(path.c_str());
}

// Calculators: 80 + 83 dB = 84.76 dB; 90 dB over 85 dB background leaves 88.35 dB; c = 343.2 m/s at 20 degC.
TEST(SoundCli, Calculators) {
  const auto add = nlohmann::json::parse(Chassis("sound add 80dB \"83 dB\" --json").out);
  EXPECT_NEAR(add["total_dB"].get<double>(), 84.76, 0.005);
  const auto bg = nlohmann::json::parse(Chassis("sound background 90dB 85dB --json").out);
  EXPECT_NEAR(bg["source_dB"].get<double>(), 88.35, 0.005);
  EXPECT_FALSE(bg["valid"].get<bool>());
  const auto field = nlohmann::json::parse(Chassis("sound field --level 80dB --distance \"5 m\" --q 2 --json").out);
  EXPECT_NEAR(field["speed_of_sound_m_s"].get<double>(), 343.2, 0.05);
  EXPECT_NEAR(field["intensity_minus_pressure_level_dB"].get<double>(), -0.14, 0.005);
  // Eq. 5.18 with rho c = 413.3: 80 + 20 log10 5 + 10.99 - 3.01 - 0.14 = 101.82 dB.
  EXPECT_NEAR(field["power_level_dB"].get<double>(), 101.82, 0.01);
  const auto room = nlohmann::json::parse(Chassis("sound room --volume \"240 m^3\" --surface \"80 m^2:0.1\" --surface "
                                                  "\"80 m^2:0.6\" --surface \"108 m^2:0.05\" --power-level 90dB --json")
                                              .out);
  // Sabine: 24 ln10 240 / (343.2 61.4) = 0.6296 s.
  EXPECT_NEAR(room["sabine_reverberation_time_s"].get<double>(), 24 * std::log(10.0) * 240 / (343.2 * 61.4), 1e-3);
  EXPECT_EQ(room["field"].size(), 61u);
}

TEST(SoundCli, BadInputExitsTwo) {
  ExpectBadInput("sound analyse " + Scratch("missing.wav") + " --sensitivity \"1 Pa\"", "cannot read it as a sound file");
  ExpectBadInput("sound analyse " + kExamples + "idle.wav", "give --calibration CAL.wav");
  ExpectBadInput("sound analyse " + kExamples + "idle.wav --sensitivity 1", "--sensitivity 1");
  ExpectBadInput("sound analyse " + kExamples + "idle.wav --sensitivity \"1 Pa\" --bands fifth", "--bands fifth");
  const std::string csv = Scratch("calibrator.csv");
  {
    std::ofstream f(csv);
    for (int i = 0; i < 100; ++i) f << i / 8000.0 << ",0.1\n";
  }
  ExpectBadInput("sound analyse " + kExamples + "idle.wav --calibration " + csv,
                 "a calibrator recording is a sound file (WAV, FLAC), not CSV");
  std::remove(csv.c_str());
  ExpectBadInput("sound analyse " + kExamples + "idle.wav --sensitivity \"1 Pa\" --weighting B", "give A, C or Z");
  ExpectBadInput("sound add 80dBx", "give a level in dB");
  ExpectBadInput("sound add 300dB", "is outside the allowed range [-100, 250] dB");
  ExpectBadInput("sound background 80dB 85dB", "is not below the total level");
  ExpectBadInput("sound room --volume \"240 m^3\" --surface \"80 m^2\"", "give area:absorption");
  ExpectBadInput("sound field --temperature 20", "give a temperature with its unit");
}

}  // namespace
}  // namespace chassis::cli::testing
