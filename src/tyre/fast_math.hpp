#pragma once
// Internal: atan, sin, cos, tan, exp and log within a few ulp of the C library's, written once for a scalar
// (double) and for a vector of doubles (lanes.hpp), without branches or table look-ups, so that the points of
// the batch kernel are computed with vector instructions. The C library's routines are calls the vectoriser
// cannot look into, and the combined-slip Magic Formula makes about forty-five of them per point. The scalar and
// vector forms perform the same IEEE operations in the same order, so they give the same bits.
// tests/tyre/fast_math_test.cpp checks them against <cmath> over wide argument ranges.
//
// atan: atan(-x) = -atan(x); then |x| goes to the nearest of the centres tan(k pi/16), k = 0..7 (chosen by
// masks, not an index), or past the last to pi/2 - atan(1/|x|), which leaves |u| <= tan(pi/32) for the odd
// Taylor series to u^17; one division. The constants are tan(k pi/16), tan((k + 1/2) pi/16) and k pi/16
// rounded to double. tan: x = k pi/2 + r with k the nearest integer to 2x/pi (rounded by adding
// 1.5 2^52, whose low bits then hold k mod 4) and r computed with pi/2 split in a 33-bit head (k times it is
// exact for |k| < 2^20) and a tail; then the Taylor series of sin r to r^15 and cos r to r^16 on |r| <= pi/4
// (remainders below 5e-17 and 3e-18), and the quadrant k mod 4. sin and cos: the same on half turns, one series
// (see FastSinReduced). The reductions are accurate for |x| < 1e5 (relative error a few ulp, except next to a
// zero of sin, cos or a pole of tan, where the head and tail of pi/2, together 7e-27 short, leave an absolute
// error of about 1e-26 (1 + |k|));
// beyond it, and for NaN, the callers use the C library. exp and log: see FastExpReduced and FastLogReduced.

#include <cmath>
#include <cstdint>

#include "kernel_isa.hpp"

namespace chassis::tyre::detail {
inline namespace CHASSIS_KERNEL_ISA {

inline constexpr double kHalfPi = 1.5707963267948966;
inline constexpr double kHalfPiHead = 1.5707963267341256;     // pi/2 to 33 significant bits (0x1.921fb544p+0)
inline constexpr double kHalfPiTail = 6.077100506506192e-11;  // pi/2 - head, to double precision
inline constexpr double kTwoOverPi = 0.6366197723675814;
inline constexpr double kRoundingShift = 6755399441055744.0;  // 1.5 2^52
inline constexpr double kFastTrigLimit = 1e5;  // |x| below which the reduced forms are accurate
inline constexpr std::int64_t kSignBit = INT64_MIN;
inline constexpr std::int64_t kMagnitudeBits = INT64_MAX;

// std::bit_cast without its function template: instantiated for the vector types in an AVX copy, an unoptimised
// build would emit it as a weak symbol compiled with AVX instructions (kernel_isa.hpp); the builtin emits none,
// and this wrapper lives in the copy's own namespace.
template <class To, class From>
inline To BitCast(const From& from) {
  return __builtin_bit_cast(To, from);
}

/// Bit-level access for a floating type: its integer twin (signed and unsigned), and masks (all ones or zero)
/// from comparisons.
template <class F>
struct FloatTraits;

template <>
struct FloatTraits<double> {
  using Int = std::int64_t;
  using UInt = std::uint64_t;
  static Int Bits(double x) { return BitCast<Int>(x); }
  static double FromBits(Int i) { return BitCast<double>(i); }
  static Int Mask(bool condition) { return -static_cast<Int>(condition); }
  static double Splat(double c) { return c; }
};

// `a` where `mask` is zero, `b` where it is all ones: a ternary on doubles is a branch to the vectoriser.
template <class F, class I>
inline F Select(const F& a, const F& b, const I& mask) {
  using T = FloatTraits<F>;
  return T::FromBits((T::Bits(a) & ~mask) | (T::Bits(b) & mask));
}

// c[0] + x (c[1] + x (c[2] + ...)).
template <class F, int N>
inline F Horner(const F& x, const double (&c)[N]) {
  F r = FloatTraits<F>::Splat(c[N - 1]);
  for (int i = N - 2; i >= 0; --i) r = c[i] + x * r;
  return r;
}

// atan(k pi/16) = k pi/16 at the centres c_k = tan(k pi/16); a point goes to the centre of its sixteenth of a
// quarter turn, found by comparing with the boundaries tan((k + 1/2) pi/16).
inline constexpr double kAtanCentres[8] = {0.0, 0.198912367379658, 0.41421356237309503, 0.6681786379192989,
                                           1.0, 1.496605762665489, 2.414213562373095,   5.027339492125848};
inline constexpr double kAtanBounds[8] = {0.09849140335716425, 0.3033466836073424, 0.5345111359507917,
                                          0.8206787908286604,  1.2185035255879764, 1.8708684117893895,
                                          3.2965582089383205,  10.15317038760886};
inline constexpr double kAtanOffsets[9] = {0.0,
                                           0.19634954084936207,
                                           0.39269908169872414,
                                           0.5890486225480862,
                                           0.7853981633974483,
                                           0.9817477042468103,
                                           1.1780972450961724,
                                           1.3744467859455345,
                                           1.5707963267948966};

template <class F>
inline F FastAtanT(const F& x) {
  using T = FloatTraits<F>;
  const F ax = T::FromBits(T::Bits(x) & kMagnitudeBits);
  // atan(ax) = k pi/16 + atan(u), u = (ax - c_k) / (1 + ax c_k), |u| <= tan(pi/32); past the last boundary
  // atan(ax) = pi/2 + atan(-1/ax). One division.
  F offset = T::Splat(0.0), centre = T::Splat(0.0);
  for (int k = 1; k < 8; ++k) {
    const auto beyond = T::Mask(ax > kAtanBounds[k - 1]);
    offset = Select(offset, T::Splat(kAtanOffsets[k]), beyond);
    centre = Select(centre, T::Splat(kAtanCentres[k]), beyond);
  }
  const auto last = T::Mask(ax > kAtanBounds[7]);
  const F u = Select(ax - centre, T::Splat(-1.0), last) / Select(1.0 + ax * centre, ax, last);
  offset = Select(offset, T::Splat(kAtanOffsets[8]), last);
  // The odd Taylor series of atan to u^17: the remainder u^19/19 is below 4e-20 |u| for |u| <= 0.0985.
  const F w = u * u;
  const F series =
      u + u * w *
              (-1.0 / 3.0 +
               w * (1.0 / 5.0 +
                    w * (-1.0 / 7.0 +
                         w * (1.0 / 9.0 +
                              w * (-1.0 / 11.0 + w * (1.0 / 13.0 + w * (-1.0 / 15.0 + w * (1.0 / 17.0))))))));
  const F magnitude = offset + series;
  return T::FromBits((T::Bits(magnitude) & kMagnitudeBits) | (T::Bits(x) & kSignBit));
}

template <class F>
inline F SinKernel(const F& r) {  // sin r, |r| <= pi/4 (+ rounding)
  const F r2 = r * r;
  return r + r * r2 *
                 (-1.0 / 6.0 +
                  r2 * (1.0 / 120.0 +
                        r2 * (-1.0 / 5040.0 +
                              r2 * (1.0 / 362880.0 +
                                    r2 * (-1.0 / 39916800.0 +
                                          r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0)))))));
}

template <class F>
inline F CosKernel(const F& r) {  // cos r, |r| <= pi/4 (+ rounding)
  const F r2 = r * r;
  return 1.0 +
         r2 * (-0.5 + r2 * (1.0 / 24.0 +
                            r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0 +
                                                       r2 * (-1.0 / 3628800.0 +
                                                             r2 * (1.0 / 479001600.0 +
                                                                   r2 * (-1.0 / 87178291200.0 +
                                                                         r2 * (1.0 / 20922789888000.0))))))));
}

// x = k pi/2 + r: returns r and sets `quadrant` to k mod 4 (as integer bits).
template <class F, class I>
inline F ReduceQuarterTurns(const F& x, I& quadrant) {
  using T = FloatTraits<F>;
  const F shifted = x * kTwoOverPi + kRoundingShift;
  quadrant = T::Bits(shifted) & 3;
  const F k = shifted - kRoundingShift;
  return (x - k * kHalfPiHead) - k * kHalfPiTail;
}

// a or b by the low bit of `pick_b`, negated by the low bit of `negate`.
template <class F, class I>
inline F SelectNegate(const F& a, const F& b, const I& pick_b, const I& negate) {
  using T = FloatTraits<F>;
  return T::FromBits(T::Bits(Select(a, b, I(0 - (pick_b & 1)))) ^ ((negate & 1) << 63));
}

// sin and cos on half turns, one series for both: x = k pi + r for sin, x = (k + 1/2) pi + r for cos, with k
// rounded by the shift (its low bit is the parity of k) and pi split as pi/2 above, |r| <= pi/2 (+ rounding);
// then sin x = (-1)^k sin r and cos x = (-1)^(k+1) sin r, sin r by its odd Taylor series to r^21 (remainder
// about 1.3e-18 at pi/2). One series of eleven terms where the quarter-turn reduction needs both the sine and
// cosine series (seventeen) and a selection.
inline constexpr double kInvPi = 0.3183098861837907;
inline constexpr double kPiHead = 2.0 * kHalfPiHead;  // exact: the same 33 significant bits
inline constexpr double kPiTail = 2.0 * kHalfPiTail;
inline constexpr double kSinSeries[10] = {-1.0 / 6,
                                          1.0 / 120,
                                          -1.0 / 5040,
                                          1.0 / 362880,
                                          -1.0 / 39916800,
                                          1.0 / 6227020800,
                                          -1.0 / 1307674368000,
                                          1.0 / 355687428096000,
                                          -1.0 / 121645100408832000,
                                          1.0 / 51090942171709440000.0};

template <class F>
inline F HalfTurnSin(const F& r) {  // sin r, |r| <= pi/2 (+ rounding)
  const F r2 = r * r;
  return r + r * (r2 * Horner(r2, kSinSeries));
}

// For |x| < kFastTrigLimit.
template <class F>
inline F FastSinReduced(const F& x) {
  using T = FloatTraits<F>;
  const F shifted = x * kInvPi + kRoundingShift;
  const auto odd = T::Bits(shifted) & 1;
  const F k = shifted - kRoundingShift;
  const F r = (x - k * kPiHead) - k * kPiTail;
  return T::FromBits(T::Bits(HalfTurnSin(r)) ^ (odd << 63));
}
template <class F>
inline F FastCosReduced(const F& x) {
  using T = FloatTraits<F>;
  const F shifted = (x * kInvPi - 0.5) + kRoundingShift;  // k nearest to x/pi - 1/2 (within rounding: |r| stays ~pi/2)
  const auto even = (T::Bits(shifted) & 1) ^ 1;
  const F h = (shifted - kRoundingShift) + 0.5;  // k + 1/2, exact
  const F r = (x - h * kPiHead) - h * kPiTail;
  return T::FromBits(T::Bits(HalfTurnSin(r)) ^ (even << 63));
}
template <class F>
inline F FastTanReduced(const F& x) {
  typename FloatTraits<F>::Int q;
  const F r = ReduceQuarterTurns(x, q);
  const F s = SinKernel(r), c = CosKernel(r);
  return SelectNegate(s, c, q, q) / Select(c, s, decltype(q)(0 - (q & 1)));  // s / c, or -c / s
}
// tan x and cos x from one quarter-turn reduction: tan x is FastTanReduced's, bit for bit; cos x is from the
// quarter-turn series, within the same few ulp of the library as FastCosReduced but not always its bits.
template <class F>
inline void FastTanCosReduced(const F& x, F& tan_x, F& cos_x) {
  typename FloatTraits<F>::Int q;
  const F r = ReduceQuarterTurns(x, q);
  const F s = SinKernel(r), c = CosKernel(r);
  tan_x = SelectNegate(s, c, q, q) / Select(c, s, decltype(q)(0 - (q & 1)));
  cos_x = SelectNegate(c, s, q, (q + 1) >> 1);  // cos r, -sin r, -cos r, sin r
}

// exp: x = k ln2 + r with k the nearest integer to x/ln2 (the rounding shift again: the low bits of the
// shifted value are 2^51 + k) and r computed with ln2 split in a head whose multiples by |k| < 2^11 are exact
// and a tail; e^r by its Taylor series to r^13 on |r| <= ln2/2 (remainder below 5e-18), times 2^k put in the
// exponent bits. For |x| < kFastExpLimit, where 2^k is a normal number; beyond it, and for NaN, the callers
// use the C library.
inline constexpr double kLn2Head = 6.93147180369123816490e-01;  // ln 2 to 32 significant bits
inline constexpr double kLn2Tail = 1.90821492927058770002e-10;  // ln 2 - head
inline constexpr double kInvLn2 = 1.4426950408889634;
inline constexpr double kFastExpLimit = 708.0;
inline constexpr std::int64_t kExponentBias = 1023;
inline constexpr double kExpSeries[14] = {
    1.0,        1.0,         1.0 / 2,      1.0 / 6,       1.0 / 24,       1.0 / 120,       1.0 / 720,
    1.0 / 5040, 1.0 / 40320, 1.0 / 362880, 1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600, 1.0 / 6227020800};


template <class F>
inline F FastExpReduced(const F& x) {
  using T = FloatTraits<F>;
  const F shifted = x * kInvLn2 + kRoundingShift;
  const auto k_int = T::Bits(shifted) - T::Bits(T::Splat(kRoundingShift));
  const F k = shifted - kRoundingShift;
  const F r = (x - k * kLn2Head) - k * kLn2Tail;
  const F series = Horner(r, kExpSeries);
  return series * T::FromBits((k_int + kExponentBias) << 52);
}

// log: x = 2^e m with m in [sqrt(1/2), sqrt 2) taken from the bits; log m = 2 atanh(s), s = (m - 1)/(m + 1),
// |s| <= 0.1716, by its odd series to s^25 (remainder below 1e-18 of the result); log x = e ln2 + log m with
// the head and tail of ln 2. For positive normal x below infinity; otherwise the callers use the C library.
inline constexpr double kSqrtTwo = 1.4142135623730951;
inline constexpr double kTwoTo52 = 4503599627370496.0;
inline constexpr std::int64_t kMantissaBits = 0x000fffffffffffff;
inline constexpr std::int64_t kOneBits = 0x3ff0000000000000;  // the bits of 1.0
inline constexpr double kAtanhSeries[12] = {1.0 / 3,  1.0 / 5,  1.0 / 7,  1.0 / 9,  1.0 / 11, 1.0 / 13,
                                            1.0 / 15, 1.0 / 17, 1.0 / 19, 1.0 / 21, 1.0 / 23, 1.0 / 25};

template <class F>
inline F FastLogReduced(const F& x) {
  using T = FloatTraits<F>;
  const auto bits = T::Bits(x);
  // The biased exponent as a double, exactly: its integer in the low bits of 2^52 (x > 0, so no sign bit).
  const auto biased = BitCast<decltype(bits)>(BitCast<typename T::UInt>(bits) >> 52);
  F e = T::FromBits(biased | T::Bits(T::Splat(kTwoTo52))) - (kTwoTo52 + static_cast<double>(kExponentBias));
  F m = T::FromBits((bits & kMantissaBits) | kOneBits);  // in [1, 2)
  const auto high = T::Mask(m > kSqrtTwo);
  m = Select(m, m * 0.5, high);
  e = Select(e, e + 1.0, high);
  const F s = (m - 1.0) / (m + 1.0);
  const F w = s * s;
  const F series = 2.0 * s + 2.0 * s * (w * Horner(w, kAtanhSeries));
  return e * kLn2Head + (series + e * kLn2Tail);
}

inline constexpr double kFastLogMin = 2.2250738585072014e-308;  // the least normal number
inline constexpr double kFastLogMax = 1.7976931348623157e308;   // the greatest finite one

// Whether x is inside the range of the reduced forms, lo < x < hi (false for NaN).
inline bool FastExpInRange(double x) { return x > -kFastExpLimit && x < kFastExpLimit; }
inline bool FastLogInRange(double x) { return x > kFastLogMin && x < kFastLogMax; }

inline bool FastTrigInRange(double x) { return x > -kFastTrigLimit && x < kFastTrigLimit; }

inline double FastAtan(double x) { return FastAtanT(x); }
inline double FastSin(double x) { return FastTrigInRange(x) ? FastSinReduced(x) : std::sin(x); }
inline double FastCos(double x) { return FastTrigInRange(x) ? FastCosReduced(x) : std::cos(x); }
inline double FastTan(double x) { return FastTrigInRange(x) ? FastTanReduced(x) : std::tan(x); }
inline double FastExp(double x) { return FastExpInRange(x) ? FastExpReduced(x) : std::exp(x); }
inline double FastLog(double x) { return FastLogInRange(x) ? FastLogReduced(x) : std::log(x); }

}  // namespace CHASSIS_KERNEL_ISA
}  // namespace chassis::tyre::detail
