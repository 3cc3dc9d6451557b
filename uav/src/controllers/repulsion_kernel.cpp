// The qos controller's repulsion sums over one bin's candidates (repulsion_candidates.h), in a file of its
// own: compiled with -fno-math-errno (uav/CMakeLists.txt) so that GCC vectorises std::sqrt and the
// divisions (sqrtpd, divpd); with errno semantics it keeps a scalar call path for negative arguments,
// which cannot occur here (1 + ε‖z‖² ≥ 1). Square roots and quotients are correctly rounded either way.
// Built for baseline x86-64, AVX2 and AVX-512, with the same bits (cpu_dispatch.h).

#include "repulsion_candidates.h"

#include <cassert>
#include <cmath>

namespace uav::detail {

namespace {

// One loop per channel rule, so that the rule is no branch inside it.
template <bool any_channel>
void terms(const CandidateList& list, double x, double y, double epsilon_per_m2, double weight, double serving,
           double attractor, double pushed_channel, double range_sq_m2, double* __restrict acc_x,
           double* __restrict acc_y, double* __restrict acc_count) {
  const double* const xs = list.x_m.data();
  const double* const ys = list.y_m.data();
  const double* const ids = list.id_d.data();
  const double* const channels = list.channel_d.data();
  const std::size_t count = list.id.size();
  for (std::size_t c = 0; c < count; ++c) {
    // The operations of qos.cpp's per-pair term: z = x − p, ‖z‖² = zx² + zy², weight · z / sqrt(1 + ε‖z‖²),
    // computed for every candidate and then selected (GCC does not if-convert a division it might skip).
    const double zx = x - xs[c];
    const double zy = y - ys[c];
    const double sq = zx * zx + zy * zy;
    const double s = std::sqrt(1.0 + epsilon_per_m2 * sq);
    const double term_x = weight * (zx / s);
    const double term_y = weight * (zy / s);
    // The set's tests as a chain of selects on doubles, each a comparison in the terms' lanes (the
    // vectoriser takes these, not a `&` of bools).
    double in = sq > range_sq_m2 ? 0.0 : 1.0;
    in = ids[c] == serving ? 0.0 : in;
    in = ids[c] == attractor ? 0.0 : in;
    if constexpr (!any_channel) in = channels[c] == pushed_channel ? in : 0.0;
    // Subtracting +0.0 leaves every double as it was (−0.0 included).
    acc_x[c] -= in != 0.0 ? term_x : 0.0;
    acc_y[c] -= in != 0.0 ? term_y : 0.0;
    acc_count[c] += in;
  }
}

void terms_any_isa(const CandidateList& list, double x, double y, double epsilon_per_m2, double weight, int serving,
                   int attractor, int pushed_channel, double range_sq_m2, double* acc_x, double* acc_y, double* acc_count) {
  // Ids and channels as doubles (exact below 2^53): SSE2 has no 64-bit integer comparison.
  if (pushed_channel < 0)
    terms<true>(list, x, y, epsilon_per_m2, weight, serving, attractor, -1.0, range_sq_m2, acc_x, acc_y, acc_count);
  else
    terms<false>(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x, acc_y, acc_count);
}

UAV_TARGET_AVX2 void terms_avx2(const CandidateList& list, double x, double y, double epsilon_per_m2, double weight,
                                int serving, int attractor, int pushed_channel, double range_sq_m2, double* acc_x,
                                double* acc_y, double* acc_count) {
  terms_any_isa(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x, acc_y, acc_count);
}

UAV_TARGET_AVX512 void terms_avx512(const CandidateList& list, double x, double y, double epsilon_per_m2, double weight,
                                    int serving, int attractor, int pushed_channel, double range_sq_m2, double* acc_x,
                                    double* acc_y, double* acc_count) {
  terms_any_isa(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x, acc_y, acc_count);
}

UAV_TARGET_BASELINE void terms_baseline(const CandidateList& list, double x, double y, double epsilon_per_m2,
                                        double weight, int serving, int attractor, int pushed_channel,
                                        double range_sq_m2, double* acc_x, double* acc_y, double* acc_count) {
  terms_any_isa(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x, acc_y, acc_count);
}

}  // namespace

void repulsion_accumulate_for(Isa isa, const CandidateList& list, double x, double y, double epsilon_per_m2,
                              double weight, int serving, int attractor, int pushed_channel, double range_sq_m2,
                              double* acc_x, double* acc_y, double* acc_count) {
  assert(isa_available(isa));
  switch (isa) {
    case Isa::avx512:
      return terms_avx512(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x,
                          acc_y, acc_count);
    case Isa::avx2:
      return terms_avx2(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x,
                        acc_y, acc_count);
    case Isa::baseline: break;
  }
  terms_baseline(list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel, range_sq_m2, acc_x, acc_y,
                 acc_count);
}

void repulsion_accumulate(const CandidateList& list, double x, double y, double epsilon_per_m2, double weight,
                          int serving, int attractor, int pushed_channel, double range_sq_m2, double* acc_x,
                          double* acc_y, double* acc_count) {
  repulsion_accumulate_for(best_isa(), list, x, y, epsilon_per_m2, weight, serving, attractor, pushed_channel,
                           range_sq_m2, acc_x, acc_y, acc_count);
}

}  // namespace uav::detail
