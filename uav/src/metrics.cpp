#include "uav/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace uav {

QosMetrics summarize_qos(const Users& users, const Association& association, const UserQos& qos) {
  struct Sums {
    int users = 0, served = 0, satisfied = 0;
    double rate = 0.0, fulfilment = 0.0;
  } premium, regular;
  for (int k = 0; k < users.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    Sums& sums = users.classes[u] == UserClass::premium ? premium : regular;
    ++sums.users;
    if (association.serving_uav[u] >= 0) ++sums.served;
    if (qos.satisfied[u]) ++sums.satisfied;
    sums.rate += qos.rate_mbps[u];
    sums.fulfilment += std::min(qos.rate_mbps[u] / users.target_rate_mbps[u], 1.0);
  }
  auto finish = [](const Sums& s) {
    ClassMetrics c;
    c.users = s.users;
    if (s.users == 0) return c;
    c.served_frac = static_cast<double>(s.served) / s.users;
    c.mean_rate_mbps = s.rate / s.users;
    c.satisfied_frac = static_cast<double>(s.satisfied) / s.users;
    c.fulfilment = s.fulfilment / s.users;
    return c;
  };
  return {finish(premium), finish(regular)};
}

double min_alive_separation_m(const SwarmState& state) {
  double best_sq = std::numeric_limits<double>::infinity();
  for (int i = 0; i < state.size(); ++i) {
    if (!state.alive[static_cast<std::size_t>(i)]) continue;
    for (int j = i + 1; j < state.size(); ++j) {
      if (!state.alive[static_cast<std::size_t>(j)]) continue;
      best_sq = std::min(best_sq, (state.positions_m.col(i) - state.positions_m.col(j)).squaredNorm());
    }
  }
  return std::sqrt(best_sq);
}

bool backhaul_connected(const SwarmState& state, double comm_range_m) {
  std::vector<int> alive;
  for (int i = 0; i < state.size(); ++i)
    if (state.alive[static_cast<std::size_t>(i)]) alive.push_back(i);
  if (alive.empty()) return false;
  std::vector<std::uint8_t> reached(alive.size(), 0);
  std::vector<std::size_t> frontier{0};
  reached[0] = 1;
  std::size_t count = 1;
  const double range_sq = comm_range_m * comm_range_m;
  while (!frontier.empty()) {
    const std::size_t a = frontier.back();
    frontier.pop_back();
    for (std::size_t b = 0; b < alive.size(); ++b) {
      if (reached[b]) continue;
      if ((state.positions_m.col(alive[a]) - state.positions_m.col(alive[b])).squaredNorm() <= range_sq) {
        reached[b] = 1;
        ++count;
        frontier.push_back(b);
      }
    }
  }
  return count == alive.size();
}

bool backhaul_span_feasible(const Eigen::Matrix2Xd& user_positions_m, int alive_uavs, const FleetParams& fleet) {
  const Eigen::Index n = user_positions_m.cols();
  if (n == 0) return true;
  if (alive_uavs <= 0) return false;
  const double r = fleet.comm_range_m, h = fleet.altitude_m;
  const double reach_m = 2.0 * std::sqrt(std::max(0.0, r * r - h * h)) + static_cast<double>(alive_uavs - 1) * r;
  // A crowd whose bounding box has a diagonal within T is one part (every pair is within T), the answer
  // the cells below give it: checked first, without allocating, since a fleet's T (the chain of alive
  // UAVs) is usually far larger than the crowd and this runs at every recorded step.
  double x0 = user_positions_m(0, 0), x1 = x0, y0 = user_positions_m(1, 0), y1 = y0;
  for (Eigen::Index k = 1; k < n; ++k) {
    x0 = std::min(x0, user_positions_m(0, k));
    x1 = std::max(x1, user_positions_m(0, k));
    y0 = std::min(y0, user_positions_m(1, k));
    y1 = std::max(y1, user_positions_m(1, k));
  }
  if ((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) <= reach_m * reach_m) return true;
  // Cells of side T/√2: users sharing a cell are within T of each other, so each cell is one part; two
  // cells more than two apart along x or y hold no pair within T.
  const double side_m = reach_m / std::sqrt(2.0);
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<Eigen::Index>> cells;
  for (Eigen::Index k = 0; k < n; ++k)
    cells[{static_cast<std::int64_t>(std::floor(user_positions_m(0, k) / side_m)),
           static_cast<std::int64_t>(std::floor(user_positions_m(1, k) / side_m))}]
        .push_back(k);
  std::vector<const std::vector<Eigen::Index>*> members;
  std::vector<std::pair<std::int64_t, std::int64_t>> keys;
  for (const auto& [key, list] : cells) {
    keys.push_back(key);
    members.push_back(&list);
  }
  std::vector<std::size_t> parent(keys.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const double reach_sq = reach_m * reach_m;
  std::size_t parts = keys.size();
  for (std::size_t a = 0; a < keys.size() && parts > 1; ++a)
    for (std::size_t b = a + 1; b < keys.size() && parts > 1; ++b) {
      if (std::abs(keys[a].first - keys[b].first) > 2 || std::abs(keys[a].second - keys[b].second) > 2) continue;
      if (find(a) == find(b)) continue;
      bool joined = false;
      for (Eigen::Index i : *members[a]) {
        for (Eigen::Index j : *members[b])
          if ((user_positions_m.col(i) - user_positions_m.col(j)).squaredNorm() <= reach_sq) {
            joined = true;
            break;
          }
        if (joined) break;
      }
      if (joined) {
        parent[find(a)] = find(b);
        --parts;
      }
    }
  return parts == 1;
}

}  // namespace uav
