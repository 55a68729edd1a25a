#pragma once
/// @file
/// Time weightings of sound level meters (IEC 61672-1:2013, clause 5.8): the exponential running mean of the
/// squared (frequency-weighted) pressure,
///   p_tau^2(t) = 1/tau integral_{-inf}^{t} p^2(xi) e^{-(t - xi)/tau} d xi,
/// with tau = 0.125 s (F, fast) or 1 s (S, slow). I (impulse, IEC 60804, no longer in 61672) is a 35 ms exponential
/// mean followed by a peak detector that decays with a 1.5 s time constant (2.9 dB/s). Sampled, the running mean
/// is the exact solution for a squared pressure held over each sample interval dt:
///   y_n = y_{n-1} e^{-dt/tau} + (1 - e^{-dt/tau}) p_n^2,  y_{-1} = 0 (the meter starts from rest).

#include <string_view>
#include <vector>

namespace chassis::nvh {

enum class TimeWeighting { kFast, kSlow, kImpulse };

/// "F", "S" or "I".
std::string_view TimeWeightingName(TimeWeighting w);

/// Parses F, S or I (or fast, slow, impulse).
/// @throws chassis::InputError naming the accepted values
TimeWeighting ParseTimeWeighting(std::string_view text);

/// The (rise) time constant in s: 0.125, 1 or 0.035.
double TimeConstant(TimeWeighting w);

/// The time-weighted mean square p_tau^2 in Pa^2 at every sample of a pressure signal in Pa.
/// @param pressure     samples in Pa, finite
/// @param sample_rate  fs in Hz, in [100, 1e6]
/// @throws chassis::InputError on a bad sample rate or a non-finite sample
std::vector<double> TimeWeightedMeanSquare(const std::vector<double>& pressure, double sample_rate, TimeWeighting w);

/// The same into `out` (resized; its capacity is reused, so that repeated runs allocate nothing).
void TimeWeightedMeanSquare(const std::vector<double>& pressure, double sample_rate, TimeWeighting w,
                            std::vector<double>& out);

}  // namespace chassis::nvh
