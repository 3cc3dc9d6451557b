#include "uav/association.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace uav {
namespace {

using namespace testing;

// The reference: association.h's rules as plain scans over every UAV and user, O(users × UAVs).
Association reference_associate(const Users& users, const SwarmState& state, const FleetParams& fleet) {
  const int n = users.size(), m = state.size();
  const double range_sq = fleet.comm_range_m * fleet.comm_range_m - fleet.altitude_m * fleet.altitude_m;
  Association out;
  out.serving_uav.assign(static_cast<std::size_t>(n), -1);
  out.nearest_uav.assign(static_cast<std::size_t>(n), -1);
  out.nearest_sq_m2.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  out.candidates.assign(static_cast<std::size_t>(m), 0);
  out.served.assign(static_cast<std::size_t>(m), 0);
  const auto eligible = [&](int k, int i) {
    return state.alive[static_cast<std::size_t>(i)] &&
           (users.classes[static_cast<std::size_t>(k)] == UserClass::premium || state.channels[static_cast<std::size_t>(i)] == 0);
  };
  const auto distance_sq = [&](int k, int i) {
    const double dx = state.positions_m(0, i) - users.positions_m(0, k);
    const double dy = state.positions_m(1, i) - users.positions_m(1, k);
    return dx * dx + dy * dy;
  };
  std::vector<std::vector<int>> bucket(static_cast<std::size_t>(m));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < m; ++i) {
      if (!eligible(k, i)) continue;
      const double d2 = distance_sq(k, i);
      if (out.nearest_uav[static_cast<std::size_t>(k)] < 0 || d2 < out.nearest_sq_m2[static_cast<std::size_t>(k)]) {
        out.nearest_uav[static_cast<std::size_t>(k)] = i;
        out.nearest_sq_m2[static_cast<std::size_t>(k)] = d2;
      }
    }
    const int i = out.nearest_uav[static_cast<std::size_t>(k)];
    if (i >= 0 && out.nearest_sq_m2[static_cast<std::size_t>(k)] <= range_sq) {
      bucket[static_cast<std::size_t>(i)].push_back(k);
      ++out.candidates[static_cast<std::size_t>(i)];
    } else {
      ++out.unserved_out_of_range;
    }
  }
  // Premium first, then nearest first, then the lower index.
  const auto before = [&](int a, int b) {
    const bool pa = users.classes[static_cast<std::size_t>(a)] == UserClass::premium;
    const bool pb = users.classes[static_cast<std::size_t>(b)] == UserClass::premium;
    if (pa != pb) return pa;
    const double da = out.nearest_sq_m2[static_cast<std::size_t>(a)], db = out.nearest_sq_m2[static_cast<std::size_t>(b)];
    return da != db ? da < db : a < b;
  };
  std::vector<int> left_out;
  for (int i = 0; i < m; ++i) {
    auto& b = bucket[static_cast<std::size_t>(i)];
    std::sort(b.begin(), b.end(), before);
    for (std::size_t a = 0; a < b.size(); ++a) {
      if (static_cast<int>(a) < fleet.capacity) {
        out.serving_uav[static_cast<std::size_t>(b[a])] = i;
        ++out.served[static_cast<std::size_t>(i)];
      } else {
        left_out.push_back(b[a]);
        ++out.unserved_over_capacity;
      }
    }
  }
  if (!fleet.overflow_to_next_uav) return out;
  std::sort(left_out.begin(), left_out.end(), before);
  for (int k : left_out) {
    int best = -1;
    double best_sq = 0.0;
    for (int i = 0; i < m; ++i) {
      if (!eligible(k, i) || out.served[static_cast<std::size_t>(i)] >= fleet.capacity) continue;
      const double d2 = distance_sq(k, i);
      if (d2 > range_sq) continue;
      if (best < 0 || d2 < best_sq) best = i, best_sq = d2;
    }
    if (best < 0) continue;
    out.serving_uav[static_cast<std::size_t>(k)] = best;
    ++out.served[static_cast<std::size_t>(best)];
    --out.unserved_over_capacity;
  }
  return out;
}

void expect_same_association(const Association& got, const Association& want) {
  EXPECT_EQ(got.serving_uav, want.serving_uav);
  EXPECT_EQ(got.nearest_uav, want.nearest_uav);
  EXPECT_EQ(got.nearest_sq_m2, want.nearest_sq_m2);
  EXPECT_EQ(got.candidates, want.candidates);
  EXPECT_EQ(got.served, want.served);
  EXPECT_EQ(got.unserved_out_of_range, want.unserved_out_of_range);
  EXPECT_EQ(got.unserved_over_capacity, want.unserved_over_capacity);
}

TEST(Association, MatchesAScanOfEveryUavOnCrowdsBuiltToBreakItWithAndWithoutOverflow) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long reassigned = 0, left_over = 0;
  for (int trial = 0; trial < 12; ++trial) {
    int over_capacity_without = 0;
    // Trials: a random crowd under a random swarm; a crowd on a 10 m lattice under a swarm on a 40 m
    // lattice with every spot held twice (ties everywhere); a crowd packed under a few UAVs far beyond
    // their capacity; part of the swarm failed; several channels.
    const int m = trial % 3 == 2 ? 12 : 80;
    Eigen::Matrix2Xd uavs(2, m);
    for (int i = 0; i < m; ++i)
      uavs.col(i) = trial % 3 == 1 ? Eigen::Vector2d(40.0 * (i / 2 % 10), 40.0 * (i / 20))
                                   : Eigen::Vector2d(1500.0 * unit(rng), 400.0 * unit(rng));
    SwarmState state = SwarmState::at_rest(uavs);
    for (int i = 0; i < m; ++i) {
      state.channels[static_cast<std::size_t>(i)] = trial % 2 ? static_cast<int>(i % 3) : 0;
      if (trial >= 6 && i % 5 == 0) state.alive[static_cast<std::size_t>(i)] = 0;
    }
    // 6,000 users: past the size from which the association's loops over UAVs and bins run on several
    // threads (parallel.h, threads_for_users), and, in the packed trials, 4,200 left out for the overflow.
    const int n = 6000;
    Users users;
    users.positions_m.resize(2, n);
    for (int k = 0; k < n; ++k) {
      users.positions_m.col(k) = trial % 3 == 1   ? Eigen::Vector2d(-20.0 + 10.0 * (k % 60), -20.0 + 10.0 * (k / 60 % 20))
                                 : trial % 3 == 2 ? Eigen::Vector2d(600.0 + 300.0 * unit(rng), 100.0 + 200.0 * unit(rng))
                                                  : Eigen::Vector2d(-200.0 + 1900.0 * unit(rng), -100.0 + 600.0 * unit(rng));
      users.classes.push_back(k % 3 == 0 ? UserClass::premium : UserClass::regular);
      users.target_rate_mbps.push_back(10.0);
    }
    for (const bool overflow : {false, true}) {
      FleetParams fleet;
      fleet.capacity = trial % 3 == 2 ? 150 : 40;
      fleet.overflow_to_next_uav = overflow;
      SCOPED_TRACE("trial " + std::to_string(trial) + (overflow ? ", overflow" : ""));
      const Association want = reference_associate(users, state, fleet);
      for (const int threads : {1, 2, 3}) {
        Association got;
        associate(users, state, fleet, got, threads);
        expect_same_association(got, want);
      }
      if (!overflow) over_capacity_without = want.unserved_over_capacity;
      if (overflow) reassigned += over_capacity_without - want.unserved_over_capacity;
      left_over += want.unserved_over_capacity;
    }
  }
  EXPECT_GT(reassigned, 3000);  // the overflow had work to do
  EXPECT_GT(left_over, 1000);    // and full UAVs around some users left them out still
}

TEST(Association, EachUserConnectsToTheNearestAliveUav) {
  const Users users = make_users({{10, 0, R, 1}, {190, 0, R, 1}, {99, 0, P, 1}});
  const SwarmState state = make_state({{0, 0}, {200, 0}});
  Association a;
  associate(users, state, FleetParams{}, a);
  EXPECT_EQ(a.serving_uav, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(a.served, (std::vector<int>{2, 1}));
  EXPECT_EQ(a.candidates, (std::vector<int>{2, 1}));
}

TEST(Association, RangeIsThreeDimensional) {
  // r = 300 m at H = 100 m reaches sqrt(300² − 100²) = 282.84 m horizontally.
  const Users users = make_users({{282.0, 0, R, 1}, {283.5, 0, R, 1}});
  const SwarmState state = make_state({{0, 0}});
  Association a;
  associate(users, state, FleetParams{}, a);
  EXPECT_EQ(a.serving_uav, (std::vector<int>{0, -1}));
  EXPECT_EQ(a.nearest_uav, (std::vector<int>{0, 0}));
  EXPECT_EQ(a.unserved_out_of_range, 1);
}

TEST(Association, RegularUsersUseOnlyDefaultChannelUavsPremiumUseAny) {
  const Users users = make_users({{0, 0, R, 1}, {0, 0, P, 1}});
  SwarmState state = make_state({{0, 10}, {0, 150}});
  state.channels = {1, 0};
  Association a;
  associate(users, state, FleetParams{}, a);
  EXPECT_EQ(a.serving_uav[0], 1);  // the regular user skips the nearer premium-only UAV
  EXPECT_EQ(a.serving_uav[1], 0);
}

TEST(Association, CapacityServesPremiumFirstThenNearest) {
  FleetParams fleet;
  fleet.capacity = 2;
  const Users users = make_users({{1, 0, R, 1}, {50, 0, P, 1}, {40, 0, P, 1}, {2, 0, R, 1}});
  const SwarmState state = make_state({{0, 0}});
  Association a;
  associate(users, state, fleet, a);
  EXPECT_EQ(a.serving_uav, (std::vector<int>{-1, 0, 0, -1}));
  EXPECT_EQ(a.candidates[0], 4);
  EXPECT_EQ(a.served[0], 2);
  EXPECT_EQ(a.unserved_over_capacity, 2);

  fleet.capacity = 3;
  associate(users, state, fleet, a);
  EXPECT_EQ(a.serving_uav, (std::vector<int>{0, 0, 0, -1}));  // then the nearest regular
}

TEST(Association, FailedUavsServeNobody) {
  const Users users = make_users({{0, 0, P, 1}});
  SwarmState state = make_state({{0, 0}, {100, 0}});
  state.alive[0] = 0;
  Association a;
  associate(users, state, FleetParams{}, a);
  EXPECT_EQ(a.serving_uav[0], 1);
  state.alive[1] = 0;
  associate(users, state, FleetParams{}, a);
  EXPECT_EQ(a.serving_uav[0], -1);
  EXPECT_EQ(a.nearest_uav[0], -1);
}

TEST(Association, NoUsersGivesEmptyResults) {
  Association a;
  associate(Users{}, make_state({{0, 0}}), FleetParams{}, a);
  EXPECT_TRUE(a.serving_uav.empty());
  EXPECT_EQ(a.served, std::vector<int>{0});
}

TEST(Association, MismatchedUserArraysAreRefused) {
  Users users = make_users({{0, 0, P, 1}});
  users.classes.clear();
  Association a;
  EXPECT_THROW(associate(users, make_state({{0, 0}}), FleetParams{}, a), std::invalid_argument);
}

TEST(FleetParams, RefusesBadValuesNamingTheParameter) {
  auto message_of = [](FleetParams fleet) {
    try {
      fleet.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  FleetParams f;
  f.min_separation_m = 300.0;  // d >= r
  EXPECT_NE(message_of(f).find("uav.min_separation_m"), std::string::npos);
  f = {};
  f.capacity = -3;
  EXPECT_NE(message_of(f).find("uav.capacity"), std::string::npos);
  f = {};
  f.altitude_m = std::nan("");
  EXPECT_NE(message_of(f).find("uav.altitude_m"), std::string::npos);
  f = {};
  f.comm_range_m = 90.0;  // below the altitude: nobody in range
  EXPECT_NE(message_of(f).find("uav.comm_range_m"), std::string::npos);
  EXPECT_EQ(message_of(FleetParams{}), "accepted");
}

}  // namespace
}  // namespace uav
