#pragma once
/// @file spatial_grid.h
/// A uniform grid over points of the ground plane (UAVs, or users), for the queries that only need the
/// points within a radius of a place, or the nearest one: association candidates, the qos controller's
/// repulsion set, seek and overflow, the lattice's neighbours. Only the interference sum needs every
/// co-channel UAV (rates.h).
///
/// Why: at city scale (20,000 users, 300 UAVs over a few km²) a brute-force scan visits every UAV for
/// every user, while a UAV is within the communication range r of a handful. With square cells of side
/// about the horizontal range sqrt(r² − H²), a radius-r query visits the 3 × 3 cells around the place.
///
/// Exactness: a query visits every cell that can hold a point within the radius (bounds rounded outward)
/// and the caller applies its own exact distance test to each point it is given, so the grid-backed sets
/// are exactly the brute-force sets. `nearest` returns the point of least squared distance and, among
/// equal distances, the lowest id, as a strict `<` scan in increasing id order does; it stops only once
/// every unvisited cell is provably farther (with a margin against rounding) than the best found.
/// Within a cell, points keep the order in which they were given (a stable counting sort).
///
/// Units: positions and sizes in metres, ground frame (types.h).

#include "uav/state.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace uav {

/// Points bucketed into square cells, stored cell by cell as structure of arrays.
class SpatialGrid {
 public:
  /// Buckets points (`xs[a]`, `ys[a]`) [m] with ids `ids[a]` (any ints; `nearest` breaks ties by the lower
  /// id) into square cells. `cell_m` [m], > 0, is the largest side (callers pass the horizontal
  /// communication range): the side is 2·sqrt(bounding-box area / points), a few points a cell, clamped
  /// to [cell_m/16, cell_m], so that a nearest-point query at the density of a city-scale swarm visits
  /// a few dozen points rather than a range's hundreds. The side then grows while the bounding box would
  /// need more than `max_cells` cells (0: 4·points + 64), so memory stays O(points) whatever their
  /// spread. Up to `small_grid_points` points share one cell (a query is then a plain scan). Queries are
  /// exact for any side. Buffers are reused across builds.
  void build(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<int>& ids, double cell_m,
             std::int64_t max_cells = 0);

  /// Up to this many points, one cell: a scan of a few dozen beats the rings' bookkeeping.
  static constexpr std::size_t small_grid_points = 48;

  /// Number of points.
  [[nodiscard]] int size() const { return static_cast<int>(ids_.size()); }
  /// Side of a cell [m] (≥ the requested one).
  [[nodiscard]] double cell_m() const { return cell_m_; }
  /// Cells along x and y.
  [[nodiscard]] int cells_x() const { return nx_; }
  [[nodiscard]] int cells_y() const { return ny_; }

  /// Calls fn(slot) for the slot of every point that may lie within `radius_m` [m] ≥ 0 of (x, y) (a
  /// superset: whole cells), cell row by cell row. `xs()[slot]`, `ys()[slot]`, `ids()[slot]` are its
  /// position and id. The caller tests the distance itself.
  template <class Fn>
  void for_each_near(double x, double y, double radius_m, Fn&& fn) const {
    if (ids_.empty() || !std::isfinite(x) || !std::isfinite(y)) return;
    if (nx_ == 1 && ny_ == 1) {  // one cell (a few points): every point
      for (int slot = 0; slot < end_[0]; ++slot) fn(slot);
      return;
    }
    int x0, x1, y0, y1;
    if (!cell_span(x, y, radius_m, x0, x1, y0, y1)) return;
    for (int cy = y0; cy <= y1; ++cy) {
      const std::size_t row = static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_);
      for (int cx = x0; cx <= x1; ++cx) {
        const std::size_t c = row + static_cast<std::size_t>(cx);
        for (int slot = start_[c]; slot < end_[c]; ++slot) fn(slot);
      }
    }
  }

  /// The slot of the point nearest to (x, y) among those for which accept(slot) is true: least squared
  /// distance dx² + dy² (dx = xs[slot] − x), ties to the lowest id; -1 when none is accepted. `best_sq_m2`
  /// receives its squared distance (+inf if none). With `limit_sq_m2` finite, only points at squared
  /// distance ≤ limit are considered (and the search stops at that radius).
  template <class Accept>
  int nearest(double x, double y, Accept&& accept, double& best_sq_m2,
              double limit_sq_m2 = std::numeric_limits<double>::infinity()) const {
    best_sq_m2 = std::numeric_limits<double>::infinity();
    if (ids_.empty() || !std::isfinite(x) || !std::isfinite(y)) return -1;
    int best_slot = -1;
    int best_id = std::numeric_limits<int>::max();
    auto visit_cell = [&](int cx, int cy) {
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
      for (int slot = start_[c]; slot < end_[c]; ++slot) {
        const double dx = xs_[static_cast<std::size_t>(slot)] - x;
        const double dy = ys_[static_cast<std::size_t>(slot)] - y;
        const double d2 = dx * dx + dy * dy;
        if (d2 > limit_sq_m2) continue;
        const int id = ids_[static_cast<std::size_t>(slot)];
        if (d2 < best_sq_m2 || (d2 == best_sq_m2 && id < best_id)) {
          if (!accept(slot)) continue;
          best_sq_m2 = d2;
          best_slot = slot;
          best_id = id;
        }
      }
    };
    if (nx_ == 1 && ny_ == 1) {  // one cell (a few points): a plain scan
      visit_cell(0, 0);
      return best_slot;
    }
    // The cell of (x, y), possibly outside the grid, and the first ring that meets the grid.
    const double fx = std::floor((x - x0_m_) / cell_m_);
    const double fy = std::floor((y - y0_m_) / cell_m_);
    const double big = 1e9;
    const auto ux = static_cast<std::int64_t>(std::clamp(fx, -big, big));
    const auto uy = static_cast<std::int64_t>(std::clamp(fy, -big, big));
    const std::int64_t gx = ux < 0 ? -ux : (ux >= nx_ ? ux - (nx_ - 1) : 0);
    const std::int64_t gy = uy < 0 ? -uy : (uy >= ny_ ? uy - (ny_ - 1) : 0);
    const std::int64_t first = std::max(gx, gy);
    const std::int64_t last = std::max({ux, static_cast<std::int64_t>(nx_ - 1) - ux, uy, static_cast<std::int64_t>(ny_ - 1) - uy});
    // Rounding margin on the ring bound: a point of ring ρ + 1 is at least ρ·side away, less this.
    const double margin_m = 1e-9 * (cell_m_ + std::abs(x - x0_m_) + std::abs(y - y0_m_));
    for (std::int64_t ring = first; ring <= last; ++ring) {
      const std::int64_t rx0 = ux - ring, rx1 = ux + ring, ry0 = uy - ring, ry1 = uy + ring;
      const auto cx0 = static_cast<int>(std::max<std::int64_t>(rx0, 0));
      const auto cx1 = static_cast<int>(std::min<std::int64_t>(rx1, nx_ - 1));
      const auto cy0 = static_cast<int>(std::max<std::int64_t>(ry0, 0));
      const auto cy1 = static_cast<int>(std::min<std::int64_t>(ry1, ny_ - 1));
      for (int cy = cy0; cy <= cy1; ++cy) {
        if (cy == ry0 || cy == ry1) {
          for (int cx = cx0; cx <= cx1; ++cx) visit_cell(cx, cy);
        } else {
          if (rx0 >= 0) visit_cell(static_cast<int>(rx0), cy);
          if (rx1 < nx_ && rx1 != rx0) visit_cell(static_cast<int>(rx1), cy);
        }
      }
      // Every unvisited point is in ring ≥ ring + 1, at least ring·side away.
      const double reach_m = static_cast<double>(ring) * cell_m_ - margin_m;
      if (reach_m > 0.0) {
        const double reach_sq = reach_m * reach_m;
        if (best_sq_m2 < reach_sq || limit_sq_m2 < reach_sq) break;
      }
    }
    return best_slot;
  }

  /// Removes the point in `slot` from every later query (until the next build). The last remaining point
  /// of the same cell moves into `slot`: other slots of that cell may change, ids stay with their points.
  /// O(1). Why: overflow_to_next_uav drops a UAV from the candidates once it is full.
  void remove(int slot);

  [[nodiscard]] const std::vector<double>& xs() const { return xs_; }  ///< x of each slot [m].
  [[nodiscard]] const std::vector<double>& ys() const { return ys_; }  ///< y of each slot [m].
  [[nodiscard]] const std::vector<int>& ids() const { return ids_; }   ///< id of each slot.

 private:
  // The cells [x0, x1] × [y0, y1] that a disc of radius r around (x, y) can touch; false if none.
  bool cell_span(double x, double y, double r, int& x0, int& x1, int& y0, int& y1) const;

  double x0_m_ = 0.0, y0_m_ = 0.0;  // lower-left corner of cell (0, 0) [m]
  double cell_m_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;  // nx·ny + 1 slot offsets, row-major (y outer)
  std::vector<int> end_;    // nx·ny: one past each cell's last remaining slot (start_[c + 1] until remove)
  std::vector<int> slot_cell_;  // the cell of each slot
  std::vector<double> xs_, ys_;
  std::vector<int> ids_;
  std::vector<int> cell_of_;  // scratch: the cell of each input point
};

/// Builds `grid` over the alive UAVs of `state` that `keep(i)` accepts (ids: the UAV indices), with
/// `cell_m` as in SpatialGrid::build: the lattice's neighbours (flocking_terms.cpp) and the qos
/// controller's repulsion and spare-capacity sets are all built so.
template <class Keep>
void build_uav_grid(SpatialGrid& grid, const SwarmState& state, double cell_m, Keep&& keep) {
  std::vector<int> ids;
  std::vector<double> xs, ys;
  for (int i = 0; i < state.size(); ++i) {
    if (!state.alive[static_cast<std::size_t>(i)] || !keep(i)) continue;
    ids.push_back(i);
    xs.push_back(state.positions_m(0, i));
    ys.push_back(state.positions_m(1, i));
  }
  grid.build(xs, ys, ids, cell_m);
}

}  // namespace uav
