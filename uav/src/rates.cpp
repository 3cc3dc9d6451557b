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

  // A user's rate from its serving channel's total received power [mW].
  const auto finish = [&](int k, double total_mw) {
    const int serving = association.serving_uav[static_cast<std::size_t>(k)];
    const double sdx = state.positions_m(0, serving) - users.positions_m(0, k);
    const double sdy = state.positions_m(1, serving) - users.positions_m(1, k);
    const double signal_mw = power.at_sq(sdx * sdx + sdy * sdy);
    // The serving UAV is in its own channel's group; subtracting its term leaves the co-channel
    // interference (exactly 0 when it is alone on the channel).
    const double interference_mw = std::max(0.0, total_mw - signal_mw);
    const double sinr = signal_mw / (noise_mw + interference_mw);
    out.sinr_db[static_cast<std::size_t>(k)] = 10.0 * std::log10(sinr);
    const double rate = shannon_rate_mbps(sinr, radio.bandwidth_hz);
    out.rate_mbps[static_cast<std::size_t>(k)] = rate;
    out.satisfied[static_cast<std::size_t>(k)] = rate >= users.target_rate_mbps[static_cast<std::size_t>(k)] ? 1 : 0;
  };

  detail::for_each_chunk(n, threads, [&](int, int begin, int end) {
    // Served users wait per channel until kBatch of them can be summed together against that channel's
    // UAVs (ReceivedPowerTable::sum_at_each: the same bits as one sum_at each, 1.2–1.4× faster a pair).
    constexpr int kBatch = 8;
    struct Batch {
      int count = 0;
      int user[kBatch];
      double x[kBatch], y[kBatch], total_mw[kBatch];
    };
    std::vector<Batch> batches(channels);
    const auto sum_batch = [&](std::size_t c) {
      Batch& b = batches[c];
      power.sum_at_each(cx[c].data(), cy[c].data(), cx[c].size(), b.x, b.y, static_cast<std::size_t>(b.count),
                        b.total_mw);
      for (int i = 0; i < b.count; ++i) finish(b.user[i], b.total_mw[i]);
      b.count = 0;
    };
    for (int k = begin; k < end; ++k) {
      const int serving = association.serving_uav[static_cast<std::size_t>(k)];
      if (serving < 0) continue;
      assert(state.alive[static_cast<std::size_t>(serving)]);
      const auto c = static_cast<std::size_t>(state.channels[static_cast<std::size_t>(serving)]);
      Batch& b = batches[c];
      b.user[b.count] = k;
      b.x[b.count] = users.positions_m(0, k);
      b.y[b.count] = users.positions_m(1, k);
      if (++b.count == kBatch) sum_batch(c);
    }
    for (std::size_t c = 0; c < channels; ++c)
      if (batches[c].count > 0) sum_batch(c);
  });
}

}  // namespace uav
