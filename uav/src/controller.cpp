#include "uav/controller.h"

namespace uav {

UsersInRange users_in_range(const Users& users, const SwarmState& state, const FleetParams& fleet) {
  const int m = state.size();
  const int n = users.size();
  const double range_sq = fleet.comm_range_m * fleet.comm_range_m - fleet.altitude_m * fleet.altitude_m;
  UsersInRange out;
  out.offsets.assign(static_cast<std::size_t>(m) + 1, 0);
  for (int i = 0; i < m; ++i) {
    out.offsets[static_cast<std::size_t>(i)] = static_cast<int>(out.users.size());
    if (!state.alive[static_cast<std::size_t>(i)]) continue;
    const Eigen::Vector2d q = state.positions_m.col(i);
    for (int k = 0; k < n; ++k)
      if ((users.positions_m.col(k) - q).squaredNorm() <= range_sq) out.users.push_back(k);
  }
  out.offsets[static_cast<std::size_t>(m)] = static_cast<int>(out.users.size());
  return out;
}

const UsersInRange& ControlView::users_in_range() const {
  if (!users_in_range_cache) users_in_range_cache = uav::users_in_range(users, state, fleet);
  return *users_in_range_cache;
}

void ControlTerms::reset(int uav_count) {
  lattice.setZero(2, uav_count);
  consensus.setZero(2, uav_count);
  incentive.setZero(2, uav_count);
  total.setZero(2, uav_count);
  seeking.assign(static_cast<std::size_t>(uav_count), 0);
}

void Controller::choose_channels(const ControlView& /*view*/, std::vector<ChannelSwitch>& /*switches*/) {}

}  // namespace uav
