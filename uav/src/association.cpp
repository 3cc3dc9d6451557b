#include "uav/association.h"

#include "bin_layout.h"
#include "nearest_candidates.h"
#include "parallel.h"
#include "radix_sort.h"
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
void overflow_to_next(const Users& users, const SwarmState& state, double range_sq_m2, int capacity, int threads,
                      Association& out) {
  // In the order of served_before: premium first (the flag in the key's top bit), then nearest first,
  // then by user index (the users enter in index order and the sort is stable: radix_sort.h).
  std::vector<std::uint64_t> keys, key_scratch;
  std::vector<int> left_out, user_scratch;
  for (int k = 0; k < users.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (out.serving_uav[u] >= 0 || out.nearest_uav[u] < 0 || !(out.nearest_sq_m2[u] <= range_sq_m2)) continue;
    const std::uint64_t regular = users.classes[u] != UserClass::premium ? 1u : 0u;
    keys.push_back(regular << 63 | detail::nonnegative_double_key(out.nearest_sq_m2[u]));
    left_out.push_back(k);
  }
  detail::radix_sort_stable(keys, left_out, key_scratch, user_scratch);
  if (left_out.empty()) return;
  // The alive UAVs with room, in a spatial grid, and, once per bin of left-out users (squares of r/16 or r/4),
  // the list of those within range of the bin's square, nearest to its centre first. A user scans its
  // bin's list, skipping the UAVs that filled since, and stops once every later UAV is provably farther
  // than the best found: the UAV a scan of every UAV with room gives (least squared distance within
  // range, ties to the lower index), at a fraction of a grid walk's cost per user.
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
  const double range_m = std::sqrt(std::max(range_sq_m2, 0.0));
  SpatialGrid grid;
  grid.build(xs, ys, index, std::max(range_m, 1.0));
  struct Candidate {
    double center_m;  // distance to the bin's centre
    double x_m, y_m;
    int uav;
    bool default_channel;
  };
  struct Bin {
    double center_x_m, center_y_m, half_diagonal_m;
    double margin_m;  // far above the rounding of the distances below (the scan's bound)
    std::vector<Candidate> list;
    // next[c]: the list index from which to look for a UAV with room at or after c (c itself until it is
    // seen full). A UAV that fills stays full, so a scan skips every full UAV once per bin, not once per
    // user (a disjoint-set "next" with path compression): the UAVs nearest a bin fill first.
    std::vector<std::size_t> next;
  };
  // The left-out users' positions and classes in their order (one gather, so that the scan below reads
  // them in sequence), and their bounding box.
  const std::size_t count = left_out.size();
  std::vector<double> left_x(count), left_y(count);
  std::vector<std::uint8_t> left_premium(count);
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::size_t a = 0; a < count; ++a) {
    const int k = left_out[a];
    left_x[a] = users.positions_m(0, k);
    left_y[a] = users.positions_m(1, k);
    left_premium[a] = users.classes[static_cast<std::size_t>(k)] == UserClass::premium;
    x0 = std::min(x0, left_x[a]);
    x1 = std::max(x1, left_x[a]);
    y0 = std::min(y0, left_y[a]);
    y1 = std::max(y1, left_y[a]);
  }
  // Left-out users are within range of a UAV, so finite; their bins grow while too many. Squares of r/16
  // where thousands are left out (a user then visits ~4 UAVs instead of ~11 at r/4, measured on the city
  // benchmark's 17,000), of r/4 below that, where the squares' lists would cost more than they save.
  const double side_m = range_m / (count >= 2048 ? 16.0 : 4.0);
  const detail::BinLayout layout(x0, y0, x1, y1, static_cast<int>(left_out.size()), std::max(side_m, 1.0));
  const double side = layout.side_m();
  // Each left-out user's square, in one pass apart from the scan (whose branches would otherwise stall
  // on these divisions), and the squares in the order the users first reach them.
  std::vector<int> bin_of_cell(layout.bins(), -1);
  std::vector<int> left_bin(count);
  std::vector<std::pair<int, int>> bin_square;  // (column, row) of each bin
  for (std::size_t a = 0; a < count; ++a) {
    const int bx = layout.column(left_x[a]), by = layout.row(left_y[a]);
    int& b = bin_of_cell[layout.bin(bx, by)];
    if (b < 0) {
      b = static_cast<int>(bin_square.size());
      bin_square.emplace_back(bx, by);
    }
    left_bin[a] = b;
  }
  // The bins' lists depend only on the UAVs with room now (a scan skips those that fill later), so they
  // are made before the scan, one task each, on the swarm's threads.
  std::vector<Bin> bins(bin_square.size());
  detail::for_each_task(static_cast<int>(bins.size()), detail::threads_for_users(static_cast<int>(count), threads),
                        [&](int, int b) {
    Bin& bin = bins[static_cast<std::size_t>(b)];
    const auto [bx, by] = bin_square[static_cast<std::size_t>(b)];
    // The square, widened by a hair against the rounding of the bin's index.
    const double lo_x = layout.lo_x_m(bx), lo_y = layout.lo_y_m(by);
    const double pad_m = 1e-9 * (side + std::abs(lo_x) + std::abs(lo_y)) + 1e-9;
    bin.center_x_m = lo_x + 0.5 * side;
    bin.center_y_m = lo_y + 0.5 * side;
    bin.half_diagonal_m = (0.5 * side + pad_m) * std::sqrt(2.0);
    bin.margin_m = 1e-9 * (bin.half_diagonal_m + std::abs(bin.center_x_m) + std::abs(bin.center_y_m)) + 1e-9;
    const double reach_m = range_m * (1.0 + 1e-9) + 1e-9 + bin.half_diagonal_m;
    grid.for_each_near(bin.center_x_m, bin.center_y_m, reach_m, [&](int slot) {
      const double px = grid.xs()[static_cast<std::size_t>(slot)], py = grid.ys()[static_cast<std::size_t>(slot)];
      // Within a few ulps of the true distance (the scan's margin covers them; hypot's care for overflow
      // costs more than the rest of the list's making).
      const double cx = px - bin.center_x_m, cy = py - bin.center_y_m;
      const double center_m = std::sqrt(cx * cx + cy * cy);
      if (!(center_m <= reach_m)) return;
      const int uav = grid.ids()[static_cast<std::size_t>(slot)];
      bin.list.push_back({center_m, px, py, uav, state.channels[static_cast<std::size_t>(uav)] == 0});
    });
    std::sort(bin.list.begin(), bin.list.end(), [](const Candidate& a, const Candidate& c) {
      return a.center_m != c.center_m ? a.center_m < c.center_m : a.uav < c.uav;
    });
    bin.next.resize(bin.list.size() + 1);
    for (std::size_t c = 0; c <= bin.list.size(); ++c) bin.next[c] = c;
  });
  auto rooms = static_cast<int>(index.size());
  for (std::size_t a = 0; a < count; ++a) {
    if (rooms == 0) break;
    const bool premium = left_premium[a] != 0;
    const double x = left_x[a], y = left_y[a];
    Bin& bin = bins[static_cast<std::size_t>(left_bin[a])];
    // The first index ≥ c of a UAV with room (the list's end if none), compressing the path walked.
    const auto with_room = [&](std::size_t c) {
      std::size_t at = c;
      while (at < bin.list.size()) {
        if (bin.next[at] != at) {
          at = bin.next[at];
        } else if (out.served[static_cast<std::size_t>(bin.list[at].uav)] >= capacity) {
          bin.next[at] = at + 1;
          ++at;
        } else {
          break;
        }
      }
      while (c < at) {
        const std::size_t following = bin.next[c];
        bin.next[c] = at;
        c = following;
      }
      return at;
    };
    // A UAV at distance c from the centre is at least c − half diagonal from every user of the bin; the
    // margin stands far above the rounding of these distances.
    const double margin_m = bin.margin_m;
    double best_sq = std::numeric_limits<double>::infinity();
    int best = -1;
    for (std::size_t at = with_room(0); at < bin.list.size(); at = with_room(at + 1)) {
      const Candidate& c = bin.list[at];
      const double lower_m = c.center_m - bin.half_diagonal_m - margin_m * (1.0 + c.center_m);
      if (lower_m > 0.0 && lower_m * lower_m > best_sq) break;
      if (!(premium || c.default_channel)) continue;  // with_room skipped the full ones
      // The expression of SpatialGrid::nearest, whose answer this is.
      const double dx = c.x_m - x;
      const double dy = c.y_m - y;
      const double d2 = dx * dx + dy * dy;
      if (d2 > range_sq_m2) continue;
      if (d2 < best_sq || (d2 == best_sq && c.uav < best)) {
        best_sq = d2;
        best = c.uav;
      }
    }
    if (best < 0) continue;
    out.serving_uav[static_cast<std::size_t>(left_out[a])] = best;
    --out.unserved_over_capacity;
    if (++out.served[static_cast<std::size_t>(best)] >= capacity) --rooms;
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
  // The two builds are independent: one task each (parallel.h), on two threads when there are.
  detail::NearestCandidates any_nearest, default_nearest;
  detail::for_each_task(2, detail::threads_for_users(n, threads), [&](int, int task) {
    if (task == 0) {
      any_nearest.build(users.positions_m, is_premium, any_grid);
    } else {
      default_nearest.build(users.positions_m, is_regular, default_grid);
    }
  });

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
  // Each UAV's bucket is its own (its users, its count): one task per UAV (parallel.h).
  detail::for_each_task(m, detail::threads_for_users(n, threads), [&](int, int i) {
    auto first = bucket.begin() + offset[static_cast<std::size_t>(i)];
    auto last = bucket.begin() + offset[static_cast<std::size_t>(i) + 1];
    if (last - first > fleet.capacity) {
      auto before = [&](int lhs, int rhs) { return served_before(users, out.nearest_sq_m2, lhs, rhs); };
      std::nth_element(first, first + fleet.capacity, last, before);
      last = first + fleet.capacity;
    }
    for (auto it = first; it != last; ++it) out.serving_uav[static_cast<std::size_t>(*it)] = i;
    out.served[static_cast<std::size_t>(i)] = static_cast<int>(last - first);
    assert(out.served[static_cast<std::size_t>(i)] <= fleet.capacity);
  });
  for (int i = 0; i < m; ++i)
    out.unserved_over_capacity += std::max(0, out.candidates[static_cast<std::size_t>(i)] - fleet.capacity);
  if (fleet.overflow_to_next_uav && out.unserved_over_capacity > 0)
    overflow_to_next(users, state, range_sq_m2, fleet.capacity, threads, out);
}

}  // namespace uav
