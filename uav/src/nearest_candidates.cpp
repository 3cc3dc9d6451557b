// Per-bin nearest-UAV candidates of association (nearest_candidates.h).

#include "nearest_candidates.h"

#include "bin_layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

namespace uav::detail {

void NearestCandidates::build(const Eigen::Matrix2Xd& user_at_m, const std::vector<std::uint8_t>& member,
                              const SpatialGrid& points) {
  const int n = static_cast<int>(user_at_m.cols());
  assert(member.size() == static_cast<std::size_t>(n));
  list_of_user_.assign(static_cast<std::size_t>(n), -1);
  list_start_.clear();
  x_m_.clear();
  y_m_.clear();
  id_.clear();
  longest_ = 0;
  if (points.size() == 0) return;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  int members = 0;
  for (int k = 0; k < n; ++k) {
    const double x = user_at_m(0, k), y = user_at_m(1, k);
    if (!member[static_cast<std::size_t>(k)] || !std::isfinite(x) || !std::isfinite(y)) continue;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
    ++members;
  }
  if (members == 0) return;
  // About half the points' cell side (itself about twice their mean spacing): a list then holds ~10
  // points at a swarm's own density, and the bins stay few where the crowd is dense.
  const BinLayout layout(x0, y0, x1, y1, members, std::max(0.5 * points.cell_m(), 1e-3));
  list_of_bin_.assign(layout.bins(), -1);
  list_start_.push_back(0);
  for (int k = 0; k < n; ++k) {
    const double x = user_at_m(0, k), y = user_at_m(1, k);
    if (!member[static_cast<std::size_t>(k)] || !std::isfinite(x) || !std::isfinite(y)) continue;
    const int bx = layout.column(x);
    const int by = layout.row(y);
    int& list = list_of_bin_[layout.bin(bx, by)];
    if (list < 0) {
      list = static_cast<int>(list_start_.size()) - 1;
      // The square is the bin's, widened to hold its users whatever the rounding of bin_index (a user
      // clamped into the last bin, or on an edge).
      list_square(layout.lo_x_m(bx), layout.lo_y_m(by), layout.side_m(), points);
      list_start_.push_back(static_cast<int>(id_.size()));
      longest_ = std::max(longest_, static_cast<std::size_t>(list_start_.back() - list_start_[list_start_.size() - 2]));
    }
    list_of_user_[static_cast<std::size_t>(k)] = list;
  }
}

void NearestCandidates::list_square(double lo_x, double lo_y, double side, const SpatialGrid& points) {
  // Widened by a hair on every side: bin_index's floor may put a user on an edge in either bin.
  const double pad_m = 1e-9 * (side + std::abs(lo_x) + std::abs(lo_y)) + 1e-9;
  const double ax = lo_x - pad_m, bx = lo_x + side + pad_m;
  const double ay = lo_y - pad_m, by = lo_y + side + pad_m;
  const double cx = 0.5 * (ax + bx), cy = 0.5 * (ay + by);
  const double half_diagonal_m = 0.5 * std::hypot(bx - ax, by - ay);
  found_.clear();
  double center_sq = 0.0;
  const int near_slot = points.nearest(cx, cy, [](int) { return true; }, center_sq);
  const double upper0_m = std::sqrt(center_sq) + half_diagonal_m;  // ≥ every place's nearest distance
  const auto& xs = points.xs();
  const auto& ys = points.ys();
  if (std::isfinite(side) && near_slot >= 0 && std::isfinite(upper0_m)) {
    // Every point within upper0 of the square (the kept ones below, margin included) is within
    // upper0 + half diagonal of its centre.
    const double gather_m = (upper0_m + half_diagonal_m) * (1.0 + 4e-9) + 4e-9 * (std::abs(cx) + std::abs(cy) + side + 1.0);
    points.for_each_near(cx, cy, gather_m, [&](int slot) { found_.push_back(slot); });
    // U: the least, over the found points, of the greatest distance to the square. A point farther than U
    // from the whole square is farther from each place in it than that place's nearest point.
    double upper_m = upper0_m;
    for (int slot : found_) {
      const double px = xs[static_cast<std::size_t>(slot)], py = ys[static_cast<std::size_t>(slot)];
      const double fx = std::max(px - ax, bx - px), fy = std::max(py - ay, by - py);
      upper_m = std::min(upper_m, std::sqrt(fx * fx + fy * fy));
    }
    // The margin stands far above the rounding of the users' dx² + dy² (a few ulps of the coordinates).
    const double keep_m = upper_m * (1.0 + 1e-9) + 1e-9 * (std::abs(cx) + std::abs(cy) + side) + 1e-9;
    std::erase_if(found_, [&](int slot) {
      const double px = xs[static_cast<std::size_t>(slot)], py = ys[static_cast<std::size_t>(slot)];
      const double dx = std::max({ax - px, px - bx, 0.0}), dy = std::max({ay - py, py - by, 0.0});
      return !(dx * dx + dy * dy <= keep_m * keep_m);
    });
  } else {
    // No finite bound (coordinates near overflow): every point, which the scan then decides exactly.
    found_.resize(static_cast<std::size_t>(points.size()));
    std::iota(found_.begin(), found_.end(), 0);
  }
  const auto& ids = points.ids();
  std::sort(found_.begin(), found_.end(),
            [&](int a, int b) { return ids[static_cast<std::size_t>(a)] < ids[static_cast<std::size_t>(b)]; });
  for (int slot : found_) {
    x_m_.push_back(xs[static_cast<std::size_t>(slot)]);
    y_m_.push_back(ys[static_cast<std::size_t>(slot)]);
    id_.push_back(ids[static_cast<std::size_t>(slot)]);
  }
}

int NearestCandidates::nearest(int k, double x, double y, double& best_sq_m2) const {
  best_sq_m2 = std::numeric_limits<double>::infinity();
  const int list = list_of_user_[static_cast<std::size_t>(k)];
  if (list < 0) return -1;
  const auto first = static_cast<std::size_t>(list_start_[static_cast<std::size_t>(list)]);
  const auto last = static_cast<std::size_t>(list_start_[static_cast<std::size_t>(list) + 1]);
  // Increasing ids and a strict `<`: the lowest id among equal least distances.
  std::size_t best = last;
  double best_sq = best_sq_m2;
  for (std::size_t c = first; c < last; ++c) {
    const double dx = x_m_[c] - x;
    const double dy = y_m_[c] - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_sq) {
      best_sq = d2;
      best = c;
    }
  }
  if (best == last) return -1;
  best_sq_m2 = best_sq;
  return id_[best];
}

}  // namespace uav::detail
