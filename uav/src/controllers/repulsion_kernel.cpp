// The qos controller's repulsion terms over one bin's candidates (repulsion_candidates.h), in a file of its
// own: compiled with -fno-math-errno (uav/CMakeLists.txt) so that GCC vectorises std::sqrt and the
// divisions (sqrtpd, divpd); with errno semantics it keeps a scalar call path for negative arguments,
// which cannot occur here (1 + ε‖z‖² ≥ 1). Square roots and quotients are correctly rounded either way.

#include "repulsion_candidates.h"

#include <cmath>

namespace uav::detail {

void repulsion_kernel(const double* xs, const double* ys, std::size_t count, double x, double y, double epsilon_per_m2,
                      double* __restrict qx, double* __restrict qy, double* __restrict z2) {
  for (std::size_t c = 0; c < count; ++c) {
    // The operations of qos.cpp's per-pair term: z = x − p, ‖z‖² = zx² + zy², z / sqrt(1 + ε‖z‖²).
    const double zx = x - xs[c];
    const double zy = y - ys[c];
    const double sq = zx * zx + zy * zy;
    const double s = std::sqrt(1.0 + epsilon_per_m2 * sq);
    qx[c] = zx / s;
    qy[c] = zy / s;
    z2[c] = sq;
  }
}

}  // namespace uav::detail
