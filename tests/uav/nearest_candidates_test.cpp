// Association's per-bin nearest-UAV candidates (uav/src/nearest_candidates.h): every user gets the UAV
// and the squared distance (bits included) that a scan of every UAV in id order with a strict `<` gives,
// on crowds built to break the bins' pruning: ties, duplicates, users on bin edges, a far crowd, a swarm
// crowded into a corner, coordinates near overflow. The association tests and the regression hashes check
// the whole stage.

#include "nearest_candidates.h"

#include "uav/spatial_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace uav {
namespace {

struct Points {
  std::vector<double> xs, ys;
  std::vector<int> ids;
  void add(int id, double x, double y) {
    ids.push_back(id);
    xs.push_back(x);
    ys.push_back(y);
  }
};

// The reference: least (px − x)² + (py − y)², ties to the lowest id.
int brute_nearest(const Points& p, double x, double y, double& best_sq) {
  best_sq = std::numeric_limits<double>::infinity();
  int best = -1;
  for (std::size_t a = 0; a < p.ids.size(); ++a) {
    const double dx = p.xs[a] - x;
    const double dy = p.ys[a] - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_sq || (d2 == best_sq && best >= 0 && p.ids[a] < best)) {
      best_sq = d2;
      best = p.ids[a];
    }
  }
  return best;
}

// Checks every member user against the reference; returns the number checked.
int expect_same_as_brute_force(const Points& p, const Eigen::Matrix2Xd& users, const std::vector<std::uint8_t>& member) {
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 300.0);
  detail::NearestCandidates candidates;
  candidates.build(users, member, grid);
  int checked = 0;
  for (int k = 0; k < users.cols(); ++k) {
    if (!member[static_cast<std::size_t>(k)]) continue;
    double want_sq = 0.0, got_sq = 0.0;
    const int want = brute_nearest(p, users(0, k), users(1, k), want_sq);
    const int got = candidates.nearest(k, users(0, k), users(1, k), got_sq);
    if (std::isfinite(users(0, k)) && std::isfinite(users(1, k)) && want >= 0) {
      EXPECT_EQ(got, want) << "user " << k << " at (" << users(0, k) << ", " << users(1, k) << ")";
      EXPECT_EQ(got_sq, want_sq) << "user " << k;
    } else {
      EXPECT_EQ(got, -1) << "user " << k;
      EXPECT_EQ(got_sq, std::numeric_limits<double>::infinity());
    }
    ++checked;
  }
  return checked;
}

TEST(NearestCandidates, EveryUserGetsTheNearestUavOfAFullScanOnARandomCrowd) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-1500.0, 1500.0), y(-400.0, 400.0);
  Points p;
  for (int i = 0; i < 300; ++i) p.add(i * 3 + 1, x(rng), y(rng));  // ids not dense
  Eigen::Matrix2Xd users(2, 20000);
  std::vector<std::uint8_t> member(20000);
  for (int k = 0; k < users.cols(); ++k) {
    users.col(k) = Eigen::Vector2d(x(rng) * 1.2, y(rng) * 1.2);  // some outside the swarm's box
    member[static_cast<std::size_t>(k)] = k % 4 != 1;
  }
  EXPECT_EQ(expect_same_as_brute_force(p, users, member), 15000);
}

TEST(NearestCandidates, TiesGoToTheLowestIdOnALatticeWithDuplicatesAndUsersOnEveryBinEdge) {
  // UAVs on a 40 m lattice, each spot held twice (the higher id first in the grid's input), and users on
  // a 10 m lattice: many users equidistant from two or four UAVs, and on the bins' edges (the bins' side
  // is a power-of-two multiple of half the grid's cell, a multiple of 10 m here only by chance, so the
  // lattice also puts users within rounding of edges).
  Points p;
  int id = 1000;
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 8; ++b) {
      p.add(id, a * 40.0, b * 40.0);
      p.add(id - 500, a * 40.0, b * 40.0);
      ++id;
    }
  std::vector<double> cols;
  Eigen::Matrix2Xd users(2, 90 * 40);
  int k = 0;
  for (int a = 0; a < 90; ++a)
    for (int b = 0; b < 40; ++b) users.col(k++) = Eigen::Vector2d(-50.0 + a * 10.0, -50.0 + b * 10.0);
  std::vector<std::uint8_t> member(static_cast<std::size_t>(users.cols()), 1);
  expect_same_as_brute_force(p, users, member);
  // Users exactly on the bins' edges: the bins start at the lowest user and step by the side the build
  // chose, which is half the grid's cell (doubled while too many): place users at those multiples.
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 300.0);
  const double side = 0.5 * grid.cell_m();
  Eigen::Matrix2Xd edge_users(2, 400);
  for (int e = 0; e < 400; ++e) edge_users.col(e) = Eigen::Vector2d(-13.0 + (e % 40) * side, -7.0 + (e / 40) * side);
  expect_same_as_brute_force(p, edge_users, std::vector<std::uint8_t>(400, 1));
}

TEST(NearestCandidates, AFarCrowdACornerSwarmAndAFewUavsGetTheFullScansAnswer) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // The swarm crowded into a 50 m corner; the crowd 20 km away and spread over 5 km.
  Points corner;
  for (int i = 0; i < 200; ++i) corner.add(i, 50.0 * unit(rng), 50.0 * unit(rng));
  Eigen::Matrix2Xd far(2, 3000);
  for (int k = 0; k < far.cols(); ++k) far.col(k) = Eigen::Vector2d(20000.0 + 5000.0 * unit(rng), -2500.0 + 5000.0 * unit(rng));
  std::vector<std::uint8_t> all(3000, 1);
  expect_same_as_brute_force(corner, far, all);
  // The crowd around the corner swarm, and half of it inside the swarm's square.
  Eigen::Matrix2Xd around(2, 3000);
  for (int k = 0; k < around.cols(); ++k)
    around.col(k) = k % 2 ? Eigen::Vector2d(60.0 * unit(rng), 60.0 * unit(rng)) : Eigen::Vector2d(-400.0 + 800.0 * unit(rng), -400.0 + 800.0 * unit(rng));
  expect_same_as_brute_force(corner, around, all);
  // A few UAVs (one grid cell) over a wide crowd.
  Points few;
  for (int i = 0; i < 7; ++i) few.add(7 - i, 300.0 * i, 100.0 * (i % 2));
  expect_same_as_brute_force(few, far, all);
  expect_same_as_brute_force(few, around, all);
}

TEST(NearestCandidates, AUavAtTheEdgeOfThePruningIsKeptForTheCornerUserItIsNearestTo) {
  // The pruning's worst case: one bin [0, s]², UAV A at its centre (the least greatest distance to it,
  // U = s/√2), and UAVs just inside U of the square that are nearer than A to a corner's user. 60 far UAVs on a 20 km circle fix the grid's cell, hence s (half of it).
  Points p;
  for (int i = 0; i < 60; ++i) p.add(100 + i, 20000.0 * std::cos(0.1 * i), 20000.0 * std::sin(0.1 * i));
  p.add(50, 0.0, 0.0);  // placeholders for A and B; the far UAVs alone set the grid's bounding box
  p.add(10, 0.0, 0.0);
  p.add(5, 0.0, 0.0);
  SpatialGrid sizing;
  sizing.build(p.xs, p.ys, p.ids, 300.0);
  const double s = 0.5 * sizing.cell_m();
  const double u = s / std::sqrt(2.0);
  const std::size_t a = p.ids.size() - 3, b = a + 1, c = a + 2;
  p.xs[a] = 0.5 * s, p.ys[a] = 0.5 * s;        // A, id 50
  p.xs[b] = s + 0.99 * u, p.ys[b] = s;        // B, id 10: 0.99·U from the square, nearest to (s, s)
  p.xs[c] = -0.995 * u / std::sqrt(2.0), p.ys[c] = p.xs[c];  // C, id 5: 0.995·U off, nearest to (0, 0)
  Eigen::Matrix2Xd users(2, 3);
  users << 0.0, s * (1.0 - 1e-9), 0.5 * s, 0.0, s * (1.0 - 1e-9), 0.5 * s;
  std::vector<std::uint8_t> member(3, 1);
  expect_same_as_brute_force(p, users, member);
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 300.0);
  ASSERT_EQ(grid.cell_m(), sizing.cell_m());
  detail::NearestCandidates candidates;
  candidates.build(users, member, grid);
  ASSERT_EQ(candidates.lists(), 1u);  // the three users share one bin
  double sq = 0.0;
  EXPECT_EQ(candidates.nearest(0, users(0, 0), users(1, 0), sq), 5);
  EXPECT_EQ(candidates.nearest(1, users(0, 1), users(1, 1), sq), 10);
  EXPECT_EQ(candidates.nearest(2, users(0, 2), users(1, 2), sq), 50);
}

TEST(NearestCandidates, NonFiniteUsersGetNoneAndCoordinatesNearOverflowGetTheFullScansAnswer) {
  Points p;
  for (int i = 0; i < 100; ++i) p.add(i, 30.0 * i, 17.0 * (i % 5));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix2Xd users(2, 6);
  users << 10.0, nan, inf, 1e300, -1e300, 1e154,  //
      5.0, 3.0, 0.0, 1e300, 2.0, -1e154;
  std::vector<std::uint8_t> member(6, 1);
  expect_same_as_brute_force(p, users, member);
  // A user at 1e300 squares to +inf against every UAV: no finite distance, none.
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 300.0);
  detail::NearestCandidates candidates;
  candidates.build(users, member, grid);
  double sq = 0.0;
  EXPECT_EQ(candidates.nearest(1, nan, 3.0, sq), -1);
  EXPECT_EQ(candidates.nearest(3, 1e300, 1e300, sq), -1);
  EXPECT_EQ(sq, inf);
}

TEST(NearestCandidates, NonMembersAndAnEmptySwarmGetNone) {
  Points p;
  p.add(4, 0.0, 0.0);
  Eigen::Matrix2Xd users(2, 3);
  users << 1.0, 2.0, 3.0, 0.0, 0.0, 0.0;
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 300.0);
  detail::NearestCandidates candidates;
  candidates.build(users, {1, 0, 1}, grid);
  double sq = 0.0;
  EXPECT_EQ(candidates.nearest(0, 1.0, 0.0, sq), 4);
  EXPECT_EQ(sq, 1.0);
  EXPECT_EQ(candidates.nearest(1, 2.0, 0.0, sq), -1);
  SpatialGrid empty;
  empty.build({}, {}, {}, 300.0);
  candidates.build(users, {1, 1, 1}, empty);
  EXPECT_EQ(candidates.nearest(0, 1.0, 0.0, sq), -1);
  EXPECT_EQ(candidates.lists(), 0u);
}

TEST(NearestCandidates, ListsStayShortAtASwarmsOwnDensity) {
  // 300 UAVs on a 35 m grid over 1.2 km x 300 m, 20,000 users along the street under it: a user scans
  // a dozen UAVs or so, not the hundreds within range.
  Points p;
  for (int i = 0; i < 300; ++i) p.add(i, -100.0 + 1200.0 * (i % 30) / 29.0, -150.0 + 300.0 * (i / 30) / 9.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(0.0, 1000.0), y(-5.0, 5.0);
  Eigen::Matrix2Xd users(2, 20000);
  for (int k = 0; k < users.cols(); ++k) users.col(k) = Eigen::Vector2d(x(rng), y(rng));
  std::vector<std::uint8_t> member(20000, 1);
  expect_same_as_brute_force(p, users, member);
  SpatialGrid grid;
  grid.build(p.xs, p.ys, p.ids, 283.0);
  detail::NearestCandidates candidates;
  candidates.build(users, member, grid);
  EXPECT_LE(candidates.longest(), 30u);
  EXPECT_GT(candidates.lists(), 10u);
}

}  // namespace
}  // namespace uav
