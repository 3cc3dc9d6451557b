#include "uav/rates.h"

#include "uav/approximate_interference.h"

#include "parallel.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace uav {

void compute_rates(const Users& users, const SwarmState& state, const Association& association,
                   const RadioParams& radio, const ReceivedPowerTable& power, UserQos& out, int threads,
                   ApproximateInterference* approximate) {
  if (radio.interference_tolerance > 0.0) {
    ApproximateInterference temporary;
    (approximate ? *approximate : temporary).compute(users, state, association, radio, power, out, threads);
    return;
  }
  const int n = users.size();
  const int m = state.size();
  out.sinr_db.assign(static_cast<std::size_t>(n), -std::numeric_limits<double>::infinity());
  out.rate_mbps.assign(static_cast<std::size_t>(n), 0.0);
  out.satisfied.assign(static_cast<std::size_t>(n), 0);
  const double noise_mw = dbm_to_mw(radio.noise_dbm);

  // Alive UAVs grouped by channel, coordinates contiguous: the interference sum of a user is a scan
  // over its serving channel's group only.
  const auto channels = static_cast<std::size_t>(radio.channels);
  std::vector<std::vector<double>> cx(channels), cy(channels);
  for (int i = 0; i < m; ++i) {
    if (!state.alive[static_cast<std::size_t>(i)]) continue;
    const auto c = static_cast<std::size_t>(state.channels[static_cast<std::size_t>(i)]);
    cx[c].push_back(state.positions_m(0, i));
    cy[c].push_back(state.positions_m(1, i));
  }

  detail::for_each_chunk(n, threads, [&](int, int begin, int end) {
  for (int k = begin; k < end; ++k) {
    const int serving = association.serving_uav[static_cast<std::size_t>(k)];
    if (serving < 0) continue;
    assert(state.alive[static_cast<std::size_t>(serving)]);
    const double x = users.positions_m(0, k);
    const double y = users.positions_m(1, k);
    const auto c = static_cast<std::size_t>(state.channels[static_cast<std::size_t>(serving)]);
    const std::vector<double>& gx = cx[c];
    const std::vector<double>& gy = cy[c];
    // Every co-channel UAV, in index order (ReceivedPowerTable::sum_at: a vectorised loop).
    const double total_mw = power.sum_at(gx.data(), gy.data(), gx.size(), x, y);
    const double sdx = state.positions_m(0, serving) - x;
    const double sdy = state.positions_m(1, serving) - y;
    const double signal_mw = power.at_sq(sdx * sdx + sdy * sdy);
    // The serving UAV is in its own channel's group; subtracting its term leaves the co-channel
    // interference (exactly 0 when it is alone on the channel).
    const double interference_mw = std::max(0.0, total_mw - signal_mw);
    const double sinr = signal_mw / (noise_mw + interference_mw);
    out.sinr_db[static_cast<std::size_t>(k)] = 10.0 * std::log10(sinr);
    const double rate = shannon_rate_mbps(sinr, radio.bandwidth_hz);
    out.rate_mbps[static_cast<std::size_t>(k)] = rate;
    out.satisfied[static_cast<std::size_t>(k)] = rate >= users.target_rate_mbps[static_cast<std::size_t>(k)] ? 1 : 0;
  }
  });
}

}  // namespace uav
