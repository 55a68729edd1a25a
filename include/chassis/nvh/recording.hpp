#pragma once
/// @file
/// Sound recordings as the acoustics code reads them: WAV, FLAC (and the other formats of libsndfile) and CSV
/// (time in s, pressure in Pa). Sound files hold numbers relative to full scale (libsndfile normalises integer
/// samples to [-1, 1)); they become pressures through a calibration: a sensitivity (Pa per full-scale unit) or a
/// recording of a sound calibrator of known level (IEC 60942: 94 dB, or 114 dB, at 1 kHz) made with the same
/// chain, whose rms value then stands for that level:
///   pascal_per_unit = p_ref 10^(L_cal / 20) / rms(calibrator samples).
/// A recording is read whole into memory, at most 2^26 samples per channel (23 min at 48 kHz, 512 MB).

#include <string>
#include <vector>

namespace chassis::nvh {

struct Recording {
  std::string source;           ///< the path it was read from
  std::string format;           ///< "WAV", "FLAC", "CSV", ... (libsndfile's major format name)
  double sample_rate = 0.0;     ///< Hz
  int channels = 1;             ///< channels in the file
  int channel = 0;              ///< the channel read, from 0
  bool in_pascal = false;       ///< true for CSV (already Pa); false for sound files (full-scale units)
  std::vector<double> samples;  ///< the channel's samples
};

/// Reads one channel of a recording: CSV by the extension .csv, any other through libsndfile.
/// @param channel  from 0, below the file's channel count
/// @throws chassis::InputError naming the file on a missing or unreadable file, an unknown format, a bad channel,
///         a CSV line that is not two numbers, non-uniform CSV times, too few (< 16) or too many samples
Recording ReadRecording(const std::string& path, int channel = 0);

/// Writes a mono sound file through libsndfile (values relative to full scale, clipped to [-1, 1]): FLAC (24-bit)
/// for the extension .flac, otherwise WAV (32-bit float).
/// @throws chassis::InputError when the file cannot be written or the sample rate is outside [1000, 1e6] Hz
void WriteSoundFile(const std::string& path, const std::vector<double>& samples, double sample_rate);

/// The calibration factor in Pa per full-scale unit from a calibrator recording of level L_cal: the rms of the
/// middle 80 % of the recording (the ends may hold the handling of the calibrator).
/// @param calibrator  a sound-file recording (not CSV), at least 0.5 s long
/// @param level       L_cal in dB, in [60, 140] (94 or 114 for standard calibrators)
/// @throws chassis::InputError when the recording is short, silent or unsteady (the rms of its two halves differ by
///         more than 0.5 dB, which a steady calibrator tone never does)
double CalibrationFromCalibrator(const Recording& calibrator, double level = 94.0);

/// The recording's samples in Pa: samples times `pascal_per_unit` (CSV: must be 1, the samples are Pa already).
/// @param pascal_per_unit  in (0, 1e6]
std::vector<double> ToPressure(const Recording& recording, double pascal_per_unit);

}  // namespace chassis::nvh
