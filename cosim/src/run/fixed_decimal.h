#pragma once
// Appending a double in fixed notation with N decimals, the bytes of fmt's "{:.Nf}" (and printf's
// "%.Nf"), at a fraction of its cost.
//
// Why: users.csv holds five such numbers a row, and at city scale (100,000 walkers, a row each a second)
// fmt's exact fixed-precision formatting cost ~1 µs a row on the swarm's thread, a tenth of the step.
// Here v·10^N is rounded to the nearest integer and printed as digits. Why that is fmt's rounding of the
// exact value: the product is correctly rounded, rounding is monotone, and k + ½ is a double (below
// 2^52), so the rounded product lies on the same side of every k + ½ as the exact one, or on it. On it
// (an exact tie, which fmt breaks to even, or a product that rounded onto a tie), and for non-finite
// values or those too large for exact integers, fmt formats the value itself. So every output is fmt's,
// byte for byte (tests/cosim/fixed_decimal_test.cpp compares them on millions of values, ties and the
// doubles next to them among them).

#include <fmt/format.h>

#include <cassert>
#include <cmath>
#include <cstdint>
#include <string>

namespace cosim::detail {

/// Appends `value` as fmt::format("{:.Nf}", value) would, N = `decimals` ∈ [0, 9].
inline void append_fixed(std::string& out, double value, int decimals) {
  assert(decimals >= 0 && decimals <= 9);
  static constexpr double scales[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  static constexpr std::uint64_t powers[] = {1,      10,      100,      1000,      10000,
                                             100000, 1000000, 10000000, 100000000, 1000000000};
  const double magnitude = std::abs(value);
  const double scaled = magnitude * scales[decimals];
  // Below 2^52 the scaled value's fraction is exact and its integer fits in 64 bits.
  if (!(scaled < 4.0e15)) {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
    return;
  }
  const double whole = std::floor(scaled);
  const double fraction = scaled - whole;
  if (fraction == 0.5) {  // on a tie: the exact value may be on it or either side
    fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
    return;
  }
  const auto rounded = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
  if (std::signbit(value)) out.push_back('-');  // fmt keeps the sign of −0.0 and of values rounding to 0
  const std::uint64_t integer_part = rounded / powers[decimals];
  std::uint64_t decimal_part = rounded % powers[decimals];
  fmt::format_int digits(integer_part);
  out.append(digits.data(), digits.size());
  if (decimals == 0) return;
  out.push_back('.');
  char tail[9];
  for (int d = decimals - 1; d >= 0; --d) {
    tail[d] = static_cast<char>('0' + decimal_part % 10);
    decimal_part /= 10;
  }
  out.append(tail, static_cast<std::size_t>(decimals));
}

/// Appends an integer as fmt's "{}" would.
template <class Int>
inline void append_int(std::string& out, Int value) {
  fmt::format_int digits(value);
  out.append(digits.data(), digits.size());
}

}  // namespace cosim::detail
