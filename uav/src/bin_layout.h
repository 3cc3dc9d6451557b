#pragma once
// Squares over the bounding box of a set of points, for the lists built once per square instead of once
// per point: association's nearest candidates (nearest_candidates.h), overflow's UAVs with room
// (association.cpp) and the qos repulsion's candidates (controllers/repulsion_candidates.h). One layout
// for the three, so that they bin alike: squares of a side doubled until at most 4·points + 64 squares
// cover the box (memory stays linear in the points however spread they are), with the origin at the box's
// lower corner and a point's square found by floor, clamped into the grid.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace uav::detail {

class BinLayout {
 public:
  /// Squares of side at least `side_m` [m] (> 0) over the box [x0_m, x1_m] × [y0_m, y1_m] [m] of `points`
  /// points. A box with a non-finite extent (points spread to the edge of the doubles) gets one square
  /// of infinite side.
  BinLayout(double x0_m, double y0_m, double x1_m, double y1_m, int points, double side_m)
      : x0_m_(x0_m), y0_m_(y0_m), side_m_(side_m) {
    const double extent_x = x1_m - x0_m, extent_y = y1_m - y0_m;
    if (!std::isfinite(extent_x) || !std::isfinite(extent_y)) {
      side_m_ = std::numeric_limits<double>::infinity();
      return;
    }
    const double max_bins = 4.0 * static_cast<double>(points) + 64.0;
    while (along(extent_x, side_m_) * along(extent_y, side_m_) > max_bins) side_m_ *= 2.0;
    nx_ = static_cast<int>(along(extent_x, side_m_));
    ny_ = static_cast<int>(along(extent_y, side_m_));
  }

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] std::size_t bins() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }
  [[nodiscard]] double side_m() const { return side_m_; }

  /// The column of x and the row of y [m], clamped into the grid (NaN only with one square: 0).
  [[nodiscard]] int column(double x_m) const { return index(x_m, x0_m_, nx_); }
  [[nodiscard]] int row(double y_m) const { return index(y_m, y0_m_, ny_); }
  /// The square at (column, row), row-major.
  [[nodiscard]] std::size_t bin(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(column);
  }
  /// The lower edges of a column's and a row's squares [m].
  [[nodiscard]] double lo_x_m(int column) const { return x0_m_ + column * side_m_; }
  [[nodiscard]] double lo_y_m(int row) const { return y0_m_ + row * side_m_; }

 private:
  static double along(double extent, double side) { return std::floor(extent / side) + 1.0; }
  [[nodiscard]] int index(double v, double origin, int count) const {
    const double f = std::floor((v - origin) / side_m_);
    return f >= 1.0 ? static_cast<int>(std::min(f, count - 1.0)) : 0;
  }

  double x0_m_, y0_m_, side_m_;
  int nx_ = 1, ny_ = 1;
};

}  // namespace uav::detail
