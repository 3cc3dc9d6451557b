// The recorder's fixed-notation formatting (cosim/src/run/fixed_decimal.h): every value gets the bytes of
// fmt's "{:.Nf}", on crowds of values built to break a rounding shortcut: exact ties (which fmt breaks
// to even), values one ulp either side of a tie, −0.0 and negatives that round to zero, subnormals, the
// edge of the fast path's range, non-finite values, and millions of coordinates, rates and SINRs.

#include "run/fixed_decimal.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace cosim {
namespace {

int mismatches(double value, int decimals) {
  std::string got;
  detail::append_fixed(got, value, decimals);
  const std::string want = fmt::format("{:.{}f}", value, decimals);
  EXPECT_EQ(got, want) << "value " << fmt::format("{}", value) << " at " << decimals << " decimals";
  return got == want ? 0 : 1;
}

TEST(FixedDecimal, TiesNearTiesAndTheirNeighboursGiveFmtsBytes) {
  int bad = 0;
  for (const int decimals : {0, 1, 3, 4, 6}) {
    const double scale = std::pow(10.0, decimals);
    for (int whole = -3000; whole <= 3000; ++whole) {
      // k + 1/2 at this precision: exact ties where representable (0.125 at 2 decimals, 2.5 at 0), and
      // the nearest doubles either side of it.
      const double tie = (whole + 0.5) / scale;
      for (double v : {tie, std::nextafter(tie, 1e300), std::nextafter(tie, -1e300),
                       std::nextafter(std::nextafter(tie, 1e300), 1e300), static_cast<double>(whole) / scale})
        bad += mismatches(v, decimals);
    }
    for (double e = 1; e < 1e15; e *= 7.3) bad += mismatches((std::floor(e) + 0.5) / scale, decimals);
  }
  EXPECT_EQ(bad, 0);
}

TEST(FixedDecimal, SignsZerosTinyHugeAndNonFiniteValuesGiveFmtsBytes) {
  const double inf = std::numeric_limits<double>::infinity();
  int bad = 0;
  for (const int decimals : {0, 1, 3, 4, 6, 9})
    for (double v : {0.0, -0.0, -1e-4, -4e-4, -6e-4, 1e-320, -1e-320, std::numeric_limits<double>::denorm_min(),
                     0.0005, 0.125, 0.375, 2.5, 3.5, -2.5, 1e15, 3.99e15, 4.0e15, 4.01e15, 1e20, -1e20, 1e300,
                     std::numeric_limits<double>::max(), inf, -inf, std::numeric_limits<double>::quiet_NaN(),
                     999.9995, 999.9994999999, 0.9999999, 9.5, 99.95, 123456.7890125})
      bad += mismatches(v, decimals);
  EXPECT_EQ(bad, 0);
}

TEST(FixedDecimal, MillionsOfCoordinatesRatesAndSinrsGiveFmtsBytes) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coordinate(-5000.0, 5000.0), rate(0.0, 200.0), sinr(-30.0, 60.0);
  std::uniform_int_distribution<std::int64_t> milli(-5'000'000, 5'000'000);
  int bad = 0;
  for (int k = 0; k < 1'000'000 && bad < 10; ++k) {
    bad += mismatches(coordinate(rng), 3);
    bad += mismatches(rate(rng), 4);
    bad += mismatches(sinr(rng), 3);
    // Values on the printed grid and half-way between, as positions of walkers on a 1 mm lattice are.
    const double on_grid = static_cast<double>(milli(rng)) / 1000.0;
    bad += mismatches(on_grid, 3);
    bad += mismatches(on_grid + 0.0005, 3);
    bad += mismatches(on_grid, 4);
  }
  EXPECT_EQ(bad, 0);
}

TEST(FixedDecimal, IntegersGiveFmtsBytes) {
  for (long long v : {0LL, 7LL, -1LL, 42LL, 123456789012LL, std::numeric_limits<long long>::min(),
                      std::numeric_limits<long long>::max()}) {
    std::string got;
    detail::append_int(got, v);
    EXPECT_EQ(got, fmt::format("{}", v));
  }
}

}  // namespace
}  // namespace cosim
