// The centralised kmeans reference: capacity-constrained clustering, minimum-travel assignment and
// channels (placement.h).

#include "uav/placement.h"

#include "uav/spatial_grid.h"

#include "parallel.h"
#include "radix_sort.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace uav {
namespace {

// Farthest-point start: the user nearest the crowd's centroid, then repeatedly the user farthest from
// every centre chosen so far (lowest index on ties). Deterministic, and it spreads the start over
// well-separated groups, which a random start does not guarantee. k passes over the users, each a loop
// over contiguous arrays the compiler vectorises (dx·dx + dy·dy, as Eigen's squaredNorm sums it).
Eigen::Matrix2Xd farthest_point_start(const Eigen::Matrix2Xd& p, int k) {
  const auto n = static_cast<std::size_t>(p.cols());
  Eigen::Matrix2Xd centres(2, k);
  const Eigen::Vector2d centroid = p.rowwise().mean();
  Eigen::Index first = 0;
  (p.colwise() - centroid).colwise().squaredNorm().minCoeff(&first);
  centres.col(0) = p.col(first);
  std::vector<double> xs(n), ys(n), nearest(n);
  for (std::size_t u = 0; u < n; ++u) {
    xs[u] = p(0, static_cast<Eigen::Index>(u));
    ys[u] = p(1, static_cast<Eigen::Index>(u));
    const double dx = xs[u] - centres(0, 0), dy = ys[u] - centres(1, 0);
    nearest[u] = dx * dx + dy * dy;
  }
  for (int c = 1; c < k; ++c) {
    // The first index of the largest value, as Eigen's maxCoeff gives.
    const double largest = *std::max_element(nearest.begin(), nearest.end());
    const auto next = static_cast<Eigen::Index>(std::find(nearest.begin(), nearest.end(), largest) - nearest.begin());
    centres.col(c) = p.col(next);
    const double cx = centres(0, c), cy = centres(1, c);
    for (std::size_t u = 0; u < n; ++u) {
      const double dx = xs[u] - cx, dy = ys[u] - cy;
      nearest[u] = std::min(nearest[u], dx * dx + dy * dy);
    }
  }
  return centres;
}

// Every user its nearest centre that still has room, the (user, centre) pairs taken in order of distance
// (ties: lower user, then lower centre).
//
// Done without sorting all n·k pairs (6 M at 20,000 users and 300 UAVs): each user's key is its nearest
// centre among those that had room when the key was computed, (d², user, centre). Centres only ever
// fill, so a key is a lower bound of the user's pair with its nearest centre that has room now; when the
// least key's centre still has room, it is that pair and the least of all pairs still allowed, exactly the
// pair the sorted list reaches next; when it has filled, the user's key is recomputed. The first keys
// (every centre has room) are computed over chunks of users on `threads` threads and sorted once by a
// stable radix sort on d² (users enter in index order, so equal d² stay in user order); keys recomputed
// later go to a heap, and each pick takes the lesser of the sorted list's next key and the heap's least.
// So the keys are taken in the order one heap of them all gives (each user has one key at a time: keys
// never tie), whatever the thread count. The nearest centre comes from a spatial grid that drops full
// centres (spatial_grid.h: least d², ties to the lower index, as a scan of the centres in order gives).
struct AssignScratch {
  std::vector<std::uint64_t> keys, key_scratch;
  std::vector<int> users, user_scratch, centre_of;
  std::vector<double> d2_of;
};

void assign_with_capacity(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& centres, int capacity, int threads,
                          AssignScratch& scratch, std::vector<int>& cluster_of_user, std::vector<int>& sizes) {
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
  // The largest cell a quarter of the centres' extent: the grid then sizes its cells at the centres'
  // density (a few a cell) down to 1/64 of the extent, so that a query at 300 centres visits about twenty
  // (the full extent's 1/16 floor made it sixty: 120 against 75 ns a user at 20,000 / 300).
  const double extent = std::max({hi_x - lo_x, hi_y - lo_y, 1.0});
  grid.build(xs, ys, ids, std::isfinite(extent) ? extent / 4.0 : 1.0);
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

  // The first keys, chunk by chunk (a user without a finite position has none).
  scratch.centre_of.assign(static_cast<std::size_t>(n), -1);
  scratch.d2_of.resize(static_cast<std::size_t>(n));
  detail::for_each_chunk(n, threads, [&](int, int begin, int end) {
    for (int u = begin; u < end; ++u) {
      Key key{};
      if (!nearest(u, key)) continue;
      scratch.centre_of[static_cast<std::size_t>(u)] = key.centre;
      scratch.d2_of[static_cast<std::size_t>(u)] = key.d2;
    }
  });
  scratch.keys.clear();
  scratch.users.clear();
  for (int u = 0; u < n; ++u) {
    if (scratch.centre_of[static_cast<std::size_t>(u)] < 0) continue;
    scratch.keys.push_back(detail::nonnegative_double_key(scratch.d2_of[static_cast<std::size_t>(u)]));
    scratch.users.push_back(u);
  }
  detail::radix_sort_stable(scratch.keys, scratch.users, scratch.key_scratch, scratch.user_scratch);

  std::vector<Key> heap;  // the recomputed keys
  std::size_t next = 0;   // the sorted list's next key
  int assigned = 0;
  const int can_assign = std::min(n, k * capacity);
  while (assigned < can_assign) {
    Key key{};
    if (next < scratch.users.size()) {
      const int u = scratch.users[next];
      key = {scratch.d2_of[static_cast<std::size_t>(u)], u, scratch.centre_of[static_cast<std::size_t>(u)]};
    }
    const bool from_list = next < scratch.users.size() && (heap.empty() || heap.front() > key);
    if (from_list) {
      ++next;
    } else if (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<>());
      key = heap.back();
      heap.pop_back();
    } else {
      break;
    }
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

Clustering capacity_kmeans(const Users& users, int k, int capacity, int max_iterations, int threads) {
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
  AssignScratch scratch;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    assign_with_capacity(p, out.centres_m, capacity, threads, scratch, out.cluster_of_user, out.sizes);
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

Placement plan_kmeans(const Users& users, const SwarmState& state, const FleetParams& fleet, int channels, int threads) {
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
  plan.clustering =
      capacity_kmeans(users, static_cast<int>(alive.size()), fleet.capacity, kKmeansMaxIterations, threads);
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
