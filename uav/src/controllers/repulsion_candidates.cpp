// Per-bin repulsion candidates of the qos controller (repulsion_candidates.h).

#include "repulsion_candidates.h"

#include "../bin_layout.h"
#include "../parallel.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace uav::detail {

void RepulsionCandidates::build(const Eigen::Matrix2Xd& user_at_m, const std::vector<std::uint8_t>& pushes,
                                const std::vector<int>& pushed_channel, const SpatialGrid& alive_grid,
                                const SwarmState& state, double range_m, int threads) {
  const int n = static_cast<int>(user_at_m.cols());
  if (!pushed_channel.empty() && static_cast<int>(pushed_channel.size()) != n)
    throw std::invalid_argument("RepulsionCandidates::build: pushed_channel has " + std::to_string(pushed_channel.size()) +
                                " entries for " + std::to_string(n) + " users");
  list_of_user_.assign(static_cast<std::size_t>(n), -1);
  found_.clear();
  lists_.clear();
  longest_ = 0;
  entries_ = 0;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  int pushing = 0;
  for (int k = 0; k < n; ++k) {
    if (!pushes[static_cast<std::size_t>(k)]) continue;
    x0 = std::min(x0, user_at_m(0, k));
    x1 = std::max(x1, user_at_m(0, k));
    y0 = std::min(y0, user_at_m(1, k));
    y1 = std::max(y1, user_at_m(1, k));
    ++pushing;
  }
  if (pushing == 0) return;
  // About range / 8: a bin's list then covers (2r + r/8)² against a user's πr², and the lists stay few.
  const BinLayout layout(x0, y0, x1, y1, pushing, std::max(range_m / 8.0, 1.0));
  const double side = layout.side_m();
  found_of_bin_.assign(layout.bins(), -1);
  // First the numbering, in one pass over the users: bins and lists in the order the users first reach
  // them (so the lists' indices are those of a lazy build), and each bin's square.
  std::vector<std::pair<int, int>> square_of_found;  // (column, row)
  std::vector<std::pair<int, int>> found_and_channel_of_list;
  for (int k = 0; k < n; ++k) {
    if (!pushes[static_cast<std::size_t>(k)]) continue;
    const int bx = layout.column(user_at_m(0, k));
    const int by = layout.row(user_at_m(1, k));
    int& found_index = found_of_bin_[layout.bin(bx, by)];
    if (found_index < 0) {
      found_index = static_cast<int>(found_.size());
      found_.emplace_back();
      square_of_found.emplace_back(bx, by);
    }
    BinUavs& uavs = found_[static_cast<std::size_t>(found_index)];
    const int channel = pushed_channel.empty() ? -1 : std::max(-1, pushed_channel[static_cast<std::size_t>(k)]);
    int list_index = -1;
    for (const auto& [c, l] : uavs.list_of_channel)
      if (c == channel) list_index = l;
    if (list_index < 0) {
      list_index = static_cast<int>(found_and_channel_of_list.size());
      uavs.list_of_channel.emplace_back(channel, list_index);
      found_and_channel_of_list.emplace_back(found_index, channel);
    }
    list_of_user_[static_cast<std::size_t>(k)] = list_index;
  }
  // Then each bin's UAVs, one task a bin (parallel.h: the same lists for any thread count). Whether an
  // alive UAV can be within range of a point of the square: its distance to the square, with a margin far
  // above the rounding of the per-pair test ‖z‖² ≤ r² (so that no UAV in range is missed).
  const double reach_m = range_m * (1.0 + 1e-9) + 1e-9;
  const double half_diagonal_m = side * std::sqrt(0.5);
  // Each task fills vectors of its own and moves them in once: neighbouring bins' and lists' headers
  // share cache lines, which a push_back on each would pass between the cores.
  threads = threads_for_users(pushing, threads);
  for_each_task(static_cast<int>(found_.size()), threads, [&](int, int f) {
    std::vector<int> found;
    const auto [bx, by] = square_of_found[static_cast<std::size_t>(f)];
    const double lo_x = layout.lo_x_m(bx), hi_x = lo_x + side;
    const double lo_y = layout.lo_y_m(by), hi_y = lo_y + side;
    alive_grid.for_each_near(lo_x + 0.5 * side, lo_y + 0.5 * side, reach_m + half_diagonal_m, [&](int slot) {
      const int i = alive_grid.ids()[static_cast<std::size_t>(slot)];
      const double px = state.positions_m(0, i), py = state.positions_m(1, i);
      const double dx = std::max({lo_x - px, px - hi_x, 0.0});
      const double dy = std::max({lo_y - py, py - hi_y, 0.0});
      if (dx * dx + dy * dy <= reach_m * reach_m) found.push_back(i);
    });
    std::sort(found.begin(), found.end());
    found_[static_cast<std::size_t>(f)].uavs = std::move(found);
  });
  // And the lists: a bin's UAVs, on the list's channel only where it has one.
  lists_.resize(found_and_channel_of_list.size());
  for_each_task(static_cast<int>(lists_.size()), threads, [&](int, int l) {
    const auto [f, channel] = found_and_channel_of_list[static_cast<std::size_t>(l)];
    CandidateList list;
    for (int i : found_[static_cast<std::size_t>(f)].uavs) {
      const int on = state.channels[static_cast<std::size_t>(i)];
      if (channel >= 0 && on != channel) continue;
      list.x_m.push_back(state.positions_m(0, i));
      list.y_m.push_back(state.positions_m(1, i));
      list.id.push_back(i);
      list.channel.push_back(on);
      list.id_d.push_back(i);
      list.channel_d.push_back(on);
    }
    lists_[static_cast<std::size_t>(l)] = std::move(list);
  });
  for (const CandidateList& list : lists_) {
    longest_ = std::max(longest_, list.id.size());
    entries_ += list.id.size();
  }
}

const CandidateList& RepulsionCandidates::for_user(int k) const { return lists_[static_cast<std::size_t>(list_of(k))]; }

int RepulsionCandidates::list_of(int k) const {
  const int list = list_of_user_[static_cast<std::size_t>(k)];
  assert(list >= 0);
  return list;
}

}  // namespace uav::detail
