#include "uav/metrics.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <cmath>

namespace uav {
namespace {

using namespace testing;

TEST(QosMetrics, AnEmptyCrowdHasZeroMetricsNotNaN) {
  const QosMetrics q = summarize_qos(Users{}, Association{}, UserQos{});
  EXPECT_EQ(q.premium.users, 0);
  EXPECT_EQ(q.premium.served_frac, 0.0);
  EXPECT_EQ(q.regular.fulfilment, 0.0);
  EXPECT_FALSE(std::isnan(q.regular.mean_rate_mbps));
}

TEST(QosMetrics, FulfilmentIsTheMeanOfRateOverTargetCappedAtOne) {
  const Users users = make_users({{0, 0, P, 100}, {0, 0, P, 100}, {0, 0, R, 10}});
  Association a;
  a.serving_uav = {0, -1, 0};
  UserQos q;
  q.rate_mbps = {150.0, 0.0, 5.0};
  q.satisfied = {1, 0, 0};
  const QosMetrics m = summarize_qos(users, a, q);
  EXPECT_EQ(m.premium.users, 2);
  EXPECT_DOUBLE_EQ(m.premium.served_frac, 0.5);
  EXPECT_DOUBLE_EQ(m.premium.satisfied_frac, 0.5);
  EXPECT_DOUBLE_EQ(m.premium.fulfilment, 0.5);  // (min(1.5, 1) + 0) / 2
  EXPECT_DOUBLE_EQ(m.premium.mean_rate_mbps, 75.0);
  EXPECT_DOUBLE_EQ(m.regular.fulfilment, 0.5);
}

TEST(Topology, BackhaulIsConnectedThroughAChainAndBrokenByAGap) {
  SwarmState chain = make_state({{0, 0}, {250, 0}, {500, 0}});
  EXPECT_TRUE(backhaul_connected(chain, 300.0));
  chain.alive[1] = 0;  // the relay fails
  EXPECT_FALSE(backhaul_connected(chain, 300.0));
  chain.alive = {0, 0, 1};
  EXPECT_TRUE(backhaul_connected(chain, 300.0));
  chain.alive = {0, 0, 0};
  EXPECT_FALSE(backhaul_connected(chain, 300.0));
}

TEST(Topology, MinimumSeparationCountsAliveUavsOnly) {
  SwarmState state = make_state({{0, 0}, {30, 40}, {200, 0}});
  EXPECT_DOUBLE_EQ(min_alive_separation_m(state), 50.0);
  state.alive[1] = 0;
  EXPECT_DOUBLE_EQ(min_alive_separation_m(state), 200.0);
  state.alive[2] = 0;
  EXPECT_TRUE(std::isinf(min_alive_separation_m(state)));
}

TEST(Metrics, BackhaulSpanIsFeasibleExactlyWhileTheLargestUserGapIsAtMostTwoCoverageRadiiPlusAliveMinusOneLinks) {
  const FleetParams fleet;  // r = 300 m, H = 100 m: R_h = sqrt(300² − 100²) ≈ 282.84 m
  const double coverage_m = std::sqrt(300.0 * 300.0 - 100.0 * 100.0);
  for (int alive : {1, 2, 5}) {
    const double limit_m = 2 * coverage_m + (alive - 1) * 300.0;
    // Three groups along x: gaps of 100 m, then the one that matters.
    for (double gap_m : {limit_m - 0.5, limit_m + 0.5}) {
      Eigen::Matrix2Xd users(2, 4);
      users << 0, 100, 100 + gap_m, 100 + gap_m + 50, 0, 0, 0, 10;
      EXPECT_EQ(backhaul_span_feasible(users, alive, fleet), gap_m < limit_m) << alive << " " << gap_m;
    }
  }
  EXPECT_TRUE(backhaul_span_feasible(Eigen::Matrix2Xd(2, 0), 0, fleet));
  EXPECT_FALSE(backhaul_span_feasible(Eigen::Matrix2Xd::Zero(2, 1), 0, fleet));
}

TEST(Metrics, BackhaulSpanIsFeasibleExactlyWhenUsersLinkedWithinTheReachFormOneGroupOnCrowdsInAndOutOfOneReach) {
  // Against a plain reference: users joined when within T = 2·R_h + (alive − 1)·r of each other, one group
  // by a search over every pair. Crowds of clusters whose boxes fall within T (the shortcut), just beyond
  // it, and far beyond, split or chained.
  const FleetParams fleet;
  const double coverage_m = std::sqrt(300.0 * 300.0 - 100.0 * 100.0);
  std::mt19937_64 rng(58);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int alive = 1 + trial % 4;
    const double reach_m = 2 * coverage_m + (alive - 1) * 300.0;
    const int clusters = 1 + trial % 5;
    const double spacing_m = reach_m * (0.3 + 1.4 * unit(rng));  // between cluster centres
    Eigen::Matrix2Xd users(2, 40);
    for (int k = 0; k < 40; ++k) {
      const int c = k % clusters;
      users.col(k) = Eigen::Vector2d(c * spacing_m + 30.0 * unit(rng), (trial % 3 == 0 ? c * 0.5 * spacing_m : 0.0) + 30.0 * unit(rng));
    }
    std::vector<int> group(40, 0);
    group[0] = 1;
    for (bool grew = true; grew;) {
      grew = false;
      for (int a = 0; a < 40; ++a)
        for (int b = 0; b < 40; ++b)
          if (group[a] && !group[b] && (users.col(a) - users.col(b)).norm() <= reach_m) group[b] = grew = true;
    }
    const bool expected = std::count(group.begin(), group.end(), 1) == 40;
    EXPECT_EQ(backhaul_span_feasible(users, alive, fleet), expected) << "trial " << trial;
    (expected ? feasible : infeasible) += 1;
  }
  EXPECT_GT(feasible, 100);
  EXPECT_GT(infeasible, 100);
}

}  // namespace
}  // namespace uav
