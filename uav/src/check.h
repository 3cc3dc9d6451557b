#pragma once
// Parameter checks shared by every validate(): one message format, naming the parameter as the
// scenario file does ("radio.tx_power_dbm"), so a user can find the key to fix.

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uav::detail {

/// The shortest text that reads back as `value` (0.05, not 0.050000000000000003): a message quotes what
/// the user wrote.
inline std::string shortest(double value) {
  char text[32];
  // Whole numbers in full (1000000, not 1e+06), others as the shortest round-trip text.
  const bool whole = std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e16;
  const auto result = whole ? std::to_chars(text, text + sizeof text, value, std::chars_format::fixed)
                            : std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

[[noreturn]] inline void fail_param(const std::string& name, double value, const std::string& rule) {
  throw std::invalid_argument(name + " = " + shortest(value) + ": " + rule);
}

inline void check_finite(const std::string& name, double value) {
  if (!std::isfinite(value)) fail_param(name, value, "must be a finite number");
}

/// lo < value <= hi (open below) or lo <= value <= hi (closed).
inline void check_range(const std::string& name, double value, double lo, double hi, bool open_low = false) {
  check_finite(name, value);
  const bool low_ok = open_low ? value > lo : value >= lo;
  if (!low_ok || value > hi) {
    fail_param(name, value,
               std::string("must be in ") + (open_low ? "(" : "[") + shortest(lo) + ", " + shortest(hi) + "]");
  }
}

inline void check_positive(const std::string& name, double value) {
  check_finite(name, value);
  if (!(value > 0.0)) fail_param(name, value, "must be > 0");
}

}  // namespace uav::detail
