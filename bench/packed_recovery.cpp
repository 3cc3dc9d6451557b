/// @file packed_recovery.cpp
/// How a packed group that starts inside d recovers under the constraint filter alone (docs/model.md,
/// "A packed group that starts inside d"): no SUMO, no users, the integrator of dynamics.h at 0.1 s.
///
///     build/release/bench/packed_recovery N SPACING_M [--steps S] [--backhaul] [--ring] [--pull]
///
/// An N x N grid SPACING_M apart at rest; --ring adds a square ring of UAVs held 100.5 m outside it and
/// 100.5 m apart; --backhaul holds the backhaul tree too (default: separation only); --pull gives every
/// UAV a nominal input toward the grid's centre (2/s·(v_des − p), v_des up to v_max), else it hovers.
/// Prints when the smallest distance between UAVs first reaches d, the most UAVs braked in a step, how
/// often the smallest distance fell between steps while below d, and the smallest distance at the end.

#include "uav/constraints.h"
#include "uav/dynamics.h"
#include "uav/metrics.h"

#include "packed_swarm.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

int usage() {
  std::fprintf(stderr, "usage: packed_recovery N SPACING_M [--steps S] [--backhaul] [--ring] [--pull]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const int n = std::atoi(argv[1]);
  const double spacing_m = std::atof(argv[2]);
  int steps = 1200;
  bool backhaul = false, ring = false, pull = false;
  for (int k = 3; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--steps" && k + 1 < argc) {
      steps = std::atoi(argv[++k]);
    } else if (arg == "--backhaul") {
      backhaul = true;
    } else if (arg == "--ring") {
      ring = true;
    } else if (arg == "--pull") {
      pull = true;
    } else {
      return usage();
    }
  }
  if (n < 1 || n > 100 || !(spacing_m > 0.0) || steps < 1) return usage();

  const Eigen::Matrix2Xd positions = uav::testing::packed_grid_positions(n, spacing_m, ring);
  uav::SwarmState state = uav::SwarmState::at_rest(positions);
  const int m = state.size();
  const Eigen::Vector2d centre(0.5 * (n - 1) * spacing_m, 0.5 * (n - 1) * spacing_m);

  uav::ConstraintParams params;
  params.keep_backhaul = backhaul;
  uav::ConstraintFilter filter(params);
  const uav::DynamicsParams limits;
  const double h = 0.1, d = params.min_separation_m;
  int reached_at = -1, most_braked = 0, fell = 0;
  Eigen::Matrix2Xd nominal(2, m), corrected;
  for (int step = 0; step < steps; ++step) {
    nominal.setZero();
    if (pull)
      for (int i = 0; i < m; ++i) {
        const Eigen::Vector2d to = centre - state.positions_m.col(i);
        const double dist = to.norm();
        const double speed = std::min({limits.max_speed_mps, std::sqrt(limits.max_accel_mps2 * dist), dist});
        const Eigen::Vector2d wanted = dist > 0.0 ? Eigen::Vector2d(to / dist * speed) : Eigen::Vector2d::Zero();
        nominal.col(i) = 2.0 * (wanted - state.velocities_mps.col(i));
      }
    const double before_m = uav::min_alive_separation_m(state);
    filter.apply(state, nominal, h, limits, corrected);
    uav::integrate(corrected, h, limits, state);
    const double now_m = uav::min_alive_separation_m(state);
    most_braked = std::max(most_braked, filter.last_report().braked_uavs);
    if (before_m < d && now_m < before_m - 1e-9) ++fell;
    if (reached_at < 0 && now_m >= d - 1e-6) reached_at = step;
  }
  std::printf("grid %d x %d, %.1f m apart, %d UAVs%s%s%s\n", n, n, spacing_m, m, ring ? ", ring" : "",
              backhaul ? ", backhaul" : "", pull ? ", pulled to the centre" : ", hovering");
  if (reached_at >= 0)
    std::printf("reached d = %.0f m at t = %.1f s\n", d, (reached_at + 1) * h);
  else
    std::printf("did not reach d = %.0f m within %.1f s\n", d, steps * h);
  std::printf("most UAVs braked in a step: %d; steps in which the smallest distance fell below d: %d\n", most_braked,
              fell);
  std::printf("smallest distance at the end: %.3f m\n", uav::min_alive_separation_m(state));
  return 0;
}
