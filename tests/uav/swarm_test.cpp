#include "uav/swarm.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace uav {
namespace {

using namespace testing;

// The paper's first experiment: 3 fixed users (2 premium, 1 regular), 2 UAVs from arbitrary starts.
// Targets are ones the link budget reaches (the paper's 300 Mbps premium target is not: radio_test).
constexpr double premium_target_mbps = 100.0;
constexpr double regular_target_mbps = 50.0;

Users first_experiment_users() {
  return make_users({{0, 0, P, premium_target_mbps}, {40, 0, P, premium_target_mbps}, {250, 0, R, regular_target_mbps}});
}

struct Outcome {
  std::vector<double> rates_mbps;
  std::vector<std::uint8_t> satisfied;
  double separation_m = 0.0;
  std::vector<int> channels;
};

Outcome run_first_experiment(const std::string& mode, std::initializer_list<std::pair<double, double>> starts,
                             double duration_s = 150.0, Reading reading = Reading::paper) {
  SwarmParams params;
  apply_reading(reading, params);
  params.control.mode = mode;
  Swarm swarm(params, make_state(starts));
  const Users users = first_experiment_users();
  const double dt = 0.1;
  for (int step = 0; step * dt < duration_s; ++step) {
    swarm.evaluate(users, step * dt);
    swarm.advance(dt);
  }
  swarm.evaluate(users, duration_s);
  const SwarmState& s = swarm.state();
  Outcome o{swarm.qos().rate_mbps, swarm.qos().satisfied, (s.positions_m.col(0) - s.positions_m.col(1)).norm(),
            s.channels};
  // Printed for docs/reproduction.md: the figures of the reproduction come from this line.
  std::printf("[first experiment] mode %s, reading %s, after %.0f s: rates P1 %.1f P2 %.1f R %.1f Mbps, "
              "separation %.1f m, channels %d %d\n",
              mode.c_str(), to_string(reading), duration_s, o.rates_mbps[0], o.rates_mbps[1], o.rates_mbps[2],
              o.separation_m, o.channels[0], o.channels[1]);
  return o;
}

// `within_r`: the two UAVs stay within the communication range of each other (their backhaul link).
void expect_all_three_at_target_at_least_d_apart(const Outcome& o, bool within_r) {
  EXPECT_GE(o.rates_mbps[0], 0.95 * premium_target_mbps);
  EXPECT_GE(o.rates_mbps[1], 0.95 * premium_target_mbps);
  EXPECT_GE(o.rates_mbps[2], 0.95 * regular_target_mbps);
  EXPECT_GE(o.separation_m, 100.0 - 1.0);
  if (within_r) {
    EXPECT_LE(o.separation_m, 300.0);
  }
  // Interference held the premium users back until one UAV took a free channel.
  EXPECT_TRUE(o.channels[0] != 0 || o.channels[1] != 0);
}

using Starts = std::vector<std::pair<double, double>>;
class FirstExperiment : public ::testing::TestWithParam<Starts> {};

// The robust reading's lattice reaches 1.2·d only: once its users are served above βρ nothing pulls a UAV
// back toward its neighbour, and the two may end farther apart than r (docs/model.md).
TEST_P(FirstExperiment, RobustReadingBringsAllThreeUsersToTargetAtLeastDApart) {
  const auto& starts = GetParam();
  expect_all_three_at_target_at_least_d_apart(
      run_first_experiment("qos", {starts[0], starts[1]}, 150.0, Reading::robust), false);
}

INSTANTIATE_TEST_SUITE_P(ArbitraryStarts, FirstExperiment,
                         ::testing::Values(Starts{{-200, 150}, {300, -100}}, Starts{{100, 100}, {150, -60}},
                                           Starts{{400, 50}, {-100, -50}},
                                           // 1.3 km away, out of everyone's range: only the seek term finds them.
                                           Starts{{1200, 800}, {1300, 900}}));

class FirstExperimentPaperReading : public ::testing::TestWithParam<Starts> {};

TEST_P(FirstExperimentPaperReading, BringsAllThreeUsersToTargetKeepingDToR) {
  const auto& starts = GetParam();
  expect_all_three_at_target_at_least_d_apart(run_first_experiment("qos", {starts[0], starts[1]}), true);
}

INSTANTIATE_TEST_SUITE_P(StartsWhereThePaperHolds, FirstExperimentPaperReading,
                         ::testing::Values(Starts{{-200, 150}, {300, -100}}, Starts{{400, 50}, {-100, -50}}));

// The printed controller dissipates nothing: with every user served above βρ, h_i = 0, and with no damping
// term the velocity the UAVs gained on the way keeps them going until their users are out of range.
TEST(FirstExperimentPaperReading, UavsDriftOffOnceTheirUsersAreServedAboveBetaRho) {
  const Outcome o = run_first_experiment("qos", {{100, 100}, {150, -60}});
  EXPECT_EQ(o.rates_mbps, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_GT(run_first_experiment("qos", {{100, 100}, {150, -60}}, 30.0).rates_mbps[2], 1.5 * regular_target_mbps);
}

TEST(FirstExperimentPaperReading, AFarStartIsNeverFound) {
  const Outcome o = run_first_experiment("qos", {{1200, 800}, {1300, 900}});
  EXPECT_EQ(o.rates_mbps, (std::vector<double>{0.0, 0.0, 0.0}));
}

// 100 users around the origin, one UAV of capacity 60 over them and one idle 600 m away, out of range:
// the 40 users the full UAV leaves out are unserved.
int served_after(Reading reading, double duration_s) {
  SwarmParams params;
  apply_reading(reading, params);
  params.fleet.capacity = 60;
  Users users;
  users.positions_m.resize(2, 100);
  for (int k = 0; k < 100; ++k) {
    users.positions_m.col(k) = Eigen::Vector2d(30.0 * std::cos(0.7 * k) * (k % 10) / 10.0, 30.0 * std::sin(0.7 * k) * (k % 7) / 7.0);
    users.classes.push_back(R);
    users.target_rate_mbps.push_back(4.0);
  }
  Swarm swarm(params, make_state({{0, 0}, {600, 0}}));
  for (int step = 0; step * 0.1 < duration_s; ++step) {
    swarm.evaluate(users, step * 0.1);
    swarm.advance(0.1);
  }
  swarm.evaluate(users, duration_s);
  int served = 0;
  for (int uav : swarm.association().serving_uav) served += uav >= 0;
  return served;
}

TEST(FullUav, RobustReadingSendsTheIdleUavToTheUsersAFullUavLeavesOut) {
  EXPECT_EQ(served_after(Reading::robust, 120.0), 100);
}

TEST(FullUav, PaperReadingLeavesThemUnservedSinceNoTermReachesOutOfRange) {
  EXPECT_LE(served_after(Reading::paper, 120.0), 60);
}

TEST(FirstExperimentBaseline, FlockingModeLeavesUsersBelowTarget) {
  const Outcome o = run_first_experiment("flocking", {{-200, 150}, {300, -100}});
  const int satisfied = o.satisfied[0] + o.satisfied[1] + o.satisfied[2];
  EXPECT_LT(satisfied, 3);
  EXPECT_EQ(o.channels, (std::vector<int>{0, 0}));  // no channel switching without the QoS term
}

TEST(Swarm, StaticModeKeepsEveryUavWhereItStarted) {
  const Outcome o = run_first_experiment("static", {{-200, 150}, {300, -100}}, 10.0);
  EXPECT_NEAR(o.separation_m, std::hypot(500.0, 250.0), 1e-12);
}

TEST(Swarm, ControlIsComputedFromOneFrozenStateSoUavOrderDoesNotMatter) {
  const Users users = first_experiment_users();
  Swarm forward(SwarmParams{}, make_state({{-50, 20}, {120, 40}, {300, -30}}));
  Swarm reversed(SwarmParams{}, make_state({{300, -30}, {120, 40}, {-50, 20}}));
  for (int step = 0; step < 50; ++step) {
    forward.evaluate(users, step * 0.1);
    forward.advance(0.1);
    reversed.evaluate(users, step * 0.1);
    reversed.advance(0.1);
  }
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR((forward.state().positions_m.col(i) - reversed.state().positions_m.col(2 - i)).norm(), 0.0, 1e-9);
}

TEST(Swarm, AFailedUavNeitherServesNorMoves) {
  const Users users = first_experiment_users();
  Swarm swarm(SwarmParams{}, make_state({{0, 0}, {250, 0}}));
  swarm.fail({1});
  const Eigen::Vector2d parked = swarm.state().positions_m.col(1);
  for (int step = 0; step < 20; ++step) {
    swarm.evaluate(users, step * 0.1);
    for (int serving : swarm.association().serving_uav) EXPECT_NE(serving, 1);
    swarm.advance(0.1);
  }
  EXPECT_EQ(swarm.state().positions_m.col(1), parked);
  EXPECT_THROW(swarm.fail({2}), std::out_of_range);
}

TEST(Swarm, FlockingTracksTheCrowdsVelocityBetweenCrowdUpdatesNotBetweenSubsteps) {
  // One user walking east at 1 m/s, seen every 0.1 s; the swarm takes two 0.05 s steps per sighting.
  SwarmParams params;
  params.control.mode = "flocking";
  Swarm swarm(params, make_state({{0, 50}}));
  Users users = make_users({{0, 0, R, 10}});
  for (int update = 0; update < 20; ++update) {
    const double t = 0.1 * update;
    users.positions_m(0, 0) = t;  // 1 m/s
    for (int sub = 0; sub < 2; ++sub) {
      swarm.evaluate(users, t + 0.05 * sub, t);
      const SwarmState frozen = swarm.state();
      swarm.advance(0.05);
      if (update < 2) continue;
      // γ term: −c_γ·σ1(q − centroid) − k_γ·(p − p_crowd), with p_crowd = (1, 0) m/s at every substep.
      const Eigen::Vector2d z = frozen.positions_m.col(0) - users.positions_m.col(0);
      const Eigen::Vector2d expected = -params.flocking.gamma_position_gain_mps2 * z / std::sqrt(1.0 + z.squaredNorm()) -
                                       params.flocking.gamma_velocity_gain_per_s *
                                           (frozen.velocities_mps.col(0) - Eigen::Vector2d(1.0, 0.0));
      EXPECT_NEAR((swarm.control_terms().incentive.col(0) - expected).norm(), 0.0, 1e-9) << update << " " << sub;
    }
  }
}

// 5,000 users are three chunks of the user loops (parallel.h): the chunks' partial sums are combined in
// order, so one thread and two give the same bits, under both readings.
TEST(Swarm, ResultsAreBitIdenticalForOneAndTwoThreadsAcrossSeveralChunks) {
  Users users;
  users.positions_m.resize(2, 5000);
  for (int k = 0; k < 5000; ++k) {
    users.positions_m.col(k) = Eigen::Vector2d(0.37 * k, 40.0 * std::sin(0.13 * k));
    users.classes.push_back(k % 10 < 3 ? P : R);
    users.target_rate_mbps.push_back(k % 10 < 3 ? 60.0 : 4.0);
  }
  users.ids.resize(5000);
  for (int k = 0; k < 5000; ++k) users.ids[static_cast<std::size_t>(k)] = static_cast<std::uint64_t>(7 * k + 1);
  for (Reading reading : {Reading::paper, Reading::robust}) {
    auto run = [&](int threads) {
      SwarmParams params;
      apply_reading(reading, params);
      params.threads = threads;
      Eigen::Matrix2Xd start(2, 20);
      for (int i = 0; i < 20; ++i) start.col(i) = Eigen::Vector2d(95.0 * i, i % 2 ? 60.0 : -60.0);
      Swarm swarm(params, SwarmState::at_rest(start));
      for (int step = 0; step < 80; ++step) {
        swarm.evaluate(users, step * 0.1);
        swarm.advance(0.1);
      }
      swarm.evaluate(users, 8.0);
      return std::make_pair(swarm.state(), swarm.qos().rate_mbps);
    };
    const auto [one_state, one_rates] = run(1);
    const auto [two_state, two_rates] = run(2);
    EXPECT_TRUE(one_state.positions_m == two_state.positions_m) << to_string(reading);
    EXPECT_TRUE(one_state.velocities_mps == two_state.velocities_mps) << to_string(reading);
    EXPECT_EQ(one_state.channels, two_state.channels) << to_string(reading);
    EXPECT_EQ(one_rates, two_rates) << to_string(reading);
  }
}

TEST(Swarm, AdvanceWithoutEvaluateIsRefused) {
  Swarm swarm(SwarmParams{}, make_state({{0, 0}}));
  EXPECT_THROW(swarm.advance(0.1), std::logic_error);
  const Users users = first_experiment_users();
  swarm.evaluate(users, 0.0);
  EXPECT_THROW(swarm.advance(0.0), std::invalid_argument);
}

TEST(Swarm, APredictionOfAnotherSizeOrNotFiniteIsRefused) {
  Swarm swarm(SwarmParams{}, make_state({{0, 0}}));
  Users users = first_experiment_users();
  users.predicted_positions_m = Eigen::Matrix2Xd::Zero(2, 2);  // 3 users
  EXPECT_THROW(swarm.evaluate(users, 0.0), std::invalid_argument);
  users.predicted_positions_m = Eigen::Matrix2Xd::Zero(2, 3);
  users.predicted_positions_m(0, 1) = NAN;
  EXPECT_THROW(swarm.evaluate(users, 0.0), std::invalid_argument);
  users.predicted_positions_m(0, 1) = 5.0;
  EXPECT_NO_THROW(swarm.evaluate(users, 0.0));
}

TEST(Swarm, RefusesBadParametersAndStatesNamingThem) {
  auto message_of = [](SwarmParams params, SwarmState state) {
    try {
      Swarm swarm(params, state);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  SwarmParams p;
  p.radio.bandwidth_hz = 0.0;
  EXPECT_NE(message_of(p, make_state({{0, 0}})).find("radio.bandwidth_hz"), std::string::npos);
  p = {};
  p.fleet.min_separation_m = 400.0;
  EXPECT_NE(message_of(p, make_state({{0, 0}})).find("uav.min_separation_m"), std::string::npos);
  SwarmState bad = make_state({{0, 0}});
  bad.positions_m(0, 0) = std::nan("");
  EXPECT_NE(message_of(SwarmParams{}, bad).find("finite"), std::string::npos);
  EXPECT_NE(message_of(SwarmParams{}, SwarmState::at_rest(Eigen::Matrix2Xd(2, 0))).find("uav.count"), std::string::npos);
}

TEST(Swarm, EveryStageIsTimed) {
  const Users users = first_experiment_users();
  Swarm swarm(SwarmParams{}, make_state({{0, 0}, {250, 0}}));
  swarm.evaluate(users, 0.0);
  swarm.advance(0.1);
  const StageTimes& t = swarm.last_times();
  EXPECT_GE(t.associate_s, 0.0);
  EXPECT_GT(t.total_s(), 0.0);
  EXPECT_DOUBLE_EQ(swarm.total_times().total_s(), t.total_s());
}

}  // namespace
}  // namespace uav
