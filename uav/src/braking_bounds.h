#pragma once
// The constraint filter's cheap bounds on a pair's braking clearance and span (constraints.h), in a
// header of their own so that their tests can check each against the exact witness.

#include <Eigen/Core>

#include <algorithm>

namespace uav::detail {

// Cheap bounds that decide most pairs without their witness, with the decision the witness would give.
// The braking parallelogram's points are z + α·e_i − β·e_j, α, β ∈ [0, 1], and ‖e‖ = ‖v‖²/(2a), so
// ‖z‖ − ‖e_i‖ − ‖e_j‖ ≤ clearance and span ≤ ‖z‖ + ‖e_i‖ + ‖e_j‖ (the triangle inequality). A pair is
// decided by a bound only when it clears the threshold by a margin far above the rounding of either
// computation, so every output is bit-identical to testing every witness. Why: in a dense swarm most
// pairs within reach are far from their bound, and the witness (four segment distances) dominated the
// filter's cost at 300 UAVs.
inline double margin_m(double scale_m) { return 1e-9 * scale_m + 1e-12; }

// True when the clearance of (z, e_i, e_j) is surely ≥ `threshold_m`.
inline bool clearance_surely_at_least(const Eigen::Vector2d& z, double ei_m, double ej_m, double threshold_m) {
  const double need_m = threshold_m + ei_m + ej_m;
  if (need_m <= 0.0) return false;  // never decided by the bound where the threshold is ≤ 0
  const double with_margin_m = need_m + margin_m(need_m);
  return z.squaredNorm() > with_margin_m * with_margin_m;
}

// True when the clearance of (z, e_i, e_j) is surely ≥ `threshold_m`, by the parallelogram's extent
// along z: every point p = z + α·e_i − β·e_j has p·z ≥ L = ‖z‖² + min(0, e_i·z) − max(0, e_j·z), so
// L > 0 keeps the origin outside and ‖p‖ ≥ L/‖z‖ (Cauchy–Schwarz). Tighter than the triangle inequality
// where the braking vectors do not point along z, as for most pairs of a crowded swarm (the triangle
// inequality leaves every pair within d + 2·v_max²/(2a) to the witness); the same margin, and the
// rounding of L (a few ulps of ‖z‖² + (‖e_i‖ + ‖e_j‖)·‖z‖ ≤ 1.5‖z‖² + (‖e_i‖ + ‖e_j‖)²/2) allowed for.
inline bool clearance_surely_at_least_along_z(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i,
                                       const Eigen::Vector2d& e_j, double ei_m, double ej_m, double threshold_m) {
  if (!(threshold_m > 0.0)) return false;
  const double zz = z.squaredNorm();
  const double reach_m = ei_m + ej_m;
  const double lower = zz + std::min(0.0, e_i.dot(z)) - std::max(0.0, e_j.dot(z)) - 1e-14 * (2.0 * zz + reach_m * reach_m);
  if (!(lower > 0.0)) return false;
  const double need_m = threshold_m + margin_m(threshold_m + reach_m);
  return lower * lower > need_m * need_m * zz * (1.0 + 1e-12);
}

// True when the span of (z, e_i, e_j) is surely ≤ `threshold_m`.
inline bool span_surely_at_most(const Eigen::Vector2d& z, double ei_m, double ej_m, double threshold_m) {
  const double room_m = threshold_m - ei_m - ej_m - margin_m(threshold_m + ei_m + ej_m);
  return room_m > 0.0 && z.squaredNorm() < room_m * room_m;
}

// ‖e‖ for the braking vector of velocity v: ‖v‖²/(2a).
inline double braking_length_m(const Eigen::Vector2d& v, double a) { return v.squaredNorm() / (2.0 * a); }

}  // namespace uav::detail
