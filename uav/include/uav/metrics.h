#pragma once
/// @file metrics.h
/// Per-class aggregates of one QoS evaluation and swarm-topology figures, as the outputs report them.
/// Every aggregate is defined on an empty class (0 users): fractions and means are 0, never NaN.

#include "uav/association.h"
#include "uav/rates.h"
#include "uav/state.h"
#include "uav/types.h"

namespace uav {

/// Aggregates over the users of one class.
struct ClassMetrics {
  int users = 0;                ///< Users of this class.
  double served_frac = 0.0;     ///< Associated within range and capacity [-].
  double mean_rate_mbps = 0.0;  ///< Mean rate over the class's users, unserved count as 0 [Mbps].
  double satisfied_frac = 0.0;  ///< Rate ≥ target [-].
  double fulfilment = 0.0;      ///< Mean of min(rate/target, 1) [-].
};

struct QosMetrics {
  ClassMetrics premium;
  ClassMetrics regular;
};

[[nodiscard]] QosMetrics summarize_qos(const Users& users, const Association& association, const UserQos& qos);

/// Smallest horizontal distance between two alive UAVs [m]; +inf with fewer than two alive.
[[nodiscard]] double min_alive_separation_m(const SwarmState& state);

/// Whether `alive_uavs` UAVs whose backhaul is connected could reach every user at all: false when the
/// users' minimum spanning tree has an edge longer than 2·R_h + (alive_uavs − 1)·r (R_h = sqrt(r² − H²),
/// the horizontal coverage radius; r = comm_range_m). Why that bound: cutting that edge splits the users
/// into two sets at least its length apart; a UAV serving each set is within R_h of it, and the two are
/// joined by a path of at most alive_uavs − 1 links of ≤ r. A necessary condition, so "false" is certain
/// (no connected swarm serves every user) and "true" may be optimistic. True with no user; false with no
/// UAV alive and a user. O(users) with cells of side T/√2 (every pair in one cell is within T).
[[nodiscard]] bool backhaul_span_feasible(const Eigen::Matrix2Xd& user_positions_m, int alive_uavs, const FleetParams& fleet);

/// True when the alive UAVs form one connected graph with links of length ≤ `comm_range_m` (the UAV
/// backhaul). True for one alive UAV; false for none.
[[nodiscard]] bool backhaul_connected(const SwarmState& state, double comm_range_m);

}  // namespace uav
