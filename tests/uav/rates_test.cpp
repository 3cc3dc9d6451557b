#include "uav/rates.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace uav {
namespace {

using namespace testing;

struct Evaluated {
  Association association;
  UserQos qos;
};

Evaluated evaluate(const Users& users, const SwarmState& state, const RadioParams& radio = {}) {
  Evaluated e;
  FleetParams fleet;
  associate(users, state, fleet, e.association);
  const ReceivedPowerTable table(radio, fleet.altitude_m);
  compute_rates(users, state, e.association, radio, table, e.qos);
  return e;
}

double exact_rate(double sinr) { return shannon_rate_mbps(sinr, RadioParams{}.bandwidth_hz); }

TEST(Rates, AloneOnItsChannelTheSinrIsTheSnr) {
  const RadioParams radio;
  const Evaluated e = evaluate(make_users({{30, 40, R, 1}}), make_state({{0, 0}}));
  const double snr = received_power_mw(50.0, 100.0, radio) / dbm_to_mw(radio.noise_dbm);
  EXPECT_NEAR(e.qos.sinr_db[0], 10.0 * std::log10(snr), 1e-4);
  EXPECT_NEAR(e.qos.rate_mbps[0], exact_rate(snr), 1e-4);
}

TEST(Rates, DirectlyBelowAUavTheRateIsTheLinkBudgetsBest) {
  const Evaluated e = evaluate(make_users({{0, 0, P, 1}}), make_state({{0, 0}}));
  EXPECT_NEAR(e.qos.rate_mbps[0], link_budget(RadioParams{}, 100.0, 300.0, {}).best_rate_mbps, 1e-3);
}

TEST(Rates, CoChannelUavsInterfereInClosedForm) {
  const RadioParams radio;
  const Evaluated e = evaluate(make_users({{20, 0, R, 1}}), make_state({{0, 0}, {200, 0}, {-150, 0}}));
  ASSERT_EQ(e.association.serving_uav[0], 0);
  const double s = received_power_mw(20.0, 100.0, radio);
  const double i = received_power_mw(180.0, 100.0, radio) + received_power_mw(170.0, 100.0, radio);
  const double sinr = s / (dbm_to_mw(radio.noise_dbm) + i);
  EXPECT_NEAR(e.qos.rate_mbps[0] / exact_rate(sinr), 1.0, 1e-5);
}

TEST(Rates, UavsOnOtherChannelsOrFailedDoNotInterfere) {
  const RadioParams radio;
  SwarmState state = make_state({{0, 0}, {200, 0}, {-150, 0}});
  state.channels = {0, 1, 0};
  state.alive[2] = 0;
  const Evaluated e = evaluate(make_users({{20, 0, R, 1}}), state);
  const double snr = received_power_mw(20.0, 100.0, radio) / dbm_to_mw(radio.noise_dbm);
  EXPECT_NEAR(e.qos.rate_mbps[0] / exact_rate(snr), 1.0, 1e-5);
}

TEST(Rates, UnservedUsersHaveZeroRateAndAreNotSatisfied) {
  const Evaluated e = evaluate(make_users({{1000, 0, R, 1}}), make_state({{0, 0}}));
  EXPECT_EQ(e.association.serving_uav[0], -1);
  EXPECT_EQ(e.qos.rate_mbps[0], 0.0);
  EXPECT_TRUE(std::isinf(e.qos.sinr_db[0]));
  EXPECT_EQ(e.qos.satisfied[0], 0);
}

TEST(Rates, SatisfiedMeansRateAtLeastTarget) {
  const Evaluated e = evaluate(make_users({{0, 0, P, 191.0}, {0, 0, P, 192.0}}), make_state({{0, 0}}));
  EXPECT_EQ(e.qos.satisfied, (std::vector<std::uint8_t>{1, 0}));
}

TEST(Rates, ManyUsersOnSeveralChannelsGetTheInOrderSumsRatesBitForBitOnEveryThreadCount) {
  // compute_rates sums served users in batches per channel; each user's rate must still be the one the
  // docs define: its channel's alive UAVs' received powers added in index order (at_sq each), less its
  // serving UAV's, into the SINR. 3,001 users (premium ones on every channel, regular ones on channel 0)
  // under 37 UAVs on 4 channels, 3 of them failed.
  RadioParams radio;
  radio.channels = 4;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-400.0, 1600.0), y(-300.0, 300.0);
  Users users;
  users.positions_m.resize(2, 3001);
  for (int k = 0; k < 3001; ++k) {
    users.positions_m.col(k) = Eigen::Vector2d(x(rng), y(rng));
    users.classes.push_back(k % 3 == 0 ? P : R);
    users.target_rate_mbps.push_back(k % 3 == 0 ? 60.0 : 4.0);
  }
  Eigen::Matrix2Xd p(2, 37);
  for (int i = 0; i < 37; ++i) p.col(i) = Eigen::Vector2d(-300.0 + 50.0 * i, i % 2 == 0 ? -120.0 : 90.0);
  SwarmState state = SwarmState::at_rest(p);
  for (int i = 0; i < 37; ++i) state.channels[static_cast<std::size_t>(i)] = i % 5 == 4 ? 0 : i % 4;
  state.alive[5] = state.alive[17] = state.alive[30] = 0;
  FleetParams fleet;
  Association association;
  associate(users, state, fleet, association);
  const ReceivedPowerTable power(radio, fleet.altitude_m);
  int served = 0;
  std::vector<int> per_channel(4, 0);
  for (int k = 0; k < users.size(); ++k) {
    const int serving = association.serving_uav[static_cast<std::size_t>(k)];
    if (serving < 0) continue;
    ++served;
    ++per_channel[static_cast<std::size_t>(state.channels[static_cast<std::size_t>(serving)])];
  }
  ASSERT_GT(served, 1500);  // the others out of range or over capacity
  for (int c = 0; c < 4; ++c) ASSERT_GT(per_channel[static_cast<std::size_t>(c)], 9) << "channel " << c;
  for (const int threads : {1, 2, 3}) {
    UserQos qos;
    compute_rates(users, state, association, radio, power, qos, threads);
    for (int k = 0; k < users.size(); ++k) {
      const auto uk = static_cast<std::size_t>(k);
      const int serving = association.serving_uav[uk];
      if (serving < 0) {
        EXPECT_EQ(qos.rate_mbps[uk], 0.0);
        continue;
      }
      double total_mw = 0.0;
      for (int i = 0; i < state.size(); ++i) {
        if (!state.alive[static_cast<std::size_t>(i)] ||
            state.channels[static_cast<std::size_t>(i)] != state.channels[static_cast<std::size_t>(serving)])
          continue;
        const double dx = state.positions_m(0, i) - users.positions_m(0, k);
        const double dy = state.positions_m(1, i) - users.positions_m(1, k);
        total_mw += power.at_sq(dx * dx + dy * dy);
      }
      const double sdx = state.positions_m(0, serving) - users.positions_m(0, k);
      const double sdy = state.positions_m(1, serving) - users.positions_m(1, k);
      const double signal_mw = power.at_sq(sdx * sdx + sdy * sdy);
      const double sinr = signal_mw / (dbm_to_mw(radio.noise_dbm) + std::max(0.0, total_mw - signal_mw));
      ASSERT_EQ(qos.sinr_db[uk], 10.0 * std::log10(sinr)) << "user " << k << ", threads " << threads;
      ASSERT_EQ(qos.rate_mbps[uk], shannon_rate_mbps(sinr, radio.bandwidth_hz)) << "user " << k;
    }
  }
}

}  // namespace
}  // namespace uav
