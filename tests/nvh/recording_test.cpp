#include "chassis/nvh/recording.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/sound_level_meter.hpp"

namespace chassis::nvh {
namespace {

std::string Scratch(const std::string& name) { return std::string(::testing::TempDir()) + "chassis_nvh_" + name; }

std::vector<double> Sine(double amplitude, double f, double seconds, double fs) {
  std::vector<double> x(static_cast<std::size_t>(seconds * fs));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = amplitude * std::sin(2.0 * kPi * f * static_cast<double>(i) / fs);
  return x;
}

// A WAV written through libsndfile reads back sample for sample (32-bit float: 6e-8 relative); FLAC (24-bit) to
// its quantisation step 2^-23.
TEST(Recording, WavAndFlacRoundTrip) {
  const std::vector<double> x = Sine(0.5, 440.0, 0.5, 48000.0);
  for (const std::string name : {"round_trip.wav", "round_trip.flac"}) {
    const std::string path = Scratch(name);
    WriteSoundFile(path, x, 48000.0);
    const Recording r = ReadRecording(path);
    EXPECT_EQ(r.sample_rate, 48000.0);
    EXPECT_EQ(r.channels, 1);
    EXPECT_FALSE(r.in_pascal);
    ASSERT_EQ(r.samples.size(), x.size());
    const double tol = name.find("flac") != std::string::npos ? 1.2e-7 : 6e-8;
    for (std::size_t i = 0; i < x.size(); i += 97) EXPECT_NEAR(r.samples[i], x[i], tol) << i;
    EXPECT_EQ(r.format, name.find("flac") != std::string::npos ? "FLAC" : "WAV");
    std::remove(path.c_str());
  }
}

// Calibration by a 94 dB calibrator recording: a calibrator at 0.5 full scale (rms 0.354) gives 1.0024 Pa / 0.3536 =
// 2.835 Pa per unit; a measurement at one tenth of that amplitude then reads 74 dB (closed form: -20 dB).
TEST(Recording, CalibratorRecordingSetsTheLevel) {
  const std::string cal = Scratch("calibrator.wav"), meas = Scratch("measurement.wav");
  WriteSoundFile(cal, Sine(0.5, 1000.0, 2.0, 48000.0), 48000.0);
  WriteSoundFile(meas, Sine(0.05, 1000.0, 2.0, 48000.0), 48000.0);
  const double k = CalibrationFromCalibrator(ReadRecording(cal), 94.0);
  EXPECT_NEAR(k, 20e-6 * std::pow(10.0, 94.0 / 20.0) / (0.5 / std::sqrt(2.0)), 1e-6 * k);
  const SoundLevels l = MeasureSoundLevels(ToPressure(ReadRecording(meas), k), 48000.0);
  EXPECT_NEAR(l.leq_z, 74.0, 0.01);
  std::remove(cal.c_str());
  std::remove(meas.c_str());
}

// CSV of time and pressure (a header line allowed): the sample rate from the times, the samples in Pa.
TEST(Recording, CsvTimeAndPressure) {
  const std::string path = Scratch("pressure.csv");
  {
    std::ofstream f(path);
    f << "time_s,pressure_Pa\n";
    for (int i = 0; i < 1000; ++i) f << i / 8000.0 << "," << std::sin(i * 0.1) << "\n";
  }
  const Recording r = ReadRecording(path);
  EXPECT_TRUE(r.in_pascal);
  EXPECT_NEAR(r.sample_rate, 8000.0, 1e-6);
  EXPECT_EQ(r.samples.size(), 1000u);
  EXPECT_THROW(ToPressure(r, 2.0), InputError);
  std::remove(path.c_str());
}

TEST(Recording, BadFilesAreNamedInTheMessage) {
  const std::string missing = Scratch("missing.wav");
  try {
    ReadRecording(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot read it as a sound file"), std::string::npos) << e.what();
  }
  const std::string bad = Scratch("bad.csv");
  {
    std::ofstream f(bad);
    f << "t,p\n0,1\n0.1,x\n";
  }
  try {
    ReadRecording(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":3: expected two numbers"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(bad);
    for (int i = 0; i < 20; ++i) f << (i < 10 ? i : 2 * i) * 0.001 << ",0\n";
  }
  EXPECT_THROW(ReadRecording(bad), InputError);  // uneven times
  const std::string text = Scratch("not_sound.wav");
  {
    std::ofstream f(text);
    f << "this is not a sound file\n";
  }
  EXPECT_THROW(ReadRecording(text), InputError);
  const std::string wav = Scratch("unsteady.wav");
  std::vector<double> x = Sine(0.5, 1000.0, 1.0, 48000.0);
  for (std::size_t i = x.size() / 2; i < x.size(); ++i) x[i] *= 0.5;
  WriteSoundFile(wav, x, 48000.0);
  EXPECT_THROW(CalibrationFromCalibrator(ReadRecording(wav), 94.0), InputError);
  EXPECT_THROW(ReadRecording(wav, 1), InputError);
  for (const std::string& p : {bad, text, wav}) std::remove(p.c_str());
}

}  // namespace
}  // namespace chassis::nvh
