#include "uav/spatial_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace uav {
namespace {

// Points on a lattice of the cell side itself (so many sit exactly on cell edges and corners), with
// duplicates (equal distances, ties by id), plus random ones, some far outside.
struct Points {
  std::vector<double> xs, ys;
  std::vector<int> ids;
};

Points random_points(std::mt19937_64& rng, int count, double cell_m, bool on_edges) {
  std::uniform_real_distribution<double> coord(-1000.0, 1000.0);
  std::uniform_int_distribution<int> lattice(-6, 6);
  Points p;
  for (int a = 0; a < count; ++a) {
    double x = coord(rng), y = coord(rng);
    if (on_edges && a % 2 == 0) {
      x = lattice(rng) * cell_m;
      y = lattice(rng) * cell_m;
    }
    if (a % 17 == 5 && a > 0) {  // a duplicate of an earlier point: a tie broken by id
      x = p.xs[static_cast<std::size_t>(a / 2)];
      y = p.ys[static_cast<std::size_t>(a / 2)];
    }
    p.xs.push_back(x);
    p.ys.push_back(y);
    p.ids.push_back(3 * a + 1);  // ids need not be slots
  }
  return p;
}

double sq(double x, double y, const Points& p, std::size_t a) {
  const double dx = p.xs[a] - x, dy = p.ys[a] - y;
  return dx * dx + dy * dy;
}

std::vector<int> brute_within(const Points& p, double x, double y, double r) {
  std::vector<int> out;
  for (std::size_t a = 0; a < p.ids.size(); ++a)
    if (sq(x, y, p, a) <= r * r) out.push_back(p.ids[a]);
  return out;
}

// A strict-< scan in id order: the least distance, ties to the lowest id.
int brute_nearest(const Points& p, double x, double y, double limit_sq, bool (*accept)(int id), double& best) {
  best = std::numeric_limits<double>::infinity();
  int best_id = -1;
  std::vector<std::size_t> order(p.ids.size());
  for (std::size_t a = 0; a < order.size(); ++a) order[a] = a;
  std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) { return p.ids[l] < p.ids[r]; });
  for (std::size_t a : order) {
    const double d2 = sq(x, y, p, a);
    if (d2 > limit_sq || !accept(p.ids[a])) continue;
    if (d2 < best) {
      best = d2;
      best_id = p.ids[a];
    }
  }
  return best_id;
}

bool accept_all(int) { return true; }
bool accept_odd_thirds(int id) { return (id / 3) % 2 == 1; }

TEST(SpatialGrid, RangeQueriesGiveExactlyTheBruteForceSetsOnRandomConfigurations) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> coord(-1400.0, 1400.0);
  for (int trial = 0; trial < 40; ++trial) {
    const double cell_m = 50.0 + 10.0 * trial;
    const Points p = random_points(rng, 20 + 15 * trial, cell_m, trial % 2 == 0);
    SpatialGrid grid;
    grid.build(p.xs, p.ys, p.ids, cell_m);
    for (int q = 0; q < 300; ++q) {
      double x = coord(rng), y = coord(rng);
      if (q % 3 == 0) {  // on a cell edge or corner of the lattice the points sit on
        x = std::round(x / cell_m) * cell_m;
        y = std::round(y / cell_m) * cell_m;
      }
      if (q % 7 == 0) {  // exactly at a point: radius 0 and the point's own distance
        x = p.xs[static_cast<std::size_t>(q) % p.xs.size()];
        y = p.ys[static_cast<std::size_t>(q) % p.ys.size()];
      }
      const double r = q % 5 == 0 ? 0.0 : (q % 5) * 0.6 * cell_m;  // radii below, at and above the side
      std::vector<int> got;
      grid.for_each_near(x, y, r, [&](int slot) {
        const auto s = static_cast<std::size_t>(slot);
        const double dx = grid.xs()[s] - x, dy = grid.ys()[s] - y;
        if (dx * dx + dy * dy <= r * r) got.push_back(grid.ids()[s]);
      });
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, brute_within(p, x, y, r)) << "trial " << trial << " query " << q;
    }
  }
}

TEST(SpatialGrid, NearestIsTheBruteForceNearestWithTiesToTheLowestId) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> coord(-3000.0, 3000.0);  // also far outside the points
  for (int trial = 0; trial < 40; ++trial) {
    const double cell_m = 283.0;
    const Points p = random_points(rng, 1 + 10 * trial, trial % 3 == 0 ? 20.0 : cell_m, trial % 2 == 0);
    SpatialGrid grid;
    grid.build(p.xs, p.ys, p.ids, cell_m);
    for (int q = 0; q < 400; ++q) {
      double x = coord(rng), y = coord(rng);
      if (q % 4 == 0) {  // equidistant from points of the lattice: many ties
        x = std::round(x / 20.0) * 20.0 + 10.0;
        y = std::round(y / 20.0) * 20.0;
      }
      const bool limited = q % 2 == 1;
      const double limit_sq = limited ? 283.0 * 283.0 : std::numeric_limits<double>::infinity();
      for (bool (*accept)(int) : {accept_all, accept_odd_thirds}) {
        double want_d2 = 0.0, got_d2 = 0.0;
        const int want = brute_nearest(p, x, y, limit_sq, accept, want_d2);
        const int slot = grid.nearest(
            x, y, [&](int s) { return accept(grid.ids()[static_cast<std::size_t>(s)]); }, got_d2, limit_sq);
        const int got = slot < 0 ? -1 : grid.ids()[static_cast<std::size_t>(slot)];
        ASSERT_EQ(got, want) << "trial " << trial << " query " << q << " at (" << x << ", " << y << ")";
        if (want >= 0) {
          EXPECT_EQ(got_d2, want_d2);
        }
      }
    }
  }
}

TEST(SpatialGrid, CellSideStaysWithinTheRequestedBoundsAndCellsStayFew) {
  // 300 points over 1200 m × 300 m: 2·sqrt(1200 m²) ≈ 69 m, within [283/16, 283].
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(0.0, 1200.0), y(0.0, 300.0);
  Points p;
  for (int a = 0; a < 300; ++a) {
    p.xs.push_back(x(rng));
    p.ys.push_back(y(rng));
    p.ids.push_back(a);
  }
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 283.0);
  EXPECT_GE(grid.cell_m(), 283.0 / 16.0);
  EXPECT_LE(grid.cell_m(), 283.0);
  EXPECT_NEAR(grid.cell_m(), 2.0 * std::sqrt(1200.0 * 300.0 / 300.0), 2.0);
  // A few points: one cell.
  SpatialGrid few;
  few.build(std::vector<double>(p.xs.begin(), p.xs.begin() + 15), std::vector<double>(p.ys.begin(), p.ys.begin() + 15),
            std::vector<int>(p.ids.begin(), p.ids.begin() + 15), 283.0);
  EXPECT_EQ(few.cells_x() * few.cells_y(), 1);
  // Points 1e7 m apart: the side grows so that the cells stay O(points).
  SpatialGrid spread;
  std::vector<double> sx(100, 0.0), sy(100, 0.0);
  std::vector<int> sid(100);
  for (int a = 0; a < 100; ++a) sid[static_cast<std::size_t>(a)] = a;
  sx[1] = sy[1] = 1e7;
  spread.build(sx, sy, sid, 1.0);
  EXPECT_LE(static_cast<std::int64_t>(spread.cells_x()) * spread.cells_y(), 4 * 100 + 64);
  double d2 = 0.0;
  EXPECT_EQ(spread.ids()[static_cast<std::size_t>(spread.nearest(9e6, 9e6, [](int) { return true; }, d2))], 1);
}

TEST(SpatialGrid, EmptyGridAndNonFinitePlacesFindNothing) {
  SpatialGrid grid;
  grid.build({}, {}, {}, 100.0);
  double d2 = 0.0;
  EXPECT_EQ(grid.nearest(0.0, 0.0, [](int) { return true; }, d2), -1);
  int visited = 0;
  grid.for_each_near(0.0, 0.0, 1e9, [&](int) { ++visited; });
  EXPECT_EQ(visited, 0);
  grid.build({0.0}, {0.0}, {7}, 100.0);
  EXPECT_EQ(grid.nearest(std::nan(""), 0.0, [](int) { return true; }, d2), -1);
  EXPECT_EQ(grid.nearest(0.0, 5.0, [](int) { return false; }, d2), -1);  // nothing accepted
  EXPECT_EQ(grid.nearest(0.0, 5.0, [](int) { return true; }, d2), 0);
  EXPECT_EQ(d2, 25.0);
}

TEST(SpatialGrid, RemovedPointsLeaveEveryLaterQueryAndTheOthersStay) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> coord(-1200.0, 1200.0);
  Points p = random_points(rng, 400, 60.0, true);
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 283.0);
  std::vector<int> removed;
  for (int round = 0; round < 300; ++round) {
    const double x = coord(rng), y = coord(rng);
    // Nearest among the remaining points, against brute force over the points not removed.
    Points left;
    for (std::size_t a = 0; a < p.ids.size(); ++a) {
      if (std::find(removed.begin(), removed.end(), p.ids[a]) != removed.end()) continue;
      left.xs.push_back(p.xs[a]);
      left.ys.push_back(p.ys[a]);
      left.ids.push_back(p.ids[a]);
    }
    double want_d2 = 0.0, got_d2 = 0.0;
    const double limit = round % 2 ? 283.0 * 283.0 : std::numeric_limits<double>::infinity();
    const int want = brute_nearest(left, x, y, limit, accept_all, want_d2);
    const int slot = grid.nearest(x, y, [](int) { return true; }, got_d2, limit);
    ASSERT_EQ(slot < 0 ? -1 : grid.ids()[static_cast<std::size_t>(slot)], want) << "round " << round;
    std::vector<int> got;
    grid.for_each_near(x, y, 150.0, [&](int s) {
      const auto a = static_cast<std::size_t>(s);
      const double dx = grid.xs()[a] - x, dy = grid.ys()[a] - y;
      if (dx * dx + dy * dy <= 150.0 * 150.0) got.push_back(grid.ids()[a]);
    });
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, brute_within(left, x, y, 150.0)) << "round " << round;
    if (slot >= 0) {  // remove the one found, as overflow_to_next_uav drops a UAV once full
      removed.push_back(grid.ids()[static_cast<std::size_t>(slot)]);
      grid.remove(slot);
    }
  }
}

}  // namespace
}  // namespace uav
