#include "chassis/nvh/recording.hpp"

#include <sndfile.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/sound_field.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

namespace {

constexpr std::size_t kMaxSamples = std::size_t{1} << 26;

bool EndsWithCsv(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".csv";
}

// Parses one number of a CSV field; false unless the whole (trimmed) field is a finite number.
bool ParseField(std::string_view field, double& value) {
  while (!field.empty() && std::isspace(static_cast<unsigned char>(field.front()))) field.remove_prefix(1);
  while (!field.empty() && std::isspace(static_cast<unsigned char>(field.back()))) field.remove_suffix(1);
  if (field.empty()) return false;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), value);
  return r.ec == std::errc() && r.ptr == field.data() + field.size() && std::isfinite(value);
}

Recording ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the file");
  Recording r;
  r.source = path;
  r.format = "CSV";
  r.in_pascal = true;
  std::vector<double> time;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::size_t comma = line.find(',');
    double t = 0.0, p = 0.0;
    const bool ok = comma != std::string::npos && ParseField(std::string_view(line).substr(0, comma), t) &&
                    ParseField(std::string_view(line).substr(comma + 1), p);
    if (!ok) {
      if (time.empty() && number == 1) continue;  // a header line
      throw InputError(path + ":" + std::to_string(number) + ": expected two numbers, time in s and pressure in Pa "
                       "(\"0.001,0.25\"), got \"" + line.substr(0, 60) + "\"");
    }
    if (time.size() >= kMaxSamples)
      throw InputError(path + ": more than " + std::to_string(kMaxSamples) + " samples; split the recording");
    time.push_back(t);
    r.samples.push_back(p);
  }
  if (time.size() < 16)
    throw InputError(path + ": " + std::to_string(time.size()) + " samples; a recording needs at least 16");
  const double span = time.back() - time.front();
  const double dt = span / static_cast<double>(time.size() - 1);
  if (!(dt > 0.0)) throw InputError(path + ": the times do not increase");
  // Every time within half a step of the uniform grid t0 + i dt: rounded times pass, gaps and jitter do not.
  for (std::size_t i = 1; i < time.size(); ++i)
    if (std::abs(time[i] - time.front() - static_cast<double>(i) * dt) > 0.5 * dt)
      throw InputError(path + ": the samples are not evenly spaced in time (row " + std::to_string(i + 1) + " at " +
                       text::FormatNumber(time[i]) + " s is more than half a step from " +
                       text::FormatNumber(time.front() + static_cast<double>(i) * dt) + " s of a constant step " +
                       text::FormatNumber(dt) + " s); resample to a constant rate");
  r.sample_rate = 1.0 / dt;
  return r;
}

struct SndFile {
  SNDFILE* file = nullptr;
  ~SndFile() {
    if (file) sf_close(file);
  }
};

}  // namespace

Recording ReadRecording(const std::string& path, int channel) {
  if (channel < 0) throw InputError("channel " + std::to_string(channel + 1) + ": channels count from 1");
  if (EndsWithCsv(path)) {
    if (channel != 0) throw InputError(path + ": a CSV recording has one channel (time, pressure)");
    return ReadCsv(path);
  }
  SF_INFO info{};
  SndFile f;
  f.file = sf_open(path.c_str(), SFM_READ, &info);
  if (!f.file) throw InputError(path + ": cannot read it as a sound file (" + sf_strerror(nullptr) + ")");
  if (channel >= info.channels)
    throw InputError(path + ": channel " + std::to_string(channel + 1) + " asked for, the file has " +
                     std::to_string(info.channels));
  if (info.frames < 16 || static_cast<std::size_t>(info.frames) > kMaxSamples)
    throw InputError(path + ": " + std::to_string(info.frames) + " frames; between 16 and " +
                     std::to_string(kMaxSamples) + " are read");
  if (static_cast<std::size_t>(info.frames) * static_cast<std::size_t>(info.channels) > 4 * kMaxSamples)
    throw InputError(path + ": too many channels and frames to read at once");
  Recording r;
  r.source = path;
  SF_FORMAT_INFO format{};
  format.format = info.format & SF_FORMAT_TYPEMASK;
  r.format = sf_command(nullptr, SFC_GET_FORMAT_INFO, &format, sizeof format) == 0 && format.name ? format.name : "sound file";
  r.format = r.format.substr(0, r.format.find(' '));
  r.sample_rate = info.samplerate;
  r.channels = info.channels;
  r.channel = channel;
  // Frames in blocks, one channel kept.
  std::vector<double> block(4096 * static_cast<std::size_t>(info.channels));
  r.samples.reserve(static_cast<std::size_t>(info.frames));
  for (;;) {
    const sf_count_t got = sf_readf_double(f.file, block.data(), 4096);
    if (got <= 0) break;
    for (sf_count_t i = 0; i < got; ++i) r.samples.push_back(block[static_cast<std::size_t>(i * info.channels + channel)]);
  }
  if (r.samples.size() < 16) throw InputError(path + ": the sound data could not be read");
  for (double v : r.samples)
    if (!std::isfinite(v)) throw InputError(path + ": the recording holds a sample that is not a finite number");
  return r;
}

void WriteSoundFile(const std::string& path, const std::vector<double>& samples, double sample_rate) {
  detail::CheckRange("sample rate", sample_rate, 1000.0, 1e6, "Hz");
  SF_INFO info{};
  info.samplerate = static_cast<int>(std::lround(sample_rate));
  info.channels = 1;
  const bool flac = path.size() >= 5 && path.compare(path.size() - 5, 5, ".flac") == 0;
  info.format = flac ? (SF_FORMAT_FLAC | SF_FORMAT_PCM_24) : (SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  SndFile f;
  f.file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!f.file) throw InputError(path + ": cannot write the sound file (" + sf_strerror(nullptr) + ")");
  std::vector<double> clipped(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) clipped[i] = std::clamp(samples[i], -1.0, 1.0);
  if (sf_writef_double(f.file, clipped.data(), static_cast<sf_count_t>(clipped.size())) !=
      static_cast<sf_count_t>(clipped.size()))
    throw InputError(path + ": writing the sound file failed");
}

double CalibrationFromCalibrator(const Recording& c, double level) {
  detail::CheckRange("calibrator level", level, 60.0, 140.0, "dB");
  if (c.in_pascal) throw InputError(c.source + ": a calibrator recording is a sound file (WAV, FLAC), not CSV");
  if (static_cast<double>(c.samples.size()) < 0.5 * c.sample_rate)
    throw InputError(c.source + ": the calibrator recording lasts " +
                     text::FormatNumber(static_cast<double>(c.samples.size()) / c.sample_rate) +
                     " s; record at least 0.5 s of the calibrator tone");
  const std::size_t n = c.samples.size(), a = n / 10, b = n - n / 10, mid = (a + b) / 2;
  double first = 0.0, second = 0.0;
  for (std::size_t i = a; i < mid; ++i) first += c.samples[i] * c.samples[i];
  for (std::size_t i = mid; i < b; ++i) second += c.samples[i] * c.samples[i];
  first /= static_cast<double>(mid - a);
  second /= static_cast<double>(b - mid);
  if (!(first > 1e-20 && second > 1e-20)) throw InputError(c.source + ": the calibrator recording is silent");
  const double change = 10.0 * std::log10(second / first);
  if (std::abs(change) > 0.5)
    throw InputError(c.source + ": the calibrator level changes by " + text::FormatNumber(change, 3) +
                     " dB between the two halves of the recording; a calibrator tone is steady (record it again)");
  const double rms = std::sqrt((first + second) / 2.0);
  return kReferencePressure * std::pow(10.0, level / 20.0) / rms;
}

std::vector<double> ToPressure(const Recording& r, double pascal_per_unit) {
  detail::CheckPositive("calibration", pascal_per_unit, 1e6, "Pa per full-scale unit");
  if (r.in_pascal && pascal_per_unit != 1.0)
    throw InputError(r.source + ": a CSV recording is in Pa already; it takes no calibration");
  std::vector<double> p(r.samples.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = r.samples[i] * pascal_per_unit;
  return p;
}

}  // namespace chassis::nvh
