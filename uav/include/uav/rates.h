#pragma once
/// @file rates.h
/// Per-user SINR and Shannon rate given an association:
/// SINR_k = P_r(k, serving) / (σ² + Σ_{j alive, j ≠ serving, channel_j = channel_serving} P_r(k, j)),
/// rate_k = B·log2(1 + SINR_k). Every alive UAV transmits on its channel, serving users or not.

#include "uav/association.h"
#include "uav/radio.h"
#include "uav/state.h"
#include "uav/types.h"

#include <vector>

namespace uav {

/// Per-user quality of service, indexed by the dense user index.
struct UserQos {
  std::vector<double> sinr_db;    ///< SINR [dB]; -inf when unserved.
  std::vector<double> rate_mbps;  ///< Shannon rate [Mbps]; 0 when unserved.
  std::vector<std::uint8_t> satisfied;  ///< 1 when rate ≥ the user's target.
};

class ApproximateInterference;

/// Computes SINR and rate of every user. `power` must be built for the same radio and altitude.
/// `threads`: worker threads (0: one per core); the result does not depend on it.
/// With radio.interference_tolerance = 0 (the default) the interference sum is exact; above 0 it is the
/// approximate sum of approximate_interference.h, run in `approximate` (its buffers and counters; null:
/// a temporary one), and `approximate` is not touched otherwise.
void compute_rates(const Users& users, const SwarmState& state, const Association& association,
                   const RadioParams& radio, const ReceivedPowerTable& power, UserQos& out, int threads = 1,
                   ApproximateInterference* approximate = nullptr);

}  // namespace uav
