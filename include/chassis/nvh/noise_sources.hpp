#pragma once
/// @file
/// Frequencies of the automotive noise sources and a speech criterion (book sections 5.6-5.7).
///   firing frequency of a four-stroke engine of z cylinders at n rev/s:  f = z n / 2  (order z/2; two-stroke: z n)
///   engine order q at n rev/s:                                           f = q n
///   gear mesh frequency of a wheel of z teeth at n rev/s:                f_m = z n, harmonics h f_m, and sidebands
///     h f_m +/- k n_shaft from the shaft speeds (eccentricity and run-out modulate the mesh)
///   speech interference level (ANSI S3.14-1977; the four-band form of ISO 9921):
///     SIL4 = arithmetic mean of the octave-band levels at 500, 1000, 2000 and 4000 Hz.

#include <vector>

namespace chassis::nvh {

/// Firing frequency in Hz.
/// @param cylinders  z, in [1, 32]
/// @param speed      crank speed in rad/s, in (0, 2000]
/// @param strokes    2 or 4
/// @throws chassis::InputError when a parameter is out of range
double FiringFrequency(int cylinders, double speed, int strokes = 4);

/// Frequency of engine order q (per revolution, > 0, at most 100) at a crank speed in rad/s.
double EngineOrderFrequency(double order, double speed);

/// Gear mesh harmonics with their sidebands, in Hz, ascending: h f_m + k f_shaft for h = 1..harmonics and
/// k = -sidebands..sidebands (only those > 0).
/// @param teeth       z of the gear on the shaft, in [1, 1000]
/// @param shaft_speed rad/s, in (0, 1e4]
/// @param harmonics   in [1, 20]
/// @param sidebands   in [0, 10]
std::vector<double> GearMeshFrequencies(int teeth, double shaft_speed, int harmonics = 3, int sidebands = 2);

/// Four-band speech interference level in dB from the octave-band levels at 500, 1000, 2000 and 4000 Hz.
double SpeechInterferenceLevel(double l500, double l1000, double l2000, double l4000);

}  // namespace chassis::nvh
