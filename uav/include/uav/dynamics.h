#pragma once
/// @file dynamics.h
/// Double-integrator dynamics q̇ = p, ṗ = u at fixed altitude, with acceleration and speed limits.
/// The step is semi-implicit Euler: p ← clamp(p + clamp(u)·dt), q ← q + p·dt. Inputs come from one
/// frozen state (controller.h); nobody moves before every u is known.

#include "uav/state.h"

#include <Eigen/Core>

#include <cmath>

namespace uav {

/// Limits of the airframe. Defaults: a small multirotor (15 m/s cruise, 5 m/s²), ample for a walking crowd.
struct DynamicsParams {
  double max_speed_mps = 15.0;   ///< Horizontal speed limit [m/s], (0, 200].
  double max_accel_mps2 = 5.0;   ///< Horizontal acceleration limit [m/s²], (0, 100].
  /// Throws std::invalid_argument naming the field ("uav.<field>").
  void validate() const;
};

/// Clamps the norm of a 2-D vector to `limit` (≥ 0): v when ‖v‖ ≤ limit, else v·(limit/‖v‖), with
/// ‖v‖ = Eigen's v.norm(). Inline, and without its square root when ‖v‖² is surely below limit²: the
/// constraint filter calls it a few million times a step (docs/performance.md). The shortcut returns what
/// the square root would (below), so the result is the same bits either way.
[[nodiscard]] inline Eigen::Vector2d clamp_norm(const Eigen::Vector2d& v, double limit) {
  const double sq = v.squaredNorm();
  // With limit in [1e-100, 1e100] (limit² a normal double, no overflow), fl(fl(limit²)·(1 − 2^−50)) <
  // limit², so sq at most that has sqrt(sq) < limit, whose correct rounding is ≤ limit: the test below
  // would keep v.
  if (limit >= 1e-100 && limit <= 1e100 && sq <= limit * limit * (1.0 - 0x1p-50)) return v;
  const double norm = std::sqrt(sq);  // v.norm(), as Eigen computes it
  return norm > limit ? Eigen::Vector2d(v * (limit / norm)) : v;
}

/// Integrates every alive UAV over `dt_s` under `controls_mps2` (2 x m). Failed UAVs stay put at rest.
void integrate(const Eigen::Matrix2Xd& controls_mps2, double dt_s, const DynamicsParams& dynamics,
               SwarmState& state);

}  // namespace uav
