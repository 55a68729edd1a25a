// The vectorisable atan, sin, cos, tan, exp and log of the batch kernel (src/tyre/fast_math.hpp) against
// <cmath>, over wide argument ranges (seeded): within 4 ulp (glibc's own are within 1 ulp), the special
// values, and the vector forms giving the scalar forms' bits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "../../src/tyre/lanes.hpp"

namespace chassis::tyre::detail {
namespace {

double Ulps(double a, double b) {
  if (a == b) return 0.0;
  const double scale = std::max(std::fabs(b), std::numeric_limits<double>::min());
  return std::fabs(a - b) / (std::nextafter(scale, std::numeric_limits<double>::infinity()) - scale);
}

TEST(FastMath, AtanWithinFourUlpOfTheLibrary) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-12.0, 8.0);
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double x = std::pow(10.0, exponent(rng)) * (i % 2 == 0 ? 1.0 : -1.0);
    worst = std::max(worst, Ulps(FastAtan(x), std::atan(x)));
  }
  EXPECT_LE(worst, 4.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(FastAtan(inf), std::atan(inf));
  EXPECT_EQ(FastAtan(-inf), -std::atan(inf));
  EXPECT_TRUE(std::isnan(FastAtan(std::nan(""))));
  EXPECT_EQ(FastAtan(0.0), 0.0);
  EXPECT_TRUE(std::signbit(FastAtan(-0.0)));
}

TEST(FastMath, SinCosTanWithinFourUlpOfTheLibrary) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> wide(-60.0, 60.0), exponent(-12.0, 0.0);
  double worst_sin = 0.0, worst_cos = 0.0, worst_tan = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double x = i % 4 == 0 ? std::pow(10.0, exponent(rng)) : wide(rng);
    // Relative error means little next to a zero of the function: there the absolute error is judged, 1e-16.
    if (std::fabs(std::sin(x)) > 1e-3) worst_sin = std::max(worst_sin, Ulps(FastSin(x), std::sin(x)));
    if (std::fabs(std::cos(x)) > 1e-3) worst_cos = std::max(worst_cos, Ulps(FastCos(x), std::cos(x)));
    if (std::fabs(std::sin(x)) > 1e-3 && std::fabs(std::cos(x)) > 1e-3) {
      worst_tan = std::max(worst_tan, Ulps(FastTan(x), std::tan(x)));
    }
    EXPECT_NEAR(FastSin(x), std::sin(x), 2.3e-16);
    EXPECT_NEAR(FastCos(x), std::cos(x), 2.3e-16);
  }
  EXPECT_LE(worst_sin, 4.0);
  EXPECT_LE(worst_cos, 4.0);
  EXPECT_LE(worst_tan, 4.0);
  EXPECT_EQ(FastSin(1e7), std::sin(1e7));  // beyond the reduction's range: the library's
  EXPECT_TRUE(std::isnan(FastCos(std::nan(""))));
}

TEST(FastMath, ExpAndLogWithinFourUlpOfTheLibrary) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> argument(-707.9, 707.9), small(-2.0, 2.0), exponent(-300.0, 300.0);
  double worst_exp = 0.0, worst_log = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double x = i % 2 == 0 ? argument(rng) : small(rng);
    worst_exp = std::max(worst_exp, Ulps(FastExp(x), std::exp(x)));
    const double y = i % 2 == 0 ? std::pow(10.0, exponent(rng)) : 1.0 + 0.5 * small(rng);
    // Near log's zero at 1 the relative error is judged against the absolute scale of the argument's ulp.
    if (std::fabs(y - 1.0) > 1e-3) worst_log = std::max(worst_log, Ulps(FastLog(y), std::log(y)));
    EXPECT_NEAR(FastLog(y), std::log(y), 4.5e-16 * std::max(1.0, std::fabs(std::log(y))));
  }
  EXPECT_LE(worst_exp, 4.0);
  EXPECT_LE(worst_log, 4.0);
  // Beyond the reductions' ranges, and the special values: the library's.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(FastExp(800.0), inf);
  EXPECT_EQ(FastExp(-800.0), 0.0);
  EXPECT_EQ(FastExp(-745.0), std::exp(-745.0));  // subnormal
  EXPECT_EQ(FastExp(0.0), 1.0);
  EXPECT_EQ(FastLog(1.0), 0.0);
  EXPECT_EQ(FastLog(0.0), -inf);
  EXPECT_TRUE(std::isnan(FastLog(-1.0)));
  EXPECT_EQ(FastLog(1e-310), std::log(1e-310));  // subnormal
  EXPECT_TRUE(std::isnan(FastExp(std::nan(""))));
}

TEST(FastMath, PowThroughExpAndLog) {
  // x^y = e^(y log x): the error of log x, a few ulp, is scaled by |y log x| in the exponential, so the
  // relative error is within about 4 |y log x| ulp. Loads and pressure ratios (0.05-20) to the powers of the
  // Magic Formula (QSY7, QSY8 in -2..2): 1e-14 relative covers it (|y log x| < 6: 6 x 4 x 2.2e-16 = 5.3e-15).
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> log_base(std::log(0.05), std::log(20.0)), power(-2.0, 2.0);
  Lanes x;
  double y = 0.0;
  for (int i = 0; i < 20000; ++i) {
    for (int l = 0; l < kLanes; ++l) x.Set(l, std::exp(log_base(rng)));
    y = power(rng);
    const Lanes r = Pow(x, y);
    for (int l = 0; l < kLanes; ++l) {
      const double expected = std::pow(x.Get(l), y);
      ASSERT_NEAR(r.Get(l), expected, 1e-14 * expected) << x.Get(l) << "^" << y;
    }
  }
  // Arguments outside log's range, and results outside exp's (|y log x| >= 708: overflow, underflow, subnormal),
  // take the library's pow, lane by lane, beside ordinary lanes; 1 to any power is exactly 1.
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    double x, y;
  } cases[] = {{-8.0, 3.0}, {0.0, 3.0},   {20.0, 240.0},  {1e-200, 2.0}, {inf, 3.0},
               {0.5, 1074.0}, {1e-310, 3.0}, {2.0, 1023.9}, {1.0, 0.37},  {2.0, -1070.0}};
  for (const auto& c : cases) {
    for (int l = 0; l < kLanes; ++l) x.Set(l, l == 3 ? c.x : 1.7);
    const Lanes r = Pow(x, c.y);
    EXPECT_EQ(r.Get(3), std::pow(c.x, c.y)) << c.x << "^" << c.y;
    // The ordinary lanes to about |y log x| ulp (above): 4.5e-16 |y log x| relative.
    const double expected = std::pow(1.7, c.y);
    EXPECT_NEAR(r.Get(0), expected, 4.5e-16 * std::max(1.0, std::fabs(c.y * std::log(1.7))) * expected)
        << "1.7^" << c.y << " beside " << c.x;
  }
}

TEST(FastMath, SinCosNearTheirZerosWithinAnAbsoluteBound) {
  // Near a zero the relative error is large: pi/2 is carried as head + tail, 7e-27 short of pi/2, so the
  // reduced argument r = x - k pi/2 is off by about 7e-27 |k|, an absolute error well below 1e-20 for |x| < 1e4.
  for (int k = -3000; k <= 3000; ++k) {
    const double x = k * 3.141592653589793;  // next to k pi
    ASSERT_NEAR(FastSin(x), std::sin(x), 1e-20) << "k = " << k;
    const double y = (k + 0.5) * 3.141592653589793;  // next to (k + 1/2) pi
    ASSERT_NEAR(FastCos(y), std::cos(y), 1e-20) << "k = " << k;
  }
}

TEST(FastMath, VectorLanesGiveTheScalarFormsBits) {
  Lanes x;
  const double values[] = {-3.0, -0.4, 1e-9, 0.7, 2.9, 12.0, -1e6, 0.0};
  for (int i = 0; i < kLanes; ++i) x.Set(i, values[i % 8]);
  const Lanes s = Sin(x), c = Cos(x), t = Tan(x), a = Atan(x);
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_EQ(s.Get(i), FastSin(x.Get(i))) << i;
    EXPECT_EQ(c.Get(i), FastCos(x.Get(i))) << i;
    EXPECT_EQ(t.Get(i), FastTan(x.Get(i))) << i;
    EXPECT_EQ(a.Get(i), FastAtan(x.Get(i))) << i;
    EXPECT_EQ(Sign(x).Get(i), Sign(x.Get(i))) << i;
    EXPECT_EQ(MinOne(x).Get(i), MinOne(x.Get(i))) << i;
    EXPECT_EQ(Sqrt(Abs(x)).Get(i), std::sqrt(std::fabs(x.Get(i)))) << i;
  }
  // exp and log, with lanes beyond the reductions' ranges among them; tan and cos from one reduction.
  Lanes e;
  const double exp_values[] = {-3.0, 700.5, -0.4, 1e-300, 12.0, -900.0, 0.0, 709.0};
  for (int i = 0; i < kLanes; ++i) e.Set(i, exp_values[i % 8]);
  const Lanes ex = Exp(e), lg = Log(Abs(e));
  Lanes tan_x, cos_x;
  TanCos(x, tan_x, cos_x);
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_EQ(ex.Get(i), FastExp(e.Get(i))) << i;
    EXPECT_EQ(lg.Get(i), FastLog(std::fabs(e.Get(i)))) << i;
    EXPECT_EQ(tan_x.Get(i), FastTan(x.Get(i))) << i;
    // The cosine of TanCos comes from the quarter-turn series, FastCos from the half-turn one: a few ulp apart.
    EXPECT_LE(Ulps(cos_x.Get(i), std::cos(x.Get(i))), 4.0) << i;
  }
}

}  // namespace
}  // namespace chassis::tyre::detail
