// ReceivedPowerTable::sum_at (radio.h), the interference sum's inner loop, in a file of its own: it is
// compiled with -fno-math-errno (uav/CMakeLists.txt) so that GCC may vectorise std::sqrt (sqrtpd); with
// errno semantics it must keep a scalar call path for negative arguments, which cannot occur here
// (H² + d² > 0). The results are the same correctly rounded square roots either way.

#include "uav/radio.h"

#include <algorithm>
#include <cmath>

namespace uav {

double ReceivedPowerTable::sum_at(const double* xs, const double* ys, std::size_t count, double x, double y) const {
  constexpr std::size_t block = 128;
  alignas(64) double scaled[block];
  const double h = altitude_m_, h2 = altitude_sq_m2_, n = static_cast<double>(intervals_);
  double total = 0.0;
  for (std::size_t first = 0; first < count; first += block) {
    const std::size_t len = std::min(block, count - first);
    const double* bx = xs + first;
    const double* by = ys + first;
    // Vectorised: u·intervals per transmitter (the same expression as at_sq).
    for (std::size_t j = 0; j < len; ++j) {
      const double dx = bx[j] - x;
      const double dy = by[j] - y;
      scaled[j] = h / std::sqrt(h2 + (dx * dx + dy * dy)) * n;
    }
    for (std::size_t j = 0; j < len; ++j) total += lerp(scaled[j]);
  }
  return total;
}

}  // namespace uav
