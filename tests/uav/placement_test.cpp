// The centralised kmeans reference (placement.h): clusters within capacity, minimum-travel assignment,
// private channels for premium-heavy clusters, and the swarm flying the plan.

#include "uav/placement.h"
#include "uav/swarm.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace uav {
namespace {

using namespace testing;

// `count` users on a ring of radius 10 m around (x, y), of one class.
void add_group(Users& users, double x, double y, int count, UserClass user_class) {
  const auto n0 = users.positions_m.cols();
  users.positions_m.conservativeResize(2, n0 + count);
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * M_PI * k / count;
    users.positions_m.col(n0 + k) = Eigen::Vector2d(x + 10.0 * std::cos(angle), y + 10.0 * std::sin(angle));
    users.classes.push_back(user_class);
    users.target_rate_mbps.push_back(user_class == P ? 60.0 : 10.0);
  }
}

Eigen::Vector2d centroid_of(const Users& users, int first, int count) {
  return users.positions_m.middleCols(first, count).rowwise().mean();
}

TEST(CapacityKmeans, TwoWellSeparatedGroupsWithinCapacityAreTheTwoClusters) {
  Users users;
  add_group(users, 0.0, 0.0, 30, R);
  add_group(users, 1000.0, 200.0, 40, P);
  const Clustering c = capacity_kmeans(users, 2, 80);
  ASSERT_EQ(c.centres_m.cols(), 2);
  // Every user of a group in one cluster, the centre at the group's centroid.
  for (int group = 0; group < 2; ++group) {
    const int first = group == 0 ? 0 : 30, count = group == 0 ? 30 : 40;
    const int cluster = c.cluster_of_user[static_cast<std::size_t>(first)];
    for (int u = first; u < first + count; ++u) EXPECT_EQ(c.cluster_of_user[static_cast<std::size_t>(u)], cluster);
    EXPECT_LT((c.centres_m.col(cluster) - centroid_of(users, first, count)).norm(), 1e-9);
    EXPECT_EQ(c.sizes[static_cast<std::size_t>(cluster)], count);
    EXPECT_EQ(c.premium_users[static_cast<std::size_t>(cluster)], group == 0 ? 0 : 40);
  }
}

TEST(CapacityKmeans, NoClusterHoldsMoreThanTheCapacityAndTheRestStayOut) {
  Users users;
  add_group(users, 0.0, 0.0, 100, R);
  const Clustering four = capacity_kmeans(users, 4, 30);
  EXPECT_LE(*std::max_element(four.sizes.begin(), four.sizes.end()), 30);
  EXPECT_EQ(std::accumulate(four.sizes.begin(), four.sizes.end(), 0), 100);
  const Clustering three = capacity_kmeans(users, 3, 30);
  EXPECT_EQ(std::accumulate(three.sizes.begin(), three.sizes.end(), 0), 90);  // 3 x 30: 10 left out
  EXPECT_EQ(std::count(three.cluster_of_user.begin(), three.cluster_of_user.end(), -1), 10);
  // More clusters asked for than users: one per user.
  Users two;
  add_group(two, 0.0, 0.0, 2, P);
  EXPECT_EQ(capacity_kmeans(two, 5, 10).centres_m.cols(), 2);
}

TEST(MinCostAssignment, FindsTheOptimumOfSquareAndRectangularProblems) {
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3, 2, 0, 5, 3, 2, 2;
  EXPECT_EQ(min_cost_assignment(cost), (std::vector<int>{1, 0, 2}));  // 1 + 2 + 2 = 5, the optimum
  // Against every permutation of random 6 x 6 problems.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 100.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd c(6, 6);
    for (Eigen::Index i = 0; i < 36; ++i) c(i / 6, i % 6) = uniform(rng);
    const std::vector<int> a = min_cost_assignment(c);
    double total = 0.0;
    for (int r = 0; r < 6; ++r) total += c(r, a[static_cast<std::size_t>(r)]);
    std::vector<int> perm{0, 1, 2, 3, 4, 5};
    double best = 1e300;
    do {
      double t = 0.0;
      for (int r = 0; r < 6; ++r) t += c(r, perm[static_cast<std::size_t>(r)]);
      best = std::min(best, t);
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(total, best, 1e-9);
  }
  // More rows than columns: the cheapest rows get the columns, the others -1.
  Eigen::MatrixXd tall(3, 2);
  tall << 5, 5, 1, 9, 9, 1;
  EXPECT_EQ(min_cost_assignment(tall), (std::vector<int>{-1, 0, 1}));
  Eigen::MatrixXd wide(2, 3);
  wide << 5, 1, 9, 1, 5, 9;
  EXPECT_EQ(min_cost_assignment(wide), (std::vector<int>{1, 0}));
}

TEST(PlanKmeans, EachUavGoesToTheNearerGroupAndPremiumHeavyClustersGetPrivateChannelsWhileTheyLast) {
  Users users;
  add_group(users, 0.0, 0.0, 30, R);       // regular: channel 0
  add_group(users, 1000.0, 0.0, 20, P);    // premium-heavy, 20 premium
  add_group(users, 1000.0, 800.0, 35, P);  // premium-heavy, 35 premium: served first
  const SwarmState state = make_state({{900.0, 700.0}, {100.0, 50.0}, {950.0, -50.0}});
  SwarmParams params;
  const Placement two_channels = plan_kmeans(users, state, params.fleet, 2);
  // Minimum total travel: each UAV is the one nearest its group here.
  EXPECT_LT((two_channels.targets_m.col(0) - centroid_of(users, 50, 35)).norm(), 1e-9);
  EXPECT_LT((two_channels.targets_m.col(1) - centroid_of(users, 0, 30)).norm(), 1e-9);
  EXPECT_LT((two_channels.targets_m.col(2) - centroid_of(users, 30, 20)).norm(), 1e-9);
  // K = 2: one private channel, for the cluster with the most premium users.
  EXPECT_EQ(two_channels.channels, (std::vector<int>{1, 0, 0}));
  const Placement three_channels = plan_kmeans(users, state, params.fleet, 3);
  EXPECT_EQ(three_channels.channels, (std::vector<int>{1, 0, 2}));
}

TEST(KmeansMode, TheSwarmFliesToTheCentroidsWithinItsLimitsAndReplansWhenAUavFails) {
  Users users;
  add_group(users, 0.0, 0.0, 30, R);
  add_group(users, 600.0, 0.0, 40, P);
  SwarmParams params;
  params.control.mode = "kmeans";
  params.kmeans.replan_interval_s = 5.0;
  Swarm swarm(params, make_state({{550.0, 300.0}, {50.0, -300.0}}));
  const double dt = 0.1;
  double fastest_mps = 0.0;
  int step = 0;
  for (; step * dt < 120.0; ++step) {
    swarm.evaluate(users, step * dt);
    swarm.advance(dt);
    fastest_mps = std::max(fastest_mps, swarm.state().velocities_mps.colwise().norm().maxCoeff());
  }
  EXPECT_LT((swarm.state().positions_m.col(0) - centroid_of(users, 30, 40)).norm(), 0.5);
  EXPECT_LT((swarm.state().positions_m.col(1) - centroid_of(users, 0, 30)).norm(), 0.5);
  EXPECT_LE(fastest_mps, params.dynamics.max_speed_mps + 1e-9);
  EXPECT_EQ(swarm.state().channels, (std::vector<int>{1, 0}));  // the premium group's UAV went private
  // UAV 0 fails: the next evaluation re-plans with the one left, which now takes both groups (70 ≤ 80).
  swarm.fail({0});
  swarm.evaluate(users, step * dt);
  const auto* kmeans = dynamic_cast<const KmeansController*>(&swarm.controller());
  ASSERT_NE(kmeans, nullptr);
  ASSERT_NE(kmeans->placement(), nullptr);
  EXPECT_EQ(kmeans->placement()->cluster_of_uav[0], -1);
  EXPECT_LT((kmeans->placement()->targets_m.col(1) - users.positions_m.rowwise().mean()).norm(), 1e-9);
}

}  // namespace
}  // namespace uav
