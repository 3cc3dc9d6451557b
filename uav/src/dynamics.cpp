#include "uav/dynamics.h"

#include "check.h"

namespace uav {

void DynamicsParams::validate() const {
  detail::check_range("uav.max_speed_mps", max_speed_mps, 0.0, 200.0, true);
  detail::check_range("uav.max_accel_mps2", max_accel_mps2, 0.0, 100.0, true);
}

void integrate(const Eigen::Matrix2Xd& controls_mps2, double dt_s, const DynamicsParams& dynamics,
               SwarmState& state) {
  for (int i = 0; i < state.size(); ++i) {
    if (!state.alive[static_cast<std::size_t>(i)]) {
      state.velocities_mps.col(i).setZero();
      continue;
    }
    const Eigen::Vector2d accel = clamp_norm(controls_mps2.col(i), dynamics.max_accel_mps2);
    const Eigen::Vector2d velocity =
        clamp_norm(state.velocities_mps.col(i) + accel * dt_s, dynamics.max_speed_mps);
    state.velocities_mps.col(i) = velocity;
    state.positions_m.col(i) += velocity * dt_s;
  }
}

}  // namespace uav
