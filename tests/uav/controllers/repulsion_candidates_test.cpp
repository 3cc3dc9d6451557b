// The qos controller's per-bin repulsion candidates (uav/src/controllers/repulsion_candidates.h): each
// pushing user's list holds every alive UAV within range of it, and the kernel gives the per-pair term's
// bits. Together they make the binned repulsion the per-user query's (the regression hashes check the
// whole controller).

#include "controllers/repulsion_candidates.h"

#include "uav/spatial_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace uav {
namespace {

TEST(RepulsionCandidates, EveryPushingUsersListHoldsEveryAliveUavWithinRangeAndNoFailedOne) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-600.0, 600.0), y(-200.0, 200.0);
  const int m = 120, n = 3000;
  const double range_m = 150.0;
  Eigen::Matrix2Xd uavs(2, m);
  for (int i = 0; i < m; ++i) uavs.col(i) = Eigen::Vector2d(x(rng), y(rng));
  SwarmState state = SwarmState::at_rest(uavs);
  for (int i = 0; i < m; i += 7) state.alive[static_cast<std::size_t>(i)] = 0;
  // User 1 at the pushing users' lower-left corner, where the bins start, and every tenth user on a
  // bin's lower-left corner (bins are range / 8 wide here); UAVs 1, 2, 4 and 5 exactly at range outside
  // such users' bins, to the left or below: the lists' margin must keep them.
  Eigen::Matrix2Xd users(2, n);
  std::vector<std::uint8_t> pushes(static_cast<std::size_t>(n));
  const double side_m = range_m / 8.0;
  for (int k = 0; k < n; ++k) {
    users.col(k) = k % 10 == 0 ? Eigen::Vector2d(-700.0 + (k / 10) * side_m, -300.0 + (k / 10 % 5) * side_m)
                               : Eigen::Vector2d(x(rng), y(rng));
    pushes[static_cast<std::size_t>(k)] = k % 3 != 0;
  }
  users.col(1) = Eigen::Vector2d(-700.0, -300.0);
  for (int j : {1, 2, 4, 5})
    state.positions_m.col(j) = users.col(10 * j) - (j % 2 ? Eigen::Vector2d(range_m, 0.0) : Eigen::Vector2d(0.0, range_m));
  SpatialGrid grid;
  build_uav_grid(grid, state, range_m, [](int) { return true; });
  detail::RepulsionCandidates candidates;
  candidates.build(users, pushes, grid, state, range_m);
  const double range_sq = range_m * range_m;
  int checked = 0;
  for (int k = 0; k < n; ++k) {
    if (!pushes[static_cast<std::size_t>(k)]) continue;
    const detail::CandidateList& list = candidates.for_user(k);
    const std::set<int> listed(list.id.begin(), list.id.end());
    EXPECT_EQ(listed.size(), list.id.size()) << "user " << k << ": a UAV listed twice";
    for (int i = 0; i < m; ++i) {
      const bool alive = state.alive[static_cast<std::size_t>(i)] != 0;
      if (!alive) {
        EXPECT_EQ(listed.count(i), 0U) << "user " << k << ": failed UAV " << i << " listed";
        continue;
      }
      if ((users.col(k) - state.positions_m.col(i)).squaredNorm() <= range_sq) {
        EXPECT_EQ(listed.count(i), 1U) << "user " << k << ": UAV " << i << " in range but not listed";
        ++checked;
      }
    }
    EXPECT_LE(list.id.size(), candidates.longest());
  }
  EXPECT_GT(checked, 10000);  // the crowd is dense enough that most lists are long
}

TEST(RepulsionCandidates, TheKernelGivesTheBitsOfThePerPairTerm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-500.0, 500.0);
  const std::size_t count = 257;  // not a multiple of any vector width
  std::vector<double> xs(count), ys(count), qx(count), qy(count), z2(count);
  for (std::size_t c = 0; c < count; ++c) {
    xs[c] = coordinate(rng);
    ys[c] = coordinate(rng);
  }
  const Eigen::Vector2d user(12.5, -40.25);
  const double eps = 1e-4;
  detail::repulsion_kernel(xs.data(), ys.data(), count, user.x(), user.y(), eps, qx.data(), qy.data(), z2.data());
  for (std::size_t c = 0; c < count; ++c) {
    // The expression the per-user query evaluated (qos.cpp before the bins).
    const Eigen::Vector2d z = user - Eigen::Vector2d(xs[c], ys[c]);
    const double sq = z.squaredNorm();
    const Eigen::Vector2d q = z / std::sqrt(1.0 + eps * sq);
    EXPECT_EQ(z2[c], sq) << c;
    EXPECT_EQ(qx[c], q.x()) << c;
    EXPECT_EQ(qy[c], q.y()) << c;
  }
}

}  // namespace
}  // namespace uav
