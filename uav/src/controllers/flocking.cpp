#include "uav/controllers/flocking.h"

#include "uav/flocking_terms.h"

#include "../check.h"

#include <cmath>

namespace uav {

void FlockingParams::validate() const {
  detail::check_range("control.gamma_velocity_gain_per_s", gamma_velocity_gain_per_s, 0.0, 1e6);
  detail::check_range("control.gamma_position_gain_mps2", gamma_position_gain_mps2, 0.0, 1e6);
  detail::check_range("control.lattice_ratio", lattice_ratio, 1.0, 1e3, true);
}

// The crowd's velocity (the γ reference) from the centroid's motion between crowd updates: with several
// swarm steps per update the users stand still between them, so only a new users_time_s counts.
void FlockingController::update_crowd_velocity(const ControlView& view) {
  const Users& users = view.users;
  if (users.size() == 0 || (last_centroid_m_ && view.users_time_s <= last_centroid_time_s_)) return;
  const Eigen::Vector2d centroid = users.positions_m.rowwise().mean();
  if (last_centroid_m_) crowd_velocity_mps_ = (centroid - *last_centroid_m_) / (view.users_time_s - last_centroid_time_s_);
  last_centroid_m_ = centroid;
  last_centroid_time_s_ = view.users_time_s;
}

void FlockingController::control(const ControlView& view, ControlTerms& out) {
  update_crowd_velocity(view);
  LatticeOptions lattice;  // no over-capacity ramp; Olfati-Saber's range unless lattice_range_m sets one
  if (control_.lattice_range_m <= 0.0) lattice.range_m = flocking_.lattice_ratio * view.fleet.min_separation_m;
  lattice_and_consensus(view, control_, lattice, out);
  // Olfati-Saber's γ-agent: navigation to the users' centroid moving at the crowd's velocity.
  const SwarmState& s = view.state;
  const double k_gamma = flocking_.gamma_velocity_gain_per_s;
  if (view.users.size() == 0) {
    for (int i = 0; i < s.size(); ++i)
      if (s.alive[static_cast<std::size_t>(i)]) out.incentive.col(i) = -k_gamma * s.velocities_mps.col(i);
  } else {
    // The γ-agent at the users' anticipated centroid (control.anticipation_s; the present one without).
    const Eigen::Vector2d centroid = view.users.anticipated_positions_m().rowwise().mean();
    for (int i = 0; i < s.size(); ++i) {
      if (!s.alive[static_cast<std::size_t>(i)]) continue;
      const Eigen::Vector2d z = s.positions_m.col(i) - centroid;
      out.incentive.col(i) = -flocking_.gamma_position_gain_mps2 * z / std::sqrt(1.0 + z.squaredNorm()) -
                             k_gamma * (s.velocities_mps.col(i) - crowd_velocity_mps_);
    }
  }
  out.total = out.lattice + out.consensus + out.incentive;
}

}  // namespace uav
