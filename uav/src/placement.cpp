// The centralised kmeans reference: capacity-constrained clustering, minimum-travel assignment and
// channels (placement.h).

#include "uav/placement.h"

#include "uav/spatial_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace uav {
namespace {

// Farthest-point start: the user nearest the crowd's centroid, then repeatedly the user farthest from
// every centre chosen so far (lowest index on ties). Deterministic, and it spreads the start over
// well-separated groups, which a random start does not guarantee.
Eigen::Matrix2Xd farthest_point_start(const Eigen::Matrix2Xd& p, int k) {
  const int n = static_cast<int>(p.cols());
  Eigen::Matrix2Xd centres(2, k);
  const Eigen::Vector2d centroid = p.rowwise().mean();
  Eigen::Index first = 0;
  (p.colwise() - centroid).colwise().squaredNorm().minCoeff(&first);
  centres.col(0) = p.col(first);
  Eigen::VectorXd nearest = (p.colwise() - centres.col(0)).colwise().squaredNorm().transpose();
  for (int c = 1; c < k; ++c) {
    Eigen::Index next = 0;
    nearest.maxCoeff(&next);
    centres.col(c) = p.col(next);
    for (int u = 0; u < n; ++u) nearest(u) = std::min(nearest(u), (p.col(u) - centres.col(c)).squaredNorm());
  }
  return centres;
}

// Every user its nearest centre that still has room, the (user, centre) pairs taken in order of distance
// (ties: lower user, then lower centre).
//
// Done without sorting all n·k pairs (6 M at 20,000 users and 300 UAVs, most of a re-plan): a heap holds,
// for each unassigned user, its nearest centre among those that had room when it was computed, keyed
// (d², user, centre). Centres only ever fill, so that key is a lower bound of the user's pair with its
// nearest centre that has room now; when the least key's centre still has room, it is that pair and the
// least of all pairs still allowed, exactly the pair the sorted list reaches next; when it has filled,
// the user's key is recomputed. The nearest centre comes from a spatial grid that drops full centres
// (spatial_grid.h: least d², ties to the lower index, as a scan of the centres in order gives).
void assign_with_capacity(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& centres, int capacity,
                          std::vector<int>& cluster_of_user, std::vector<int>& sizes) {
  const int n = static_cast<int>(p.cols()), k = static_cast<int>(centres.cols());
  cluster_of_user.assign(static_cast<std::size_t>(n), -1);
  sizes.assign(static_cast<std::size_t>(k), 0);
  std::vector<double> xs(static_cast<std::size_t>(k)), ys(static_cast<std::size_t>(k));
  std::vector<int> ids(static_cast<std::size_t>(k));
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (int c = 0; c < k; ++c) {
    const auto a = static_cast<std::size_t>(c);
    xs[a] = centres(0, c);
    ys[a] = centres(1, c);
    ids[a] = c;
    lo_x = std::min(lo_x, xs[a]);
    hi_x = std::max(hi_x, xs[a]);
    lo_y = std::min(lo_y, ys[a]);
    hi_y = std::max(hi_y, ys[a]);
  }
  SpatialGrid grid;
  // The largest cell: the centres' extent (the grid picks a few centres a cell below it).
  const double extent = std::max({hi_x - lo_x, hi_y - lo_y, 1.0});
  grid.build(xs, ys, ids, std::isfinite(extent) ? extent : 1.0);
  struct Key {
    double d2;
    int user, centre;
    bool operator>(const Key& o) const {
      if (d2 != o.d2) return d2 > o.d2;
      return user != o.user ? user > o.user : centre > o.centre;
    }
  };
  auto nearest = [&](int u, Key& key) {
    double d2 = 0.0;
    const int slot = grid.nearest(p(0, u), p(1, u), [](int) { return true; }, d2);
    if (slot < 0) return false;
    key = {d2, u, grid.ids()[static_cast<std::size_t>(slot)]};
    return true;
  };
  std::vector<Key> heap;
  heap.reserve(static_cast<std::size_t>(n));
  for (int u = 0; u < n; ++u) {
    Key key{};
    if (nearest(u, key)) heap.push_back(key);
  }
  std::make_heap(heap.begin(), heap.end(), std::greater<>());
  int assigned = 0;
  const int can_assign = std::min(n, k * capacity);
  while (!heap.empty() && assigned < can_assign) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    Key key = heap.back();
    heap.pop_back();
    auto& size = sizes[static_cast<std::size_t>(key.centre)];
    if (size >= capacity) {  // filled since: the user's nearest centre with room now
      if (nearest(key.user, key)) {
        heap.push_back(key);
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
      continue;
    }
    cluster_of_user[static_cast<std::size_t>(key.user)] = key.centre;
    ++assigned;
    if (++size >= capacity) {
      // Drop the full centre from the grid. Its slot is the first holding its id: remove() moves a
      // cell's last live point into the freed slot, so a stale copy only ever lies after the live one.
      for (int slot = 0; slot < grid.size(); ++slot) {
        if (grid.ids()[static_cast<std::size_t>(slot)] != key.centre) continue;
        grid.remove(slot);
        break;
      }
    }
  }
}

}  // namespace

Clustering capacity_kmeans(const Users& users, int k, int capacity, int max_iterations) {
  if (k < 1 || capacity < 1 || max_iterations < 1)
    throw std::invalid_argument("capacity_kmeans: k, capacity and max_iterations must be >= 1");
  const Eigen::Matrix2Xd& p = users.positions_m;
  const int n = static_cast<int>(p.cols());
  Clustering out;
  if (n == 0) {
    out.centres_m.resize(2, 0);
    return out;
  }
  k = std::min(k, n);
  out.centres_m = farthest_point_start(p, k);
  std::vector<int> previous;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    assign_with_capacity(p, out.centres_m, capacity, out.cluster_of_user, out.sizes);
    // Centres move to the mean of their users; a centre that lost all keeps its place.
    Eigen::Matrix2Xd sums = Eigen::Matrix2Xd::Zero(2, k);
    for (int u = 0; u < n; ++u)
      if (const int c = out.cluster_of_user[static_cast<std::size_t>(u)]; c >= 0) sums.col(c) += p.col(u);
    for (int c = 0; c < k; ++c)
      if (out.sizes[static_cast<std::size_t>(c)] > 0) out.centres_m.col(c) = sums.col(c) / out.sizes[static_cast<std::size_t>(c)];
    if (out.cluster_of_user == previous) break;
    previous = out.cluster_of_user;
  }
  out.premium_users.assign(static_cast<std::size_t>(k), 0);
  for (int u = 0; u < n; ++u) {
    const int c = out.cluster_of_user[static_cast<std::size_t>(u)];
    if (c >= 0 && users.classes[static_cast<std::size_t>(u)] == UserClass::premium) ++out.premium_users[static_cast<std::size_t>(c)];
  }
  return out;
}

std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  if (rows == 0 || cols == 0) return std::vector<int>(static_cast<std::size_t>(rows), -1);
  if (rows > cols) {
    // Transposed: every row of the transpose (a column here) gets a row; the rest stay out.
    const std::vector<int> by_col = min_cost_assignment(cost.transpose());
    std::vector<int> out(static_cast<std::size_t>(rows), -1);
    for (int c = 0; c < cols; ++c) out[static_cast<std::size_t>(by_col[static_cast<std::size_t>(c)])] = c;
    return out;
  }
  // Hungarian algorithm with potentials (rows ≤ cols), 1-based with a virtual column 0.
  const double inf = std::numeric_limits<double>::infinity();
  const auto n = static_cast<std::size_t>(rows), m = static_cast<std::size_t>(cols);
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<std::size_t> row_of_col(m + 1, 0), way(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    std::size_t j0 = 0;
    std::vector<double> min_reduced(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = row_of_col[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = cost(static_cast<Eigen::Index>(i0 - 1), static_cast<Eigen::Index>(j - 1)) - u[i0] - v[j];
        if (reduced < min_reduced[j]) {
          min_reduced[j] = reduced;
          way[j] = j0;
        }
        if (min_reduced[j] < delta) {
          delta = min_reduced[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          min_reduced[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      row_of_col[j0] = row_of_col[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> out(n, -1);
  for (std::size_t j = 1; j <= m; ++j)
    if (row_of_col[j] != 0) out[row_of_col[j] - 1] = static_cast<int>(j - 1);
  return out;
}

Placement plan_kmeans(const Users& users, const SwarmState& state, const FleetParams& fleet, int channels) {
  if (users.size() == 0) throw std::invalid_argument("plan_kmeans: no users to place UAVs over");
  if (channels < 1) throw std::invalid_argument("plan_kmeans: channels must be >= 1");
  const int m = state.size();
  std::vector<int> alive;
  for (int i = 0; i < m; ++i)
    if (state.alive[static_cast<std::size_t>(i)]) alive.push_back(i);
  Placement plan;
  plan.targets_m = state.positions_m;
  plan.channels = state.channels;
  plan.cluster_of_uav.assign(static_cast<std::size_t>(m), -1);
  if (alive.empty()) return plan;
  plan.clustering = capacity_kmeans(users, static_cast<int>(alive.size()), fleet.capacity);
  const Eigen::Matrix2Xd& centres = plan.clustering.centres_m;
  const auto k = centres.cols();

  // Minimum total travel (horizontal distance) from the alive UAVs to the centres.
  Eigen::MatrixXd travel(static_cast<Eigen::Index>(alive.size()), k);
  for (std::size_t a = 0; a < alive.size(); ++a)
    for (Eigen::Index c = 0; c < k; ++c)
      travel(static_cast<Eigen::Index>(a), c) = (state.positions_m.col(alive[a]) - centres.col(c)).norm();
  const std::vector<int> centre_of = min_cost_assignment(travel);
  std::vector<int> uav_of_cluster(static_cast<std::size_t>(k), -1);
  for (std::size_t a = 0; a < alive.size(); ++a) {
    const int c = centre_of[a];
    plan.cluster_of_uav[static_cast<std::size_t>(alive[a])] = c;
    if (c >= 0) {
      plan.targets_m.col(alive[a]) = centres.col(c);
      uav_of_cluster[static_cast<std::size_t>(c)] = alive[a];
    }
  }

  // Channels: mostly-premium clusters, most premium users first (then lower cluster index), take the
  // private channels 1 … K−1 while they last; every other UAV is on channel 0.
  for (int i : alive) plan.channels[static_cast<std::size_t>(i)] = 0;
  std::vector<int> premium_heavy;
  for (Eigen::Index c = 0; c < k; ++c) {
    const auto cs = static_cast<std::size_t>(c);
    if (2 * plan.clustering.premium_users[cs] > plan.clustering.sizes[cs] && uav_of_cluster[cs] >= 0)
      premium_heavy.push_back(static_cast<int>(c));
  }
  std::stable_sort(premium_heavy.begin(), premium_heavy.end(), [&](int a, int b) {
    return plan.clustering.premium_users[static_cast<std::size_t>(a)] > plan.clustering.premium_users[static_cast<std::size_t>(b)];
  });
  for (std::size_t r = 0; r < premium_heavy.size() && static_cast<int>(r) + 1 < channels; ++r)
    plan.channels[static_cast<std::size_t>(uav_of_cluster[static_cast<std::size_t>(premium_heavy[r])])] = static_cast<int>(r) + 1;
  return plan;
}

}  // namespace uav
