#include "uav/approximate_interference.h"

#include "uav/association.h"
#include "uav/rates.h"
#include "uav/swarm.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace uav {
namespace {

using namespace testing;

// 5,000 users over 3 km × 3 km, half of them spread evenly and half in six dense crowds (σ = 40 m),
// and 300 UAVs, two thirds above users and a third anywhere; 60 % on channel 0, the rest on channels
// 1–7. Capacity 200, so that nearly every user in range is served and the sums are full ones.
struct Scene {
  Users users;
  SwarmState state;
  FleetParams fleet;
  Association association;
};

Scene make_scene(int users = 5000, int uavs = 300, unsigned seed = 2024) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> anywhere(0.0, 3000.0), unit(0.0, 1.0);
  std::normal_distribution<double> crowd(0.0, 40.0);
  std::vector<Eigen::Vector2d> centres;
  for (int c = 0; c < 6; ++c) centres.emplace_back(anywhere(rng), anywhere(rng));
  Scene s;
  s.users.positions_m.resize(2, users);
  for (int k = 0; k < users; ++k) {
    Eigen::Vector2d p(anywhere(rng), anywhere(rng));
    if (k % 2 == 1) p = centres[static_cast<std::size_t>(k % 6)] + Eigen::Vector2d(crowd(rng), crowd(rng));
    s.users.positions_m.col(k) = p;
    const bool premium = unit(rng) < 0.3;
    s.users.classes.push_back(premium ? UserClass::premium : UserClass::regular);
    s.users.target_rate_mbps.push_back(premium ? 60.0 : 10.0);
  }
  Eigen::Matrix2Xd p(2, uavs);
  std::uniform_int_distribution<int> pick(0, users - 1);
  std::normal_distribution<double> jitter(0.0, 30.0);
  for (int i = 0; i < uavs; ++i) {
    if (i % 3 == 2) {
      p.col(i) = Eigen::Vector2d(anywhere(rng), anywhere(rng));
    } else {
      p.col(i) = s.users.positions_m.col(pick(rng)) + Eigen::Vector2d(jitter(rng), jitter(rng));
    }
  }
  s.state = SwarmState::at_rest(p);
  std::uniform_int_distribution<int> other_channel(1, 7);
  for (int i = 0; i < uavs; ++i) s.state.channels[static_cast<std::size_t>(i)] = unit(rng) < 0.6 ? 0 : other_channel(rng);
  s.fleet.capacity = 200;
  associate(s.users, s.state, s.fleet, s.association);
  return s;
}

RadioParams with_tolerance(RadioParams radio, double epsilon) {
  radio.interference_tolerance = epsilon;
  return radio;
}

RadioParams low_noise() {
  RadioParams radio;
  radio.noise_dbm = -102.2;
  return radio;
}

// Dense urban (Al-Hourani's a = 9.61, b = 0.16), a steeper path loss, closer excess losses.
RadioParams dense_urban() {
  RadioParams radio;
  radio.env_a = 9.61;
  radio.env_b = 0.16;
  radio.pathloss_exponent = 2.7;
  radio.eta_los_db = 1.0;
  radio.eta_nlos_db = 20.0;
  radio.noise_dbm = -102.2;
  return radio;
}

// Today's exact sum, as docs/model.md writes it (every co-channel UAV in index order with sum_at, less the
// serving term): the reference I of every served user, and its signal.
struct Exact {
  std::vector<double> interference_mw, signal_mw;
};

Exact exact_sums(const Scene& s, const RadioParams& radio, const ReceivedPowerTable& power) {
  Exact e;
  const int n = s.users.size();
  e.interference_mw.assign(static_cast<std::size_t>(n), 0.0);
  e.signal_mw.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<std::vector<double>> cx(static_cast<std::size_t>(radio.channels)), cy(cx.size());
  for (int i = 0; i < s.state.size(); ++i) {
    if (!s.state.alive[static_cast<std::size_t>(i)]) continue;
    cx[static_cast<std::size_t>(s.state.channels[static_cast<std::size_t>(i)])].push_back(s.state.positions_m(0, i));
    cy[static_cast<std::size_t>(s.state.channels[static_cast<std::size_t>(i)])].push_back(s.state.positions_m(1, i));
  }
  for (int k = 0; k < n; ++k) {
    const int serving = s.association.serving_uav[static_cast<std::size_t>(k)];
    if (serving < 0) continue;
    const double x = s.users.positions_m(0, k), y = s.users.positions_m(1, k);
    const auto c = static_cast<std::size_t>(s.state.channels[static_cast<std::size_t>(serving)]);
    const double total = power.sum_at(cx[c].data(), cy[c].data(), cx[c].size(), x, y);
    const double dx = s.state.positions_m(0, serving) - x, dy = s.state.positions_m(1, serving) - y;
    e.signal_mw[static_cast<std::size_t>(k)] = power.at_sq(dx * dx + dy * dy);
    e.interference_mw[static_cast<std::size_t>(k)] = std::max(0.0, total - e.signal_mw[static_cast<std::size_t>(k)]);
  }
  return e;
}

std::int64_t all_pairs(const Scene& s) {
  std::vector<std::int64_t> on_channel(8, 0);
  for (int i = 0; i < s.state.size(); ++i)
    if (s.state.alive[static_cast<std::size_t>(i)]) ++on_channel[static_cast<std::size_t>(s.state.channels[static_cast<std::size_t>(i)])];
  std::int64_t pairs = 0;
  for (int serving : s.association.serving_uav)
    if (serving >= 0) pairs += on_channel[static_cast<std::size_t>(s.state.channels[static_cast<std::size_t>(serving)])];
  return pairs;
}

int served_count(const Scene& s) {
  return static_cast<int>(std::count_if(s.association.serving_uav.begin(), s.association.serving_uav.end(),
                                        [](int serving) { return serving >= 0; }));
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same_qos(const UserQos& a, const UserQos& b) {
  return same_bits(a.sinr_db, b.sinr_db) && same_bits(a.rate_mbps, b.rate_mbps) && a.satisfied == b.satisfied;
}

// Rounding: both sums add a few hundred terms and subtract the serving one, so each carries an absolute
// error of a few ulps of the total (I + S); the bound is on the sums of the same terms in real arithmetic.
double rounding_slack(double interference_mw, double signal_mw) { return 1e-12 * (interference_mw + signal_mw); }

TEST(ApproximateInterference, BoxBoundsEncloseThePowerAtEveryPointOfTheBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-5000.0, 5000.0), size(0.0, 300.0), unit(0.0, 1.0);
  for (double altitude : {30.0, 100.0, 128.0, 400.0}) {
    for (const RadioParams& base : {RadioParams{}, dense_urban()}) {
      const ReceivedPowerTable power(with_tolerance(base, 0.05), altitude);
      ASSERT_TRUE(power.has_bounds());
      std::vector<double> xs(64), ys(64), hi(64), lo(64);
      for (int box = 0; box < 200; ++box) {
        const double x0 = coord(rng), y0 = coord(rng);
        const double x1 = x0 + (box % 5 == 0 ? 0.0 : size(rng)), y1 = y0 + (box % 7 == 0 ? 0.0 : size(rng));
        for (std::size_t j = 0; j < xs.size(); ++j) {
          // Some inside the box, most around it, a few very far.
          xs[j] = j % 8 == 0 ? x0 + unit(rng) * (x1 - x0) : (j % 8 == 1 ? 1e7 * unit(rng) : coord(rng));
          ys[j] = j % 8 == 0 ? y0 + unit(rng) * (y1 - y0) : coord(rng);
        }
        power.box_bounds(xs.data(), ys.data(), xs.size(), x0, x1, y0, y1, hi.data(), lo.data());
        for (int point = 0; point < 20; ++point) {
          const double x = point == 0 ? x0 : (point == 1 ? x1 : x0 + unit(rng) * (x1 - x0));
          const double y = point == 0 ? y0 : (point == 1 ? y1 : y0 + unit(rng) * (y1 - y0));
          for (std::size_t j = 0; j < xs.size(); ++j) {
            const double dx = xs[j] - x, dy = ys[j] - y;
            const double p = power.at_sq(dx * dx + dy * dy);
            ASSERT_LE(lo[j], p * (1.0 + 1e-15)) << "H = " << altitude << ", box " << box << ", UAV " << j;
            ASSERT_GE(hi[j], p * (1.0 - 1e-15)) << "H = " << altitude << ", box " << box << ", UAV " << j;
            ASSERT_LE(hi[j], 1.02 * power.at_sq(std::pow(std::max({x0 - xs[j], xs[j] - x1, 0.0}), 2) +
                                                std::pow(std::max({y0 - ys[j], ys[j] - y1, 0.0}), 2)) +
                                 1e-300)
                << "the envelope is at most a bin looser than the table";
          }
        }
      }
    }
  }
}

TEST(ApproximateInterference, EveryUsersInterferenceIsWithinTheToleranceOfTheExactSum) {
  const Scene s = make_scene();
  ASSERT_GT(served_count(s), 4000);
  for (const RadioParams& base : {RadioParams{}, low_noise(), dense_urban()}) {
    for (double epsilon : {0.01, 0.05, 0.2}) {
      const RadioParams radio = with_tolerance(base, epsilon);
      const ReceivedPowerTable power(radio, s.fleet.altitude_m);
      const Exact exact = exact_sums(s, radio, power);
      ApproximateInterference approximate;
      UserQos qos;
      std::vector<double> interference;
      approximate.compute(s.users, s.state, s.association, radio, power, qos, 1, &interference);
      double worst = 0.0;
      int differ = 0;
      for (int k = 0; k < s.users.size(); ++k) {
        if (s.association.serving_uav[static_cast<std::size_t>(k)] < 0) continue;
        const double want = exact.interference_mw[static_cast<std::size_t>(k)];
        const double got = interference[static_cast<std::size_t>(k)];
        EXPECT_LE(std::abs(got - want), epsilon * want + rounding_slack(want, exact.signal_mw[static_cast<std::size_t>(k)]))
            << "user " << k << ", ε = " << epsilon << ", noise " << radio.noise_dbm << " dBm";
        if (want > 0.0) worst = std::max(worst, std::abs(got - want) / want);
        if (got != want) ++differ;
      }
      // The approximation did replace terms (the test cannot pass by summing exactly).
      EXPECT_GT(differ, served_count(s) / 4) << "ε = " << epsilon;
      std::printf("ε = %.2f, noise %.1f dBm, δ = %.1f: max |I' − I|/I = %.3g (bound %.2f)\n", epsilon,
                  radio.noise_dbm, radio.pathloss_exponent, worst, epsilon);
    }
  }
}

TEST(ApproximateInterference, EveryUsersRateIsWithinTheStatedRelativeErrorOfTheExactSum) {
  const Scene s = make_scene();
  for (const RadioParams& base : {RadioParams{}, low_noise(), dense_urban()}) {
    const ReceivedPowerTable exact_power(base, s.fleet.altitude_m);
    UserQos exact;
    compute_rates(s.users, s.state, s.association, base, exact_power, exact);
    for (double epsilon : {0.01, 0.05, 0.2}) {
      const RadioParams radio = with_tolerance(base, epsilon);
      const ReceivedPowerTable power(radio, s.fleet.altitude_m);
      UserQos qos;
      compute_rates(s.users, s.state, s.association, radio, power, qos);
      const double up = epsilon / (1.0 - epsilon);  // the stated bound
      const double down = epsilon / (1.0 + epsilon);
      const double sinr_db_bound = 10.0 * std::log10(1.0 / (1.0 - epsilon));
      double worst = 0.0, worst_db = 0.0;
      int flips = 0;
      for (int k = 0; k < s.users.size(); ++k) {
        const auto u = static_cast<std::size_t>(k);
        if (s.association.serving_uav[u] < 0) {
          EXPECT_EQ(qos.rate_mbps[u], 0.0);
          EXPECT_TRUE(std::isinf(qos.sinr_db[u]) && qos.sinr_db[u] < 0.0);
          continue;
        }
        const double want = exact.rate_mbps[u], got = qos.rate_mbps[u];
        ASSERT_GT(want, 0.0);
        EXPECT_LE(got, want * (1.0 + up) * (1.0 + 1e-12)) << "user " << k << ", ε = " << epsilon;
        EXPECT_GE(got, want * (1.0 - down) * (1.0 - 1e-12)) << "user " << k << ", ε = " << epsilon;
        EXPECT_LE(std::abs(qos.sinr_db[u] - exact.sinr_db[u]), sinr_db_bound + 1e-9) << "user " << k;
        worst = std::max(worst, std::abs(got - want) / want);
        worst_db = std::max(worst_db, std::abs(qos.sinr_db[u] - exact.sinr_db[u]));
        if (qos.satisfied[u] != exact.satisfied[u]) ++flips;
      }
      std::printf("ε = %.2f, noise %.1f dBm, δ = %.1f: max |C' − C|/C = %.3g (bound %.3g), max |ΔSINR| = %.3g dB, "
                  "%d of %d satisfaction flags flipped\n",
                  epsilon, radio.noise_dbm, radio.pathloss_exponent, worst, up, worst_db, flips, served_count(s));
    }
  }
}

TEST(ApproximateInterference, MostPairsAreEstimatedAndTheCountersAddUpToTheExactSumsPairs) {
  const Scene s = make_scene();
  const std::int64_t pairs = all_pairs(s);
  double previous = 0.0;
  for (double epsilon : {0.01, 0.05, 0.2}) {
    const RadioParams radio = with_tolerance(RadioParams{}, epsilon);
    const ReceivedPowerTable power(radio, s.fleet.altitude_m);
    ApproximateInterference approximate;
    UserQos qos;
    approximate.compute(s.users, s.state, s.association, radio, power, qos, 1);
    const InterferenceStats& st = approximate.stats();
    EXPECT_EQ(st.exact_pairs + st.estimated_pairs, pairs) << "ε = " << epsilon;
    const double estimated = static_cast<double>(st.estimated_pairs) / static_cast<double>(pairs);
    EXPECT_GE(estimated, previous) << "a larger tolerance estimates no fewer pairs";
    // A sparse crowd (5,000 users over 9 km², leaves of up to 16 users) still has most of its terms
    // estimated once ε allows it.
    EXPECT_GT(estimated, epsilon < 0.02 ? 0.1 : (epsilon < 0.1 ? 0.3 : 0.5)) << "ε = " << epsilon;
    EXPECT_LT(st.bound_tests, pairs) << "ε = " << epsilon;
    EXPECT_GT(st.leaves, 0);
    previous = estimated;
    std::printf("ε = %.2f: %.1f %% of %lld pairs estimated, %lld exact, %lld bound tests, %lld cells\n", epsilon,
                100.0 * estimated, static_cast<long long>(pairs), static_cast<long long>(st.exact_pairs),
                static_cast<long long>(st.bound_tests), static_cast<long long>(st.cells));
  }
}

TEST(ApproximateInterference, ZeroToleranceIsBitIdenticalToTheExactPathAndLeavesTheApproximationUntouched) {
  const Scene s = make_scene();
  for (const RadioParams& radio : {RadioParams{}, low_noise()}) {
    ASSERT_EQ(radio.interference_tolerance, 0.0);  // off by default
    const ReceivedPowerTable power(radio, s.fleet.altitude_m);
    UserQos plain, with_buffers;
    compute_rates(s.users, s.state, s.association, radio, power, plain, 1);
    ApproximateInterference approximate;
    compute_rates(s.users, s.state, s.association, radio, power, with_buffers, 2, &approximate);
    EXPECT_TRUE(same_qos(plain, with_buffers));
    EXPECT_EQ(approximate.stats().exact_pairs + approximate.stats().estimated_pairs + approximate.stats().cells, 0);
    // And it is the documented exact sum, bit for bit.
    const Exact exact = exact_sums(s, radio, power);
    const double noise_mw = dbm_to_mw(radio.noise_dbm);
    for (int k = 0; k < s.users.size(); ++k) {
      const auto u = static_cast<std::size_t>(k);
      if (s.association.serving_uav[u] < 0) continue;
      const double sinr = exact.signal_mw[u] / (noise_mw + exact.interference_mw[u]);
      ASSERT_EQ(plain.sinr_db[u], 10.0 * std::log10(sinr)) << "user " << k;
      ASSERT_EQ(plain.rate_mbps[u], shannon_rate_mbps(sinr, radio.bandwidth_hz)) << "user " << k;
    }
  }
}

TEST(ApproximateInterference, ResultsAreBitIdenticalForOneTwoAndThreeThreads) {
  const Scene s = make_scene(12000, 300, 77);
  for (double epsilon : {0.01, 0.2}) {
    const RadioParams radio = with_tolerance(RadioParams{}, epsilon);
    const ReceivedPowerTable power(radio, s.fleet.altitude_m);
    ApproximateInterference approximate;  // reused: its buffers must not carry anything over
    UserQos one, two, three, again;
    std::vector<double> i1, i2, i3;
    approximate.compute(s.users, s.state, s.association, radio, power, one, 1, &i1);
    const InterferenceStats first = approximate.stats();
    approximate.compute(s.users, s.state, s.association, radio, power, two, 2, &i2);
    approximate.compute(s.users, s.state, s.association, radio, power, three, 3, &i3);
    compute_rates(s.users, s.state, s.association, radio, power, again, 2);  // a fresh one, through the dispatch
    EXPECT_TRUE(same_qos(one, two));
    EXPECT_TRUE(same_qos(one, three));
    EXPECT_TRUE(same_qos(one, again));
    EXPECT_TRUE(same_bits(i1, i2));
    EXPECT_TRUE(same_bits(i1, i3));
    EXPECT_EQ(approximate.stats().estimated_pairs, first.estimated_pairs);
    EXPECT_EQ(approximate.stats().bound_tests, first.bound_tests);
  }
}

TEST(ApproximateInterference, AUserAloneWithItsServerIsUnchanged) {
  // One UAV alone on channel 3, two others on channel 0 far and near: the user of channel 3 has no
  // interference whatever ε; its rate is the exact one bit for bit.
  SwarmState state = make_state({{0, 0}, {150, 0}, {3000, 0}});
  state.channels = {3, 0, 0};
  const Users users = make_users({{30, 40, P, 10}, {2990, 10, R, 10}});  // premium: any channel
  FleetParams fleet;
  Association association;
  associate(users, state, fleet, association);
  ASSERT_EQ(association.serving_uav[0], 0);
  ASSERT_EQ(association.serving_uav[1], 2);
  const ReceivedPowerTable exact_power(RadioParams{}, fleet.altitude_m);
  UserQos exact;
  compute_rates(users, state, association, RadioParams{}, exact_power, exact);
  for (double epsilon : {0.01, 0.2}) {
    const RadioParams radio = with_tolerance(RadioParams{}, epsilon);
    const ReceivedPowerTable power(radio, fleet.altitude_m);
    UserQos qos;
    std::vector<double> interference;
    ApproximateInterference approximate;
    approximate.compute(users, state, association, radio, power, qos, 1, &interference);
    EXPECT_EQ(interference[0], 0.0);
    EXPECT_EQ(qos.sinr_db[0], exact.sinr_db[0]);
    EXPECT_EQ(qos.rate_mbps[0], exact.rate_mbps[0]);
    const double snr = power.at_sq(50.0 * 50.0) / dbm_to_mw(radio.noise_dbm);
    EXPECT_EQ(qos.rate_mbps[0], shannon_rate_mbps(snr, radio.bandwidth_hz));
    // The other user's single interferer, 2.8 km away, is within ε of its exact term.
    EXPECT_LE(std::abs(qos.rate_mbps[1] - exact.rate_mbps[1]), epsilon / (1.0 - epsilon) * exact.rate_mbps[1]);
  }
}

TEST(ApproximateInterference, ARadioWhosePowerGrowsWithDistanceIsRefusedNamingTheKey) {
  RadioParams radio;
  radio.eta_los_db = 60.0;  // η_LoS > η_NLoS: losing line of sight would raise the power
  radio.eta_nlos_db = 0.0;
  const ReceivedPowerTable exact_only(radio, 100.0);  // fine for the exact sum
  EXPECT_FALSE(exact_only.non_increasing_in_distance());
  EXPECT_TRUE(ReceivedPowerTable(RadioParams{}, 100.0).non_increasing_in_distance());
  EXPECT_TRUE(ReceivedPowerTable(low_noise(), 100.0).non_increasing_in_distance());
  EXPECT_TRUE(ReceivedPowerTable(dense_urban(), 100.0).non_increasing_in_distance());
  radio.interference_tolerance = 0.05;
  auto names_the_key = [](auto&& make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find("radio.interference_tolerance") != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(names_the_key([&] { (void)ReceivedPowerTable(radio, 100.0); }));
  // A table built for the exact sum, handed to the approximation: refused as well.
  const Scene s = make_scene(200, 10);
  EXPECT_TRUE(names_the_key([&] {
    UserQos qos;
    compute_rates(s.users, s.state, s.association, radio, exact_only, qos);
  }));
  // The swarm refuses it at construction, before any step.
  SwarmParams params;
  params.radio = radio;
  EXPECT_TRUE(names_the_key([&] { Swarm swarm(params, s.state); }));
}

TEST(ApproximateInterference, ValidateRefusesAToleranceOutsideZeroToPointTwo) {
  for (double bad : {-0.01, 0.21, 1.0, std::nan("")}) {
    RadioParams radio;
    radio.interference_tolerance = bad;
    try {
      radio.validate();
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("radio.interference_tolerance"), std::string::npos) << e.what();
    }
  }
  for (double good : {0.0, 0.05, 0.2}) EXPECT_NO_THROW(with_tolerance(RadioParams{}, good).validate());
}

TEST(ApproximateInterference, ASwarmStepWithTheToleranceOnReportsItsCounters) {
  const Scene s = make_scene(3000, 60);
  SwarmParams params;
  params.fleet.capacity = 200;
  params.radio.interference_tolerance = 0.05;
  Swarm swarm(params, s.state);
  swarm.evaluate(s.users, 0.0);
  const InterferenceStats& st = swarm.interference_stats();
  EXPECT_GT(st.estimated_pairs, 0);
  EXPECT_GT(st.exact_pairs, 0);
  swarm.advance(0.1);
  SwarmParams exact_params = params;
  exact_params.radio.interference_tolerance = 0.0;
  Swarm exact(exact_params, s.state);
  exact.evaluate(s.users, 0.0);
  EXPECT_EQ(exact.interference_stats().estimated_pairs + exact.interference_stats().exact_pairs, 0);
  // Association does not change; rates do, within the bound.
  EXPECT_EQ(swarm.association().serving_uav, exact.association().serving_uav);
}

}  // namespace
}  // namespace uav
