#pragma once
// Internal: eight doubles evaluated in lockstep, the second number type of the Magic Formula kernel. The
// kernel is a long chain of dependent atan/sin/cos evaluations, so one point at a time waits on each one's
// latency; eight independent points interleave their chains, and with the branch-free functions of
// fast_math.hpp the compiler computes them with vector instructions (eight lanes measured faster than two,
// four or sixteen). Each lane performs exactly the operations the scalar kernel performs, in the same order,
// but with the vectorisable atan, sin, cos, tan, exp and log of fast_math.hpp (see below).
//
// The lanes are GCC/clang vectors of CHASSIS_LANE_BYTES (kernel_isa.hpp): two doubles (one SSE2 register) in
// the baseline copy, four in the AVX2 copy and eight (one register) in the AVX-512 copy. Vectors wider than
// the instruction set are lowered to slow scalar code by GCC, so each copy uses its own width.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "fast_math.hpp"
#include "kernel_isa.hpp"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace chassis::tyre::detail {

inline constexpr int kLanes = 8;  // the same in every copy: the batch loop hands the kernel groups of eight

inline namespace CHASSIS_KERNEL_ISA {

typedef double LaneVector __attribute__((vector_size(CHASSIS_LANE_BYTES)));
typedef std::int64_t LaneIntVector __attribute__((vector_size(CHASSIS_LANE_BYTES)));
typedef std::uint64_t LaneUIntVector __attribute__((vector_size(CHASSIS_LANE_BYTES)));
inline constexpr int kVectorDoubles = CHASSIS_LANE_BYTES / 8;

template <>
struct FloatTraits<LaneVector> {
  using Int = LaneIntVector;
  using UInt = LaneUIntVector;
  static Int Bits(const LaneVector& x) { return BitCast<Int>(x); }
  static LaneVector FromBits(const Int& i) { return BitCast<LaneVector>(i); }
  static Int Mask(const Int& condition) { return condition; }  // vector comparisons give -1 (true) or 0
  static LaneVector Splat(double c) { return LaneVector{} + c; }
};

inline constexpr int kParts = kLanes / kVectorDoubles;  // vectors per Lanes

struct Lanes {
  Lanes() = default;
  Lanes(double x) {  // NOLINT(google-explicit-constructor): a scalar broadcasts, as in the scalar kernel
    for (auto& p : part) p = LaneVector{} + x;
  }
  double Get(int i) const { return part[i / kVectorDoubles][i % kVectorDoubles]; }
  void Set(int i, double x) { part[i / kVectorDoubles][i % kVectorDoubles] = x; }
  // From and to kLanes consecutive doubles (vector loads and stores; no alignment needed).
  static Lanes Load(const double* from) {
    Lanes r;
    std::memcpy(r.part, from, sizeof r.part);
    return r;
  }
  void Store(double* to) const { std::memcpy(to, part, sizeof part); }
  LaneVector part[kParts];
};

// Applies a vector function to every part.
template <class F>
inline Lanes Both(const Lanes& a, F f) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) r.part[k] = f(a.part[k]);
  return r;
}
template <class F>
inline Lanes Both(const Lanes& a, const Lanes& b, F f) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) r.part[k] = f(a.part[k], b.part[k]);
  return r;
}

inline Lanes operator+(const Lanes& a, const Lanes& b) {
  return Both(a, b, [](auto x, auto y) { return x + y; });
}
inline Lanes operator-(const Lanes& a, const Lanes& b) {
  return Both(a, b, [](auto x, auto y) { return x - y; });
}
inline Lanes operator*(const Lanes& a, const Lanes& b) {
  return Both(a, b, [](auto x, auto y) { return x * y; });
}
inline Lanes operator/(const Lanes& a, const Lanes& b) {
  return Both(a, b, [](auto x, auto y) { return x / y; });
}
inline Lanes operator+(const Lanes& a, double b) {
  return Both(a, [b](auto x) { return x + b; });
}
inline Lanes operator-(const Lanes& a, double b) {
  return Both(a, [b](auto x) { return x - b; });
}
inline Lanes operator*(const Lanes& a, double b) {
  return Both(a, [b](auto x) { return x * b; });
}
inline Lanes operator/(const Lanes& a, double b) {
  return Both(a, [b](auto x) { return x / b; });
}
inline Lanes operator+(double a, const Lanes& b) {
  return Both(b, [a](auto y) { return a + y; });
}
inline Lanes operator-(double a, const Lanes& b) {
  return Both(b, [a](auto y) { return a - y; });
}
inline Lanes operator*(double a, const Lanes& b) {
  return Both(b, [a](auto y) { return a * y; });
}
inline Lanes operator/(double a, const Lanes& b) {
  return Both(b, [a](auto y) { return a / y; });
}
inline Lanes operator-(const Lanes& a) {
  return Both(a, [](auto x) { return -x; });
}

// A <cmath> function lane by lane, for the few calls per point not worth writing for vectors.
template <class F>
inline Lanes Map(const Lanes& a, F f) {
  Lanes r;
  for (int i = 0; i < kLanes; ++i) r.Set(i, f(a.Get(i)));
  return r;
}

// The functions the kernel uses, for both number types. For one point, <cmath>: its atan, sin and cos have
// the shortest latency, which is what a single chain of dependent calls waits on. For four, fast_math.hpp,
// which vectorises. The two agree to a few ulp per call (fast_math_test.cpp), so batch and single-point
// results agree to about 1e-14 of the force (magic_formula_test.cpp checks 1e-12).
inline double Sin(double x) { return std::sin(x); }
inline double Cos(double x) { return std::cos(x); }
inline double Tan(double x) { return std::tan(x); }
inline double Atan(double x) { return std::atan(x); }
inline void TanCos(double x, double& tan_x, double& cos_x) { tan_x = std::tan(x), cos_x = std::cos(x); }
inline double Exp(double x) { return std::exp(x); }
inline double Sqrt(double x) { return std::sqrt(x); }
inline double Abs(double x) { return std::fabs(x); }
inline double Pow(double x, double y) { return std::pow(x, y); }
inline double PowUnlessOne(double x, double y) { return x == 1.0 ? 1.0 : std::pow(x, y); }  // pow(1, y) = 1
inline double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }  // sgn with sgn(0) = +1
inline double MinOne(double x) { return x < 1.0 ? x : 1.0; }  // NaN gives 1
inline double OrIfZero(double x, double other) { return x != 0.0 ? x : other; }
inline bool AnyNonZero(double x) { return x != 0.0; }

using LaneTraits = FloatTraits<LaneVector>;

inline Lanes Abs(const Lanes& a) {
  return Both(a,
              [](const LaneVector& x) { return LaneTraits::FromBits(LaneTraits::Bits(x) & kMagnitudeBits); });
}
inline Lanes Sign(const Lanes& a) {
  return Both(a, [](const LaneVector& x) {
    return Select(LaneTraits::Splat(1.0), LaneTraits::Splat(-1.0), x < 0.0);
  });
}
inline Lanes MinOne(const Lanes& a) {
  return Both(a, [](const LaneVector& x) { return Select(LaneTraits::Splat(1.0), x, x < 1.0); });
}
inline Lanes OrIfZero(const Lanes& a, double other) {
  return Both(a, [other](const LaneVector& x) { return Select(LaneTraits::Splat(other), x, x != 0.0); });
}
inline bool AnyNonZero(const Lanes& a) {
  bool any = false;
  for (int i = 0; i < kLanes; ++i) any = any || a.Get(i) != 0.0;
  return any;
}
inline Lanes Sqrt(const Lanes& a) {  // sqrtpd: IEEE, as std::sqrt
#if CHASSIS_LANE_BYTES == 64
  // maskz with every lane: GCC 12 warns of the undefined vector inside _mm512_sqrt_pd (GCC bug 105593)
  return Both(a, [](const LaneVector& x) { return LaneVector(_mm512_maskz_sqrt_pd(0xff, __m512d(x))); });
#elif CHASSIS_LANE_BYTES == 32
  return Both(a, [](const LaneVector& x) { return LaneVector(_mm256_sqrt_pd(__m256d(x))); });
#elif defined(__SSE2__)
  return Both(a, [](const LaneVector& x) { return LaneVector(_mm_sqrt_pd(__m128d(x))); });
#else
  return Map(a, [](double x) { return std::sqrt(x); });
#endif
}

// The reduced form for every lane (vector instructions), then any lane beyond its range (or NaN) from
// <cmath>: lane by lane the results are those of FastSin, FastCos, FastTan, FastExp and FastLog. Lanes out of
// range are first replaced by a safe argument, so the vector code never sees them.
inline constexpr double kTrigSafeArgument = 0.0;
inline constexpr double kExpSafeArgument = 0.0;
inline constexpr double kLogSafeArgument = 1.0;

inline bool AnyLane(const LaneIntVector& mask) {
  bool any = false;
  for (int j = 0; j < kVectorDoubles; ++j) any = any || mask[j] != 0;
  return any;
}

template <class ReducedForm, class Library>
inline Lanes Reduced(const Lanes& a, ReducedForm reduced, double lo, double hi, double safe,
                     Library library) {
  Lanes r;
  LaneIntVector outside{};
  for (int k = 0; k < kParts; ++k) {
    const LaneVector& x = a.part[k];
    const LaneIntVector in_range = (x > lo) & (x < hi);  // false for NaN
    outside |= ~in_range;
    r.part[k] = reduced(Select(LaneTraits::Splat(safe), x, in_range));
  }
  if (AnyLane(outside)) {
    for (int i = 0; i < kLanes; ++i) {
      const double x = a.Get(i);
      if (!(x > lo && x < hi)) r.Set(i, library(x));
    }
  }
  return r;
}
template <class ReducedForm, class Library>
inline Lanes Trig(const Lanes& a, ReducedForm reduced, Library library) {
  return Reduced(a, reduced, -kFastTrigLimit, kFastTrigLimit, kTrigSafeArgument, library);
}
inline Lanes Sin(const Lanes& a) {
  return Trig(
      a, [](const LaneVector& x) { return FastSinReduced(x); }, [](double x) { return std::sin(x); });
}
inline Lanes Cos(const Lanes& a) {
  return Trig(
      a, [](const LaneVector& x) { return FastCosReduced(x); }, [](double x) { return std::cos(x); });
}
inline Lanes Tan(const Lanes& a) {
  return Trig(
      a, [](const LaneVector& x) { return FastTanReduced(x); }, [](double x) { return std::tan(x); });
}
// Tan(a) and the cosine of a from one reduction (FastTanCosReduced: Tan's bits, a cosine within a few ulp).
inline void TanCos(const Lanes& a, Lanes& tan_a, Lanes& cos_a) {
  LaneIntVector outside{};
  for (int k = 0; k < kParts; ++k) {
    const LaneVector& x = a.part[k];
    const LaneIntVector in_range = (x > -kFastTrigLimit) & (x < kFastTrigLimit);
    outside |= ~in_range;
    FastTanCosReduced(Select(LaneTraits::Splat(kTrigSafeArgument), x, in_range), tan_a.part[k],
                      cos_a.part[k]);
  }
  if (AnyLane(outside)) {
    for (int i = 0; i < kLanes; ++i) {
      if (!FastTrigInRange(a.Get(i))) tan_a.Set(i, std::tan(a.Get(i))), cos_a.Set(i, std::cos(a.Get(i)));
    }
  }
}
inline Lanes Exp(const Lanes& a) {
  return Reduced(
      a, [](const LaneVector& x) { return FastExpReduced(x); }, -kFastExpLimit, kFastExpLimit,
      kExpSafeArgument, [](double x) { return std::exp(x); });
}
inline Lanes Log(const Lanes& a) {
  return Reduced(
      a, [](const LaneVector& x) { return FastLogReduced(x); }, kFastLogMin, kFastLogMax, kLogSafeArgument,
      [](double x) { return std::log(x); });
}
// x^y = e^(y log x) for x > 0 (fast_math_test.cpp bounds its error); x <= 0 and the like from <cmath>.
// x^y = e^(y log x) where both reductions apply (x positive and normal, |y log x| < kFastExpLimit); every other
// lane from <cmath>'s pow, which has the special values (x <= 0, overflow, underflow). fast_math_test.cpp bounds
// the error.
inline Lanes Pow(const Lanes& a, double y) {
  Lanes r;
  LaneIntVector outside{};
  for (int k = 0; k < kParts; ++k) {
    const LaneVector& x = a.part[k];
    const LaneIntVector log_ok = (x > kFastLogMin) & (x < kFastLogMax);
    const LaneVector exponent = FastLogReduced(Select(LaneTraits::Splat(kLogSafeArgument), x, log_ok)) * y;
    const LaneIntVector ok = log_ok & (exponent > -kFastExpLimit) & (exponent < kFastExpLimit);
    outside |= ~ok;
    r.part[k] = FastExpReduced(Select(LaneTraits::Splat(kExpSafeArgument), exponent, ok));
  }
  if (AnyLane(outside)) {
    for (int i = 0; i < kLanes; ++i) {
      const double x = a.Get(i);
      if (!FastLogInRange(x) || !FastExpInRange(FastLogReduced(x) * y)) r.Set(i, std::pow(x, y));
    }
  }
  return r;
}
// log 1 = 0 exactly, so Pow already gives 1^y = 1.
inline Lanes PowUnlessOne(const Lanes& a, double y) { return Pow(a, y); }
inline Lanes Atan(const Lanes& a) {
  return Both(a, [](const LaneVector& x) { return FastAtanT(x); });
}

}  // namespace CHASSIS_KERNEL_ISA
}  // namespace chassis::tyre::detail
