#include "uav/spatial_grid.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace uav {

void SpatialGrid::build(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<int>& ids,
                        double cell_m, std::int64_t max_cells) {
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) throw std::invalid_argument("SpatialGrid: cell_m must be > 0");
  if (xs.size() != ys.size() || xs.size() != ids.size())
    throw std::invalid_argument("SpatialGrid: xs, ys and ids differ in length");
  const std::size_t n = xs.size();
  xs_.resize(n);
  ys_.resize(n);
  ids_.resize(n);
  if (n == 0) {
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    end_.clear();
    slot_cell_.clear();
    return;
  }
  // The bounding box of the finite points; a non-finite one (which no exact distance test accepts)
  // goes to cell 0.
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (std::size_t a = 0; a < n; ++a) {
    if (!std::isfinite(xs[a]) || !std::isfinite(ys[a])) continue;
    lo_x = std::min(lo_x, xs[a]);
    hi_x = std::max(hi_x, xs[a]);
    lo_y = std::min(lo_y, ys[a]);
    hi_y = std::max(hi_y, ys[a]);
  }
  if (!(lo_x <= hi_x)) lo_x = hi_x = lo_y = hi_y = 0.0;
  if (max_cells <= 0) max_cells = 4 * static_cast<std::int64_t>(n) + 64;
  // A few points a cell at the swarm's own density, at most the requested side.
  const double area_m2 = (hi_x - lo_x) * (hi_y - lo_y);
  double side = std::clamp(2.0 * std::sqrt(area_m2 / static_cast<double>(n)), cell_m / 16.0, cell_m);
  if (!std::isfinite(side)) side = cell_m;
  // A few points (the paper's 15 UAVs): one cell holding them all, so that a query is the plain scan it
  // would be without a grid, without the rings' overhead.
  if (n <= small_grid_points) side = std::max({side, hi_x - lo_x, hi_y - lo_y}) * 1.5 + 1.0;
  // Grow the side until the bounding box fits in max_cells cells (and in an int per axis).
  auto cells_along = [&](double extent) { return static_cast<std::int64_t>(std::floor(extent / side)) + 1; };
  while (cells_along(hi_x - lo_x) * cells_along(hi_y - lo_y) > max_cells || cells_along(hi_x - lo_x) > (1 << 20) ||
         cells_along(hi_y - lo_y) > (1 << 20))
    side *= 2.0;
  cell_m_ = side;
  x0_m_ = lo_x;
  y0_m_ = lo_y;
  nx_ = static_cast<int>(cells_along(hi_x - lo_x));
  ny_ = static_cast<int>(cells_along(hi_y - lo_y));
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  start_.assign(cells + 1, 0);
  cell_of_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    int c = 0;
    if (std::isfinite(xs[a]) && std::isfinite(ys[a])) {
      const double fx = std::clamp(std::floor((xs[a] - x0_m_) / cell_m_), 0.0, nx_ - 1.0);
      const double fy = std::clamp(std::floor((ys[a] - y0_m_) / cell_m_), 0.0, ny_ - 1.0);
      c = static_cast<int>(fy) * nx_ + static_cast<int>(fx);
    }
    cell_of_[a] = c;
    ++start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  // Stable counting sort: within a cell, points keep their input order. start_ is shifted by one
  // while filling, then restored.
  for (std::size_t a = 0; a < n; ++a) {
    const auto slot = static_cast<std::size_t>(start_[static_cast<std::size_t>(cell_of_[a])]++);
    xs_[slot] = xs[a];
    ys_[slot] = ys[a];
    ids_[slot] = ids[a];
  }
  for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
  end_.assign(start_.begin() + 1, start_.end());
  slot_cell_.resize(n);
  for (std::size_t c = 0; c < cells; ++c)
    for (int slot = start_[c]; slot < start_[c + 1]; ++slot) slot_cell_[static_cast<std::size_t>(slot)] = static_cast<int>(c);
}

void SpatialGrid::remove(int slot) {
  const auto s = static_cast<std::size_t>(slot);
  const auto c = static_cast<std::size_t>(slot_cell_.at(s));
  const auto last = static_cast<std::size_t>(--end_[c]);
  xs_[s] = xs_[last];
  ys_[s] = ys_[last];
  ids_[s] = ids_[last];
}

bool SpatialGrid::cell_span(double x, double y, double r, int& x0, int& x1, int& y0, int& y1) const {
  // Rounded outward by a small margin: a point exactly on a cell edge is in the lower or upper cell
  // depending on rounding in build(); either way its cell is in the span.
  const double margin = 1e-9 * (cell_m_ + std::abs(x - x0_m_) + std::abs(y - y0_m_) + r);
  const double lx = std::floor((x - r - margin - x0_m_) / cell_m_);
  const double hx = std::floor((x + r + margin - x0_m_) / cell_m_);
  const double ly = std::floor((y - r - margin - y0_m_) / cell_m_);
  const double hy = std::floor((y + r + margin - y0_m_) / cell_m_);
  if (!(hx >= 0.0) || !(hy >= 0.0) || !(lx <= nx_ - 1.0) || !(ly <= ny_ - 1.0)) return false;
  x0 = static_cast<int>(std::max(lx, 0.0));
  x1 = static_cast<int>(std::min(hx, nx_ - 1.0));
  y0 = static_cast<int>(std::max(ly, 0.0));
  y1 = static_cast<int>(std::min(hy, ny_ - 1.0));
  return true;
}

}  // namespace uav
