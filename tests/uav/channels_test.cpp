#include "uav/channels.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace uav {
namespace {

using namespace testing;

// A hand-made evaluation: user k served by serving[k] at rate[k]. step() decides and applies, as
// the swarm does between two steps.
struct Fixture {
  Users users = make_users({{0, 0, P, 100}, {0, 0, R, 10}});
  SwarmState state = make_state({{0, 0}, {150, 0}, {300, 0}});
  Association association;
  UserQos qos;
  std::vector<ChannelSwitch> step(ChannelSwitcher& switcher, double now_s, int channels_available = 4) {
    const auto switches = switcher.decide(now_s, users, association, qos, channels_available, state, FleetParams{});
    apply_switches(switches, state);
    return switches;
  }
  Fixture() {
    association.serving_uav = {0, 1};
    qos.rate_mbps = {50.0, 20.0};
    qos.sinr_db = {0.0, 0.0};
    qos.satisfied = {0, 1};
  }
};

TEST(ChannelSwitcher, SwitchesOnlyAfterTauWithoutImprovement) {
  Fixture f;
  ChannelSwitcher switcher(3, ChannelSwitchParams{});  // τ = 5 s
  for (double t = 0.0; t < 5.0 - 1e-6; t += 0.1) {
    EXPECT_TRUE(f.step(switcher, t, 4).empty()) << "t = " << t;
  }
  const auto switches = f.step(switcher, 5.0, 4);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].uav, 0);
  EXPECT_EQ(switches[0].to_channel, 1);
  EXPECT_EQ(f.state.channels, (std::vector<int>{1, 0, 0}));
}

ChannelSwitchParams per_uav_clock() {
  ChannelSwitchParams params;
  params.clock = SwitchClock::per_uav;
  return params;
}

TEST(ChannelSwitcher, PerUavClockAnImprovementRestartsTheClock) {
  Fixture f;
  ChannelSwitcher switcher(3, per_uav_clock());
  f.step(switcher, 0.0, 4);
  f.qos.rate_mbps[0] = 60.0;  // +20 %: an improvement at t = 3 s
  EXPECT_TRUE(f.step(switcher, 3.0, 4).empty());
  EXPECT_TRUE(f.step(switcher, 7.9, 4).empty());
  EXPECT_EQ(f.step(switcher, 8.0, 4).size(), 1u);
}

TEST(ChannelSwitcher, ASatisfiedPremiumUserNeverTriggersASwitch) {
  Fixture f;
  f.qos.satisfied[0] = 1;
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  for (double t = 0.0; t <= 30.0; t += 1.0)
    EXPECT_TRUE(f.step(switcher, t, 4).empty());
}

TEST(ChannelSwitcher, RegularUsersBelowTargetNeverTriggerASwitch) {
  Fixture f;
  f.qos.satisfied = {1, 0};
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  for (double t = 0.0; t <= 30.0; t += 1.0)
    EXPECT_TRUE(f.step(switcher, t, 4).empty());
}

TEST(ChannelSwitcher, PicksTheLowestChannelNoAliveUavUses) {
  Fixture f;
  f.state.channels = {0, 0, 1};
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  f.step(switcher, 0.0, 4);
  auto switches = f.step(switcher, 5.0, 4);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].to_channel, 2);

  // The channel of a failed UAV is free again.
  Fixture g;
  g.state.channels = {0, 0, 1};
  g.state.alive[2] = 0;
  ChannelSwitcher other(3, ChannelSwitchParams{});
  g.step(other, 0.0, 4);
  switches = g.step(other, 5.0, 4);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].to_channel, 1);
}

TEST(ChannelSwitcher, WithNoFreeChannelNothingSwitchesAndTheAttemptIsCounted) {
  Fixture f;
  f.state.channels = {0, 1, 0};
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  f.step(switcher, 0.0, 2);
  EXPECT_TRUE(f.step(switcher, 5.0, 2).empty());
  EXPECT_EQ(switcher.blocked(), 1);
  EXPECT_EQ(f.state.channels[0], 0);
}

TEST(ChannelSwitcher, AUavOnAPrivateChannelDoesNotSwitchAgain) {
  Fixture f;
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  f.step(switcher, 0.0, 4);
  ASSERT_EQ(f.step(switcher, 5.0, 4).size(), 1u);
  for (double t = 5.0; t <= 30.0; t += 1.0)
    EXPECT_TRUE(f.step(switcher, t, 4).empty());
  EXPECT_EQ(f.state.channels[0], 1);
}

TEST(ChannelSwitcher, WithReleaseAPrivateUavLeftWithoutPremiumUsersReturnsToChannelZeroAfterTau) {
  Fixture f;
  ChannelSwitchParams params;
  params.release_idle_channels = true;
  ChannelSwitcher switcher(3, params);
  f.step(switcher, 0.0, 4);
  ASSERT_EQ(f.step(switcher, 5.0, 4).size(), 1u);
  f.association.serving_uav = {-1, 1};  // after t = 5 s its premium user walks out of range
  EXPECT_TRUE(f.step(switcher, 6.0, 4).empty());
  EXPECT_TRUE(f.step(switcher, 9.9, 4).empty());
  const auto back = f.step(switcher, 10.0, 4);  // τ after it last had one
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].from_channel, 1);
  EXPECT_EQ(back[0].to_channel, 0);
  EXPECT_EQ(f.state.channels[0], 0);
}

TEST(ChannelSwitcher, PerUavClockSwitchesAfterTauWithoutImprovement) {
  Fixture f;
  ChannelSwitcher switcher(3, per_uav_clock());
  for (double t = 0.0; t < 5.0 - 1e-6; t += 0.1) EXPECT_TRUE(f.step(switcher, t, 4).empty()) << "t = " << t;
  ASSERT_EQ(f.step(switcher, 5.0, 4).size(), 1u);
}

// The paper's Algorithm 1: μ_m, the mean of user m's rates sampled in [t − τ, t).
TEST(ChannelSwitcher, PerUserMeanRateIsTheMeanOfTheLastTauSeconds) {
  Fixture f;
  f.qos.satisfied = {1, 1};  // nothing switches: only μ is under test
  ChannelSwitcher switcher(3, ChannelSwitchParams{});  // τ = 5 s
  for (int t = 0; t <= 7; ++t) {
    f.qos.rate_mbps[0] = 10.0 + t;  // 10, 11, … Mbps at t = 0, 1, … s
    f.step(switcher, t);
    if (t < 5) {
      EXPECT_FALSE(switcher.mean_rate_mbps(0).has_value()) << "seen for less than τ at t = " << t;
    }
  }
  // At t = 7: samples at t = 2 … 6, rates 12 … 16.
  ASSERT_TRUE(switcher.mean_rate_mbps(0).has_value());
  EXPECT_NEAR(*switcher.mean_rate_mbps(0), 14.0, 1e-12);
  EXPECT_FALSE(switcher.mean_rate_mbps(1).has_value());  // a regular user keeps no history
}

TEST(ChannelSwitcher, PerUserARisingRateNeverSwitchesAndTheFirstStepAtOrBelowItsMeanDoes) {
  Fixture f;
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  double t = 0.0;
  for (; t <= 30.0; t += 0.5) {
    f.qos.rate_mbps[0] = 20.0 + t;  // below the 100 Mbps target, but improving: C_m > μ_m
    EXPECT_TRUE(f.step(switcher, t).empty()) << "t = " << t;
  }
  f.qos.rate_mbps[0] = 40.0;  // falls below its mean of the last 5 s (≈ 48 Mbps)
  const auto switches = f.step(switcher, t);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].uav, 0);
}

// The reach test (reach_horizon_s = H): a rate rising linearly, C(t) = 20 + s·t Mbps, target 100 Mbps,
// sampled every 0.5 s. s_m = (C − μ_m)/(t − t̄_m) is exactly s for a linear rate, so at the first decision
// (t = τ = 5 s) the UAV switches iff C(5) + H·s < 100, i.e. s < 80/(5 + H): 5.33 Mbps/s for H = 10 s.
// Returns the time of the first switch, or -1 when none happened before the user reached its target.
double first_reach_switch_s(double slope_mbps_per_s, double horizon_s) {
  Fixture f;
  ChannelSwitchParams params;
  params.reach_horizon_s = horizon_s;
  ChannelSwitcher switcher(3, params);
  for (double t = 0.0; t <= 30.0; t += 0.5) {
    f.qos.rate_mbps[0] = 20.0 + slope_mbps_per_s * t;
    f.qos.satisfied[0] = f.qos.rate_mbps[0] >= 100.0;
    if (!f.step(switcher, t).empty()) return t;
  }
  return -1.0;
}

TEST(ChannelSwitcher, ReachTestSwitchesAtTheFirstDecisionWhenTheSlopeCannotReachTheTargetWithinH) {
  EXPECT_DOUBLE_EQ(first_reach_switch_s(5.2, 10.0), 5.0);   // 46 + 52 = 98 < 100
  EXPECT_DOUBLE_EQ(first_reach_switch_s(1.0, 10.0), 5.0);   // a creep: 25 + 10 < 100
}

TEST(ChannelSwitcher, ReachTestNeverSwitchesAUserThatReachesItsTargetWithinH) {
  EXPECT_DOUBLE_EQ(first_reach_switch_s(5.5, 10.0), -1.0);  // 47.5 + 55 ≥ 100, and more so later
  // A longer horizon forgives a slower rise: s = 3 Mbps/s reaches 100 within 30 s of t = 5 (35 + 90).
  EXPECT_DOUBLE_EQ(first_reach_switch_s(3.0, 30.0), -1.0);
}

TEST(ChannelSwitcher, WithoutTheReachTestARisingRateNeverSwitches) {
  EXPECT_DOUBLE_EQ(first_reach_switch_s(1.0, 0.0), -1.0);  // the paper: C_m > μ_m at every step
}

TEST(ChannelSwitcher, ReachTestKeepsThePapersStallCondition) {
  Fixture f;
  ChannelSwitchParams params;
  params.reach_horizon_s = 1e6;  // reach is never the reason here: a constant rate is a stall
  ChannelSwitcher switcher(3, params);
  for (double t = 0.0; t < 5.0 - 1e-6; t += 0.1) EXPECT_TRUE(f.step(switcher, t).empty());
  EXPECT_EQ(f.step(switcher, 5.0).size(), 1u);
}

// keep_regular_coverage: UAV 0 serves a stalled premium user and a regular user; UAV 1 is 400 m away on
// channel 0, out of the regular user's reach (r² − H² = 300² − 100²: 283 m) and busy with a user of its
// own, UAV 2 at 150 m within it but on a private channel.
TEST(ChannelSwitcher, CoverageGuardHoldsASwitchThatWouldLeaveAServedRegularUserWithNoChannelZeroUav) {
  for (const bool guard : {false, true}) {
    Fixture f;
    f.users = make_users({{0, 0, P, 100}, {0, 0, R, 10}, {400, 0, R, 10}});
    f.state = make_state({{0, 0}, {400, 0}, {150, 0}});
    f.association.serving_uav = {0, 0, 1};  // UAV 1 is busy with a user of its own: it will not seek
    f.qos.rate_mbps = {50.0, 20.0, 20.0};
    f.qos.sinr_db = {0.0, 0.0, 0.0};
    f.qos.satisfied = {0, 1, 1};
    f.state.channels[2] = 3;  // the UAV within reach is on a private channel: no cover
    ChannelSwitchParams params;
    params.keep_regular_coverage = guard;
    ChannelSwitcher switcher(3, params);
    std::size_t switches = 0;
    for (double t = 0.0; t <= 6.0 + 1e-9; t += 0.1) switches += f.step(switcher, t).size();
    EXPECT_EQ(switches, guard ? 0u : 1u) << "guard " << guard;
  }
}

// The first experiment's trap: UAV 0 serves all three users, UAV 1 idles far away on channel 0. The
// switch leaves the regular user unserved for a moment, and the seek term sends the idle UAV to it.
TEST(ChannelSwitcher, CoverageGuardLetsTheUavSwitchWhenAnIdleChannelZeroUavCanSeekItsRegularUsers) {
  Fixture f;
  f.state = make_state({{0, 0}, {900, 0}, {1500, 0}});  // UAVs 1 and 2 out of reach; 1 and 2 serve nobody
  f.association.serving_uav = {0, 0};
  ChannelSwitchParams params;
  params.keep_regular_coverage = true;
  ChannelSwitcher switcher(3, params);
  for (double t = 0.0; t < 5.0 - 1e-6; t += 0.1) EXPECT_TRUE(f.step(switcher, t).empty());
  EXPECT_EQ(f.step(switcher, 5.0).size(), 1u);
}

TEST(ChannelSwitcher, CoverageGuardLetsTheUavSwitchWhenAnotherChannelZeroUavCoversItsRegularUsers) {
  Fixture f;
  f.users = make_users({{0, 0, P, 100}, {0, 0, R, 10}, {400, 0, R, 10}, {150, 0, R, 10}});
  f.state = make_state({{0, 0}, {400, 0}, {150, 0}});  // UAV 2, on channel 0, is 150 m from the user
  f.association.serving_uav = {0, 0, 1, 2};               // nobody idles: only the cover lets UAV 0 go
  f.qos.rate_mbps = {50.0, 20.0, 20.0, 20.0};
  f.qos.sinr_db = {0.0, 0.0, 0.0, 0.0};
  f.qos.satisfied = {0, 1, 1, 1};
  ChannelSwitchParams params;
  params.keep_regular_coverage = true;
  ChannelSwitcher switcher(3, params);
  for (double t = 0.0; t < 5.0 - 1e-6; t += 0.1) EXPECT_TRUE(f.step(switcher, t).empty());
  EXPECT_EQ(f.step(switcher, 5.0).size(), 1u);
}

// No channel is free: a stalled UAV the guard holds is not a blocked attempt; one it lets go is, once
// per τ (per-user clock).
TEST(ChannelSwitcher, CoverageGuardWithNoFreeChannelCountsOnlyTheAttemptsItDoesNotHold) {
  for (const bool covered : {false, true}) {
    Fixture f;
    f.users = make_users({{0, 0, P, 100}, {0, 0, R, 10}, {400, 0, R, 10}, {150, 0, R, 10}});
    f.state = make_state({{0, 0}, {400, 0}, {150, 0}});
    f.association.serving_uav = {0, 0, 1, 2};  // nobody idles
    f.qos.rate_mbps = {50.0, 20.0, 20.0, 20.0};
    f.qos.sinr_db = {0.0, 0.0, 0.0, 0.0};
    f.qos.satisfied = {0, 1, 1, 1};
    // Channel 1, the only private one, is taken by UAV 2; covered: UAV 1 is near enough to cover UAV 0's
    // regular user instead (on channel 0, 100 m away), else UAV 0's regular user would be stranded.
    f.state.channels[2] = 1;
    if (covered) f.state.positions_m.col(1) = Eigen::Vector2d(100.0, 0.0);
    ChannelSwitchParams params;
    params.keep_regular_coverage = true;
    ChannelSwitcher switcher(3, params);
    std::size_t switches = 0;
    for (double t = 0.0; t <= 12.0 + 1e-9; t += 0.1) switches += f.step(switcher, t, 2).size();
    EXPECT_EQ(switches, 0u);
    // Stalled from t = 5 s on: counted at 5 and 10 s when let go, never when held.
    EXPECT_EQ(switcher.blocked(), covered ? 2 : 0) << "covered " << covered;
  }
}

// Two UAVs decide at the same step: the first to switch takes the cover the second would have relied on.
TEST(ChannelSwitcher, CoverageGuardCountsTheSwitchesDecidedEarlierInTheSameStep) {
  Fixture f;
  f.users = make_users({{0, 0, P, 100}, {100, 0, P, 100}, {50, 0, R, 10}});
  f.state = make_state({{0, 0}, {100, 0}});
  f.association.serving_uav = {0, 1, 1};
  f.qos.rate_mbps = {50.0, 50.0, 20.0};
  f.qos.sinr_db = {0.0, 0.0, 0.0};
  f.qos.satisfied = {0, 0, 1};
  ChannelSwitchParams params;
  params.keep_regular_coverage = true;
  ChannelSwitcher switcher(2, params);
  for (double t = 0.0; t < 5.0 - 1e-6; t += 0.1) f.step(switcher, t);
  const auto switches = f.step(switcher, 5.0);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].uav, 0);  // UAV 0 serves no regular user; UAV 1 keeps channel 0 for the one it serves
  EXPECT_EQ(f.state.channels, (std::vector<int>{1, 0}));
}

TEST(ChannelSwitcher, PerUserHistoryFollowsTheUserIdentityNotItsIndex) {
  Fixture f;
  f.qos.satisfied = {1, 1};
  f.users.ids = {70, 71};
  ChannelSwitcher switcher(3, ChannelSwitchParams{});
  for (int t = 0; t <= 6; ++t) f.step(switcher, t);
  EXPECT_NEAR(*switcher.mean_rate_mbps(70), 50.0, 1e-12);
  // Someone joins in front: the premium user 70 is now index 1, with another history under index 0.
  f.users = make_users({{0, 0, P, 100}, {0, 0, P, 100}, {0, 0, R, 10}});
  f.users.ids = {99, 70, 71};
  f.association.serving_uav = {0, 0, 1};
  f.qos.rate_mbps = {5.0, 50.0, 20.0};
  f.qos.satisfied = {1, 1, 1};
  f.step(switcher, 7.0);
  EXPECT_NEAR(*switcher.mean_rate_mbps(70), 50.0, 1e-12);  // kept
  EXPECT_FALSE(switcher.mean_rate_mbps(99).has_value());    // new: seen for less than τ
  // A user that leaves is forgotten.
  f.users = make_users({{0, 0, P, 100}});
  f.users.ids = {99};
  f.association.serving_uav = {0};
  f.qos.rate_mbps = {5.0};
  f.qos.satisfied = {1};
  f.step(switcher, 8.0);
  EXPECT_FALSE(switcher.mean_rate_mbps(70).has_value());
}

TEST(ChannelSwitcher, PerUserMeanStaysTheWindowsMeanAsItsHistoryGrowsAndWrapsAndAReturningUserStartsAfresh) {
  Fixture f;
  f.qos.satisfied = {1, 1};
  f.users.ids = {70, 71};
  ChannelSwitcher switcher(3, ChannelSwitchParams{});  // τ = 5 s
  std::vector<std::pair<double, double>> samples;     // what user 70 was seen at
  const auto expect_window_mean = [&](double now_s, double since_s) {
    double sum = 0.0;
    int count = 0;
    for (const auto& [t, rate] : samples)
      if (t >= now_s - 5.0 - 1e-9 && t < now_s) sum += rate, ++count;
    if (now_s - since_s + 1e-9 < 5.0) {
      EXPECT_FALSE(switcher.mean_rate_mbps(70).has_value()) << "t = " << now_s;
    } else {
      ASSERT_TRUE(switcher.mean_rate_mbps(70).has_value()) << "t = " << now_s;
      EXPECT_NEAR(*switcher.mean_rate_mbps(70), sum / count, 1e-9) << "t = " << now_s;
    }
  };
  // Steps of 0.5 s (10 samples in the window, which then slides), then of 0.05 s (100): the history
  // grows while its oldest sample is no longer the first it held.
  std::vector<double> times;
  for (int step = 0; step <= 16; ++step) times.push_back(0.5 * step);
  for (int step = 1; step <= 100; ++step) times.push_back(8.0 + 0.05 * step);
  for (const double now_s : times) {
    f.qos.rate_mbps[0] = 30.0 + 20.0 * std::sin(0.7 * now_s);
    f.step(switcher, now_s);
    expect_window_mean(now_s, 0.0);
    samples.emplace_back(now_s, f.qos.rate_mbps[0]);
  }
  // User 70 leaves, and comes back two steps later: a new history, its old samples forgotten.
  Users both = f.users;
  f.users = make_users({{0, 0, R, 10}});
  f.users.ids = {71};
  f.association.serving_uav = {1};
  f.qos.rate_mbps = {20.0};
  f.qos.satisfied = {1};
  f.step(switcher, 13.1);
  f.step(switcher, 13.2);
  EXPECT_FALSE(switcher.mean_rate_mbps(70).has_value());
  f.users = both;
  f.association.serving_uav = {0, 1};
  f.qos.rate_mbps = {50.0, 20.0};
  f.qos.satisfied = {1, 1};
  samples.clear();
  for (int step = 133; step <= 200; ++step) {
    const double now_s = 0.1 * step;
    f.qos.rate_mbps[0] = 5.0 + 0.1 * step;
    f.step(switcher, now_s);
    expect_window_mean(now_s, 13.3);
    samples.emplace_back(now_s, f.qos.rate_mbps[0]);
  }
}

TEST(ChannelSwitchParams, RefusesANegativeReachHorizonNamingIt) {
  ChannelSwitchParams p;
  p.reach_horizon_s = -1.0;
  try {
    p.validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.switch_reach_horizon_s"), std::string::npos);
  }
}

TEST(ChannelSwitchParams, RefusesANonPositiveIntervalNamingIt) {
  ChannelSwitchParams p;
  p.switch_interval_s = 0.0;
  try {
    p.validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.switch_interval_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace uav
