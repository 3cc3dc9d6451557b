#include "uav/association.h"

#include "nearest_candidates.h"
#include "parallel.h"
#include "uav/spatial_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace uav {

namespace {

// The order in which a full UAV serves its candidates: premium first, then nearest first (squared
// distance to the nearest eligible UAV), then the lower user index.
bool served_before(const Users& users, const std::vector<double>& nearest_sq_m2, int lhs, int rhs) {
  const bool lp = users.classes[static_cast<std::size_t>(lhs)] == UserClass::premium;
  const bool rp = users.classes[static_cast<std::size_t>(rhs)] == UserClass::premium;
  if (lp != rp) return lp;
  const double ld = nearest_sq_m2[static_cast<std::size_t>(lhs)];
  const double rd = nearest_sq_m2[static_cast<std::size_t>(rhs)];
  if (ld != rd) return ld < rd;
  return lhs < rhs;
}

// The users a full nearest UAV left out, premium first, then nearest first, then by index, each take the
// nearest other eligible alive UAV within range that still has room. A spatial grid keeps
// it to the UAVs near each; it stays sequential, since each user's choice depends on who came before.
void overflow_to_next(const Users& users, const SwarmState& state, double range_sq_m2, int capacity, Association& out) {
  // Sorted on packed keys (the order of served_before: a total order, so any sort gives the same list).
  struct Key {
    bool regular;
    double nearest_sq_m2;
    int user;
    bool operator<(const Key& o) const {
      if (regular != o.regular) return !regular;
      if (nearest_sq_m2 != o.nearest_sq_m2) return nearest_sq_m2 < o.nearest_sq_m2;
      return user < o.user;
    }
  };
  std::vector<Key> keys;
  for (int k = 0; k < users.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (out.serving_uav[u] < 0 && out.nearest_uav[u] >= 0 && out.nearest_sq_m2[u] <= range_sq_m2)
      keys.push_back({users.classes[u] != UserClass::premium, out.nearest_sq_m2[u], k});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<int> left_out(keys.size());
  for (std::size_t a = 0; a < keys.size(); ++a) left_out[a] = keys[a].user;
  // The alive UAVs with room, in a spatial grid; a UAV leaves the grid when it fills.
  std::vector<int> index;
  std::vector<double> xs, ys;
  for (int i = 0; i < state.size(); ++i) {
    const auto v = static_cast<std::size_t>(i);
    if (!state.alive[v] || out.served[v] >= capacity) continue;
    index.push_back(i);
    xs.push_back(state.positions_m(0, i));
    ys.push_back(state.positions_m(1, i));
  }
  if (index.empty()) return;
  SpatialGrid grid;
  grid.build(xs, ys, index, std::sqrt(std::max(range_sq_m2, 1.0)));
  auto rooms = static_cast<int>(index.size());
  for (int k : left_out) {
    if (rooms == 0) break;
    const auto u = static_cast<std::size_t>(k);
    const bool premium = users.classes[u] == UserClass::premium;
    // The nearest UAV with room and of an eligible channel within range (≤ the range; equal distances
    // go to the lower UAV index), as a scan of every such UAV in index order gives.
    double best = 0.0;
    const int slot = grid.nearest(
        users.positions_m(0, k), users.positions_m(1, k),
        [&](int s) { return premium || state.channels[static_cast<std::size_t>(grid.ids()[static_cast<std::size_t>(s)])] == 0; },
        best, range_sq_m2);
    if (slot < 0) continue;
    const int uav = grid.ids()[static_cast<std::size_t>(slot)];
    out.serving_uav[u] = uav;
    --out.unserved_over_capacity;
    if (++out.served[static_cast<std::size_t>(uav)] >= capacity) {
      grid.remove(slot);  // full: no later user's candidate
      --rooms;
    }
  }
}

}  // namespace

void associate(const Users& users, const SwarmState& state, const FleetParams& fleet, Association& out,
               int threads) {
  const int n = users.size();
  const int m = state.size();
  if (static_cast<int>(users.classes.size()) != n || static_cast<int>(users.target_rate_mbps.size()) != n)
    throw std::invalid_argument("associate: users have " + std::to_string(n) + " positions but " +
                                std::to_string(users.classes.size()) + " classes and " +
                                std::to_string(users.target_rate_mbps.size()) + " targets");
  constexpr double inf = std::numeric_limits<double>::infinity();
  out.serving_uav.assign(static_cast<std::size_t>(n), -1);
  out.nearest_uav.assign(static_cast<std::size_t>(n), -1);
  out.nearest_sq_m2.assign(static_cast<std::size_t>(n), inf);
  out.candidates.assign(static_cast<std::size_t>(m), 0);
  out.served.assign(static_cast<std::size_t>(m), 0);
  out.unserved_out_of_range = 0;
  out.unserved_over_capacity = 0;

  // Alive UAVs, once for premium users (every channel) and once for regular users (channel 0 only),
  // each in a spatial grid (spatial_grid.h): a user's nearest eligible UAV is found among the few
  // cells around it, exactly the one a scan of every UAV finds (least distance, ties to the lower index).
  struct Packed {
    std::vector<int> index;
    std::vector<double> x, y;
    void add(int i, const Eigen::Vector2d& p) {
      index.push_back(i);
      x.push_back(p.x());
      y.push_back(p.y());
    }
  } any_channel, default_channel;
  for (int i = 0; i < m; ++i) {
    if (!state.alive[static_cast<std::size_t>(i)]) continue;
    any_channel.add(i, state.positions_m.col(i));
    if (state.channels[static_cast<std::size_t>(i)] == 0) default_channel.add(i, state.positions_m.col(i));
  }
  // In range: D² = d² + H² ≤ r²  ⇔  d² ≤ r² − H².
  const double range_sq_m2 = fleet.comm_range_m * fleet.comm_range_m - fleet.altitude_m * fleet.altitude_m;
  const double cell_m = std::sqrt(std::max(range_sq_m2, 1.0));
  SpatialGrid any_grid, default_grid;
  any_grid.build(any_channel.x, any_channel.y, any_channel.index, cell_m);
  default_grid.build(default_channel.x, default_channel.y, default_channel.index, cell_m);

  // Each bin of users gets once the short list of UAVs that can be nearest to it (nearest_candidates.h:
  // the same UAV and squared distance as the grid's per-user query, at a fraction of its cost).
  std::vector<std::uint8_t> is_premium(static_cast<std::size_t>(n)), is_regular(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    is_premium[static_cast<std::size_t>(k)] = users.classes[static_cast<std::size_t>(k)] == UserClass::premium;
    is_regular[static_cast<std::size_t>(k)] = !is_premium[static_cast<std::size_t>(k)];
  }
  detail::NearestCandidates any_nearest, default_nearest;
  any_nearest.build(users.positions_m, is_premium, any_grid);
  default_nearest.build(users.positions_m, is_regular, default_grid);

  detail::for_each_chunk(n, threads, [&](int, int begin, int end) {
    for (int k = begin; k < end; ++k) {
      const bool premium = is_premium[static_cast<std::size_t>(k)] != 0;
      if ((premium ? any_grid : default_grid).size() == 0) continue;
      double best = inf;
      const int nearest = (premium ? any_nearest : default_nearest)
                              .nearest(k, users.positions_m(0, k), users.positions_m(1, k), best);
      // No finite distance (a non-finite position): the first eligible UAV, at +inf, as a full scan gives.
      const int uav = nearest >= 0 ? nearest : (premium ? any_channel : default_channel).index.front();
      out.nearest_uav[static_cast<std::size_t>(k)] = uav;
      out.nearest_sq_m2[static_cast<std::size_t>(k)] = best;
    }
  });
  for (int k = 0; k < n; ++k) {
    const int uav = out.nearest_uav[static_cast<std::size_t>(k)];
    if (uav >= 0 && out.nearest_sq_m2[static_cast<std::size_t>(k)] <= range_sq_m2) {
      ++out.candidates[static_cast<std::size_t>(uav)];
    } else {
      ++out.unserved_out_of_range;
    }
  }

  // Capacity: bucket the candidates per UAV (counting sort keeps user order), then keep the first
  // N^max by (premium first, nearest first, lower index first).
  std::vector<int> offset(static_cast<std::size_t>(m) + 1, 0);
  for (int i = 0; i < m; ++i) offset[static_cast<std::size_t>(i) + 1] = offset[static_cast<std::size_t>(i)] + out.candidates[static_cast<std::size_t>(i)];
  std::vector<int> bucket(static_cast<std::size_t>(offset[static_cast<std::size_t>(m)]));
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (int k = 0; k < n; ++k) {
    const int uav = out.nearest_uav[static_cast<std::size_t>(k)];
    if (uav < 0 || out.nearest_sq_m2[static_cast<std::size_t>(k)] > range_sq_m2) continue;
    bucket[static_cast<std::size_t>(fill[static_cast<std::size_t>(uav)]++)] = k;
  }
  for (int i = 0; i < m; ++i) {
    auto first = bucket.begin() + offset[static_cast<std::size_t>(i)];
    auto last = bucket.begin() + offset[static_cast<std::size_t>(i) + 1];
    const auto count = static_cast<int>(last - first);
    if (count > fleet.capacity) {
      auto before = [&](int lhs, int rhs) { return served_before(users, out.nearest_sq_m2, lhs, rhs); };
      std::nth_element(first, first + fleet.capacity, last, before);
      out.unserved_over_capacity += count - fleet.capacity;
      last = first + fleet.capacity;
    }
    for (auto it = first; it != last; ++it) out.serving_uav[static_cast<std::size_t>(*it)] = i;
    out.served[static_cast<std::size_t>(i)] = static_cast<int>(last - first);
    assert(out.served[static_cast<std::size_t>(i)] <= fleet.capacity);
  }
  if (fleet.overflow_to_next_uav && out.unserved_over_capacity > 0)
    overflow_to_next(users, state, range_sq_m2, fleet.capacity, out);
}

}  // namespace uav
