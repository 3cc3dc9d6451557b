// The centralised kmeans reference (placement.h): clusters within capacity, minimum-travel assignment,
// private channels for premium-heavy clusters, and the swarm flying the plan.

#include "uav/placement.h"
#include "uav/swarm.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <tuple>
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

// The documented algorithm written plainly (placement.h): the farthest-point start by scans, then Lloyd
// iterations whose assignment sorts every (d², user, centre) pair and takes them in that order while the
// user is unassigned and the centre has room; centres to their users' means; stop when an assignment
// repeats.
Clustering reference_capacity_kmeans(const Users& users, int k, int capacity, int max_iterations) {
  const Eigen::Matrix2Xd& p = users.positions_m;
  const int n = static_cast<int>(p.cols());
  k = std::min(k, n);
  auto d2 = [&](int u, const Eigen::Matrix2Xd& c, int j) {
    const double dx = p(0, u) - c(0, j), dy = p(1, u) - c(1, j);
    return dx * dx + dy * dy;
  };
  Clustering out;
  out.centres_m.resize(2, k);
  const Eigen::Vector2d centroid = p.rowwise().mean();
  int first = 0;
  for (int u = 1; u < n; ++u)
    if ((p.col(u) - centroid).squaredNorm() < (p.col(first) - centroid).squaredNorm()) first = u;
  out.centres_m.col(0) = p.col(first);
  for (int c = 1; c < k; ++c) {
    int farthest = 0;
    double farthest_d2 = -1.0;
    for (int u = 0; u < n; ++u) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = 0; j < c; ++j) nearest = std::min(nearest, d2(u, out.centres_m, j));
      if (nearest > farthest_d2) {
        farthest_d2 = nearest;
        farthest = u;
      }
    }
    out.centres_m.col(c) = p.col(farthest);
  }
  std::vector<int> previous;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    std::vector<std::tuple<double, int, int>> pairs;
    for (int u = 0; u < n; ++u)
      for (int j = 0; j < k; ++j) pairs.emplace_back(d2(u, out.centres_m, j), u, j);
    std::sort(pairs.begin(), pairs.end());
    out.cluster_of_user.assign(static_cast<std::size_t>(n), -1);
    out.sizes.assign(static_cast<std::size_t>(k), 0);
    for (const auto& [distance_sq, u, j] : pairs) {
      auto& size = out.sizes[static_cast<std::size_t>(j)];
      if (out.cluster_of_user[static_cast<std::size_t>(u)] >= 0 || size >= capacity) continue;
      out.cluster_of_user[static_cast<std::size_t>(u)] = j;
      ++size;
    }
    Eigen::Matrix2Xd sums = Eigen::Matrix2Xd::Zero(2, k);
    for (int u = 0; u < n; ++u)
      if (const int c = out.cluster_of_user[static_cast<std::size_t>(u)]; c >= 0) sums.col(c) += p.col(u);
    for (int c = 0; c < k; ++c)
      if (out.sizes[static_cast<std::size_t>(c)] > 0) out.centres_m.col(c) = sums.col(c) / out.sizes[static_cast<std::size_t>(c)];
    if (out.cluster_of_user == previous) break;
    previous = out.cluster_of_user;
  }
  return out;
}

// The heap-and-grid assignment with its sorted first keys (placement.cpp) gives the sorted-pairs
// algorithm's clusters bit for bit, for every thread count: on a street crowd with capacity binding (users
// left out, keys recomputed as centres fill), on users standing on a 5 m lattice and on shared spots (d²
// ties broken by user, then centre), and on groups far apart; more than 2,048 users, so the first keys
// are computed over several chunks.
TEST(CapacityKmeans, EqualsTheSortedPairsAlgorithmBitForBitForEveryThreadCount) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> along(0.0, 1500.0), across(-15.0, 15.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> lattice(0, 60);
  Users users;
  const int n = 3000;
  users.positions_m.resize(2, n);
  for (int u = 0; u < n; ++u) {
    Eigen::Vector2d at(along(rng), across(rng));
    const double kind = unit(rng);
    if (kind < 0.25) at = Eigen::Vector2d(5.0 * lattice(rng), 5.0 * (lattice(rng) % 6));  // the lattice
    else if (kind < 0.35) at = Eigen::Vector2d(200.0 * (u % 4), 3.0);                     // four shared spots
    else if (kind < 0.45) at += Eigen::Vector2d(8000.0, 3000.0);                           // a far group
    users.positions_m.col(u) = at;
    users.classes.push_back(R);
    users.target_rate_mbps.push_back(10.0);
  }
  struct Case {
    int k, capacity;
  };
  for (const Case c : {Case{40, 60}, Case{40, 200}, Case{15, 150}}) {
    const Clustering expected = reference_capacity_kmeans(users, c.k, c.capacity, 12);
    if (c.k * c.capacity < n) {
      ASSERT_EQ(std::count(expected.cluster_of_user.begin(), expected.cluster_of_user.end(), -1), n - c.k * c.capacity);
    }
    for (const int threads : {1, 2, 3}) {
      SCOPED_TRACE("k " + std::to_string(c.k) + ", capacity " + std::to_string(c.capacity) + ", threads " +
                   std::to_string(threads));
      const Clustering got = capacity_kmeans(users, c.k, c.capacity, 12, threads);
      EXPECT_EQ(got.cluster_of_user, expected.cluster_of_user);
      EXPECT_EQ(got.sizes, expected.sizes);
      ASSERT_EQ(got.centres_m.cols(), expected.centres_m.cols());
      for (Eigen::Index j = 0; j < got.centres_m.cols(); ++j) {
        EXPECT_EQ(got.centres_m(0, j), expected.centres_m(0, j)) << "centre " << j;
        EXPECT_EQ(got.centres_m(1, j), expected.centres_m(1, j)) << "centre " << j;
      }
    }
  }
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
