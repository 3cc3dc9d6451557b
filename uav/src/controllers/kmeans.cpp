#include "uav/controllers/kmeans.h"

#include "../check.h"

#include <algorithm>
#include <cmath>

namespace uav {

void KmeansParams::validate() const {
  detail::check_range("control.replan_interval_s", replan_interval_s, 0.0, 1e6, true);
}

// Re-plans every replan_interval_s, and at once when UAVs have failed since the last plan (an operator
// reacts to a lost UAV); the new channels are switches like Algorithm 1's.
void KmeansController::choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches) {
  const SwarmState& state = view.state;
  if (view.users.size() == 0) return;
  const int alive = state.alive_count();
  // 1e-9 s: times are sums of steps in floating point.
  if (placement_ && view.time_s < next_replan_s_ - 1e-9 && alive == placement_alive_) return;
  // Planned on where the users will be (control.anticipation_s): a copy with the predicted positions.
  if (view.users.predicted_positions_m.cols() > 0) {
    Users ahead = view.users;
    ahead.positions_m = view.users.predicted_positions_m;
    placement_ = plan_kmeans(ahead, state, view.fleet, view.radio.channels, view.threads);
  } else {
    placement_ = plan_kmeans(view.users, state, view.fleet, view.radio.channels, view.threads);
  }
  next_replan_s_ = view.time_s + params_.replan_interval_s;
  placement_alive_ = alive;
  for (int i = 0; i < state.size(); ++i) {
    const int to = placement_->channels[static_cast<std::size_t>(i)];
    if (to != state.channels[static_cast<std::size_t>(i)])
      switches.push_back({i, state.channels[static_cast<std::size_t>(i)], to, view.time_s});
  }
}

// The flight to the planned target at the speed from which the UAV can still brake (sqrt(a·d), a
// margin of 2 on the stopping distance v²/2a), slowing linearly (1/s) within the last few metres; the
// integrator's limits apply as with every controller. Before the first plan: hold still.
void KmeansController::control(const ControlView& view, ControlTerms& out) {
  const SwarmState& s = view.state;
  const double v_max = view.dynamics.max_speed_mps, a_max = view.dynamics.max_accel_mps2;
  constexpr double gain_per_s = 2.0;
  for (int i = 0; i < s.size(); ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector2d desired_mps = Eigen::Vector2d::Zero();
    if (placement_) {
      const Eigen::Vector2d z = placement_->targets_m.col(i) - s.positions_m.col(i);
      const double d = z.norm();
      if (d > 1e-9) desired_mps = z / d * std::min({v_max, std::sqrt(a_max * d), d * 1.0});
    }
    out.incentive.col(i) = gain_per_s * (desired_mps - s.velocities_mps.col(i));
  }
  out.total = out.lattice + out.consensus + out.incentive;
}

}  // namespace uav
