#include "uav/controllers/qos.h"

#include "frozen_step.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uav {
namespace {

using namespace testing;

TEST(OverCapacity, EquationReadingMovesTheOverloadedUavTowardItsNeighbours) {
  Frozen f = no_users(make_state({{0, 0}, {100, 0}}));  // at d: the lattice alone is neutral
  f.association.candidates = {0, 120};                  // UAV 1: 40 users over N^max = 80
  const ControlTerms t = controls_of(f);                // the paper's reading: o(e_i), the UAV's own |M_i|
  const double ramp = over_capacity_ramp(120, 80, ControlParams{});
  const double toward = sigma_gradient(Eigen::Vector2d(100, 0), 0.1).x();
  EXPECT_NEAR(t.lattice(0, 1), -ramp * toward, 1e-12);  // the overloaded UAV 1 moves toward UAV 0
  EXPECT_NEAR(t.lattice(0, 0), 0.0, 1e-12);             // UAV 0 stays
}

TEST(OverCapacity, TextReadingPullsTowardAnOverloadedNeighbour) {
  Frozen f = no_users(make_state({{0, 0}, {100, 0}}));
  f.association.candidates = {0, 120};
  SwarmParams text;
  text.qos.over_capacity = OverCapacityReading::neighbour_text;
  const ControlTerms t = controls_of(f, text);
  const double ramp = over_capacity_ramp(120, 80, text.control);
  EXPECT_NEAR(t.lattice(0, 0), ramp * sigma_gradient(Eigen::Vector2d(100, 0), 0.1).x(), 1e-12);  // UAV 0 approaches
  EXPECT_NEAR(t.lattice(0, 1), 0.0, 1e-12);  // UAV 1 is not pulled toward the idle UAV 0
}

// α_0(C/(βρ))·φ(ρ − C) with a = b = 5 (φ(z) = 5z/sqrt(1 + z²)), β = 1.5.
TEST(AttractionFactor, IsPhiOfRhoAtZeroZeroAtRhoRepulsiveBelowBetaRhoAndZeroFromBetaRho) {
  const ControlParams control;
  const double rho = 60.0;
  EXPECT_NEAR(attraction_factor(0.0, rho, 1.5, control), 5.0 * rho / std::sqrt(1.0 + rho * rho), 1e-12);  // α_0(0) = 1
  EXPECT_NEAR(attraction_factor(rho, rho, 1.5, control), 0.0, 1e-12);  // φ(0) = 0: a user at target stops pulling
  EXPECT_NEAR(attraction_factor(1.5 * rho, rho, 1.5, control), 0.0, 1e-12);  // α_0(1) = 0
  EXPECT_EQ(attraction_factor(2.0 * rho, rho, 1.5, control), 0.0);            // beyond βρ: nothing
  // Half way to target: α_0(1/3) = ½(1 + cos(π/3)) = 0.75, φ(30) = 5·30/sqrt(901).
  EXPECT_NEAR(attraction_factor(30.0, rho, 1.5, control), 0.75 * 150.0 / std::sqrt(901.0), 1e-12);
  // Between ρ and βρ: α_0(1.2/1.5) = ½(1 + cos(0.8π)), φ(−12) = −60/sqrt(145): pushes away.
  EXPECT_NEAR(attraction_factor(72.0, rho, 1.5, control), 0.5 * (1.0 + std::cos(0.8 * M_PI)) * -60.0 / std::sqrt(145.0), 1e-12);
  EXPECT_LT(attraction_factor(72.0, rho, 1.5, control), 0.0);
}

Frozen one_uav_two_users(double rate_mbps) {
  Frozen f;
  f.users = make_users({{100, 0, P, 50}, {0, 100, R, 50}});
  f.state = make_state({{0, 0}});
  f.association.serving_uav = {0, 0};
  f.association.nearest_uav = {0, 0};
  f.association.candidates = {2};
  f.association.served = {2};
  f.qos.rate_mbps = {rate_mbps, rate_mbps};
  const auto satisfied = static_cast<std::uint8_t>(rate_mbps >= 50.0);
  f.qos.satisfied = {satisfied, satisfied};
  return f;
}

TEST(RepulsionDeficit, IsTheRelativeShortfallAndZeroAtOrAboveTarget) {
  EXPECT_DOUBLE_EQ(repulsion_deficit(0.0, 100.0), 1.0);
  EXPECT_DOUBLE_EQ(repulsion_deficit(25.0, 100.0), 0.75);
  EXPECT_EQ(repulsion_deficit(100.0, 100.0), 0.0);
  EXPECT_EQ(repulsion_deficit(150.0, 100.0), 0.0);
}

TEST(Incentive, PaperAttractionIsC2TimesTheQosFactorTimesTheSigmaGradient) {
  const SwarmParams control;  // the paper: c2·α_0(C/(βρ))·φ(ρ − C)·σ_ε(q_m − q_i), summed
  const ControlTerms t = controls_of(one_uav_two_users(20.0), control);
  const double factor = attraction_factor(20.0, 50.0, control.qos.beta, control.control);
  const double gradient = sigma_gradient(Eigen::Vector2d(100, 0), 0.1).x();
  EXPECT_NEAR(t.incentive(0, 0), 1.5 * 4.0 * factor * gradient, 1e-12);  // premium: c2 = 1.5 · 4
  EXPECT_NEAR(t.incentive(1, 0), 4.0 * factor * gradient, 1e-12);        // regular: c2 = 4
  // Users served at βρ or more no longer pull: the UAV is free to go.
  EXPECT_EQ(controls_of(one_uav_two_users(80.0), control).incentive.norm(), 0.0);
}

// One regular user at (150, 0) served by UAV 1 at (200, 0) at 20 of 100 Mbps; UAV 0 at (0, 0).
Frozen held_back_user() {
  Frozen f;
  f.users = make_users({{150, 0, R, 100}});
  f.state = make_state({{0, 0}, {200, 0}});
  f.association.serving_uav = {1};
  f.association.nearest_uav = {1};
  f.association.candidates = {0, 1};
  f.association.served = {0, 1};
  f.qos.rate_mbps = {20};
  f.qos.satisfied = {0};
  return f;
}

TEST(Incentive, ConstantAttractionWeighsPremiumOneAndAHalfTimesRegular) {
  SwarmParams control;
  control.qos.attraction = AttractionWeight::constant;
  const ControlTerms t = controls_of(one_uav_two_users(60.0), control);
  // Both users 100 m away: σ_ε has the same magnitude, so the pull's components are c2(P) and c2(R).
  EXPECT_NEAR(t.incentive(0, 0) / t.incentive(1, 0), 1.5, 1e-12);
  EXPECT_GT(t.incentive(1, 0), 0.0);
}

TEST(Incentive, PaperRepulsionIsC1TimesTheDeficitFromEveryUnconnectedUavInRange) {
  SwarmParams control;
  control.control.a = control.control.b = 1e-9;  // silence the lattice: only the incentive acts
  Frozen f = held_back_user();
  ControlTerms t = controls_of(f, control);
  // c1·((ρ − C)/ρ)^+·σ_ε(q_i − q_m) = 6 · 0.8 · σ_ε((−150, 0)).
  EXPECT_NEAR(t.incentive(0, 0), 6.0 * 0.8 * sigma_gradient(Eigen::Vector2d(-150, 0), 0.1).x(), 1e-12);
  f.state.channels = {1, 0};  // the paper's R_i does not look at channels
  t = controls_of(f, control);
  EXPECT_NEAR(t.incentive(0, 0), 6.0 * 0.8 * sigma_gradient(Eigen::Vector2d(-150, 0), 0.1).x(), 1e-12);
  f.state.positions_m.col(0) = Eigen::Vector2d(-200, 0);  // 350 m away: beyond r, out of R_i
  EXPECT_EQ(controls_of(f, control).incentive.col(0).norm(), 0.0);
}

TEST(Incentive, CoChannelRepulsionPushesOnlyUavsOnTheServingChannel) {
  SwarmParams control;
  control.control.a = control.control.b = 1e-9;
  control.qos.repulsion_set = RepulsionSet::co_channel;
  control.qos.repulsion = RepulsionWeight::constant;
  Frozen f = held_back_user();
  ControlTerms t = controls_of(f, control);
  EXPECT_NEAR(t.incentive(0, 0), 6.0 * sigma_gradient(Eigen::Vector2d(-150, 0), 0.1).x(), 1e-12);  // c1, constant
  f.state.channels = {1, 0};  // on another channel it holds nobody back
  t = controls_of(f, control);
  EXPECT_EQ(t.incentive(0, 0), 0.0);
}

TEST(Incentive, RepulsionSumsEveryHeldBackUsersTermOnEachUavAcrossChunksAndBins) {
  // 6,000 unserved users (three chunks of parallel.h's 2,048) spread in 2-D over several of the
  // repulsion's bins around three UAVs, below target by a deficit that varies per user: each UAV's
  // incentive is the sum, over the users within range of it, of c1·((ρ − C)/ρ)·σ_ε(q_i − x_k), both
  // components, and with mean weighting that sum over its count (the closed form, term by term).
  SwarmParams control;
  control.control.a = control.control.b = 1e-9;  // silence the lattice: only the incentive acts
  control.qos.seek_speed_mps = 0.0;              // nobody is served: no seek either
  Frozen f;
  f.state = make_state({{0, 0}, {250, 120}, {-180, 260}});
  const int n = 6000, m = 3;
  f.users.positions_m.resize(2, n);
  for (int k = 0; k < n; ++k) {
    const double angle = 2.399963 * k, radius = 420.0 * std::sqrt((k + 0.5) / n);  // a sunflower disc
    f.users.positions_m.col(k) = Eigen::Vector2d(40.0 + radius * std::cos(angle), 60.0 + radius * std::sin(angle));
    f.users.classes.push_back(k % 3 == 0 ? UserClass::premium : UserClass::regular);
    f.users.target_rate_mbps.push_back(10.0);
    f.qos.rate_mbps.push_back(0.1 * (k % 90));  // deficits 1.0 … 0.11
    f.qos.satisfied.push_back(0);
  }
  f.association.serving_uav.assign(n, -1);
  f.association.nearest_uav.assign(n, 0);
  f.association.candidates.assign(m, 0);
  f.association.served.assign(m, 0);
  const double range_sq = control.fleet.comm_range_m * control.fleet.comm_range_m -
                          control.fleet.altitude_m * control.fleet.altitude_m;
  Eigen::Matrix2Xd want = Eigen::Matrix2Xd::Zero(2, m);
  std::vector<int> count(m, 0);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector2d z = f.state.positions_m.col(i) - f.users.positions_m.col(k);
      if (z.squaredNorm() > range_sq) continue;
      want.col(i) += control.control.c1 * repulsion_deficit(f.qos.rate_mbps[k], 10.0) * sigma_gradient(z, 0.1);
      ++count[static_cast<std::size_t>(i)];
    }
  for (int i = 0; i < m; ++i) ASSERT_GT(count[static_cast<std::size_t>(i)], 1000) << i;  // each UAV pushed by many
  SwarmParams mean = control;
  mean.qos.user_terms = UserTermWeighting::mean;
  for (const int threads : {1, 2, 3}) {
    control.threads = mean.threads = threads;
    const ControlTerms sum_terms = controls_of(f, control), mean_terms = controls_of(f, mean);
    for (int i = 0; i < m; ++i)
      for (int axis = 0; axis < 2; ++axis) {
        const double scale = std::abs(want(axis, i)) + 1.0;
        EXPECT_NEAR(sum_terms.incentive(axis, i), want(axis, i), 1e-9 * scale) << "UAV " << i << " axis " << axis;
        EXPECT_NEAR(mean_terms.incentive(axis, i), want(axis, i) / count[static_cast<std::size_t>(i)], 1e-9 * scale)
            << "UAV " << i << " axis " << axis;
      }
  }
}

TEST(Incentive, MeanWeightingDividesTheUserSumsByTheirCount) {
  SwarmParams sum, mean;
  mean.qos.user_terms = UserTermWeighting::mean;
  const Frozen f = one_uav_two_users(20.0);
  EXPECT_NEAR((controls_of(f, mean).incentive - 0.5 * controls_of(f, sum).incentive).norm(), 0.0, 1e-12);
}

TEST(Seek, AnIdleUavFliesTowardTheNearestUnservedUserItCouldServe) {
  SwarmParams control;
  control.qos.seek_speed_mps = 12.0;
  control.qos.seek_gain_per_s = 1.0;
  Frozen f;
  f.users = make_users({{1000, 0, R, 10}, {0, 2000, R, 10}});
  f.state = make_state({{0, 0}});
  f.association.serving_uav = {-1, -1};
  f.association.nearest_uav = {0, 0};
  f.association.candidates = {0};
  f.association.served = {0};
  f.qos.rate_mbps = {0, 0};
  f.qos.satisfied = {0, 0};
  const ControlTerms t = controls_of(f, control);
  // At rest: k·(v_des − 0), v_des = 12·z/sqrt(|z|² + d²) toward the nearer user (1000, 0).
  EXPECT_NEAR(t.incentive(0, 0), 12.0 * 1000.0 / std::sqrt(1000.0 * 1000.0 + 100.0 * 100.0), 1e-12);
  EXPECT_NEAR(t.incentive(1, 0), 0.0, 1e-12);
  EXPECT_EQ(t.seeking, (std::vector<std::uint8_t>{1}));
  // A UAV on a private channel seeks premium users only: here there are none.
  f.state.channels = {1};
  EXPECT_EQ(controls_of(f, control).seeking, (std::vector<std::uint8_t>{0}));
  // The paper has no such term.
  f.state.channels = {0};
  EXPECT_EQ(controls_of(f).incentive.norm(), 0.0);
}

}  // namespace
}  // namespace uav

namespace uav {
namespace {

using namespace testing;

// control.anticipation_s: the user terms look where the users will be; the same frozen step with the two
// users predicted where the other one stands swaps the two attractions' directions exactly.
TEST(Anticipation, TheUserTermsAreEvaluatedAtThePredictedPositions) {
  const SwarmParams control;
  Frozen f = one_uav_two_users(20.0);
  const ControlTerms present = controls_of(f, control);
  f.users.predicted_positions_m = Eigen::Matrix2Xd(2, 2);
  f.users.predicted_positions_m << 0, 100,  //
      100, 0;                               // premium predicted at (0, 100), regular at (100, 0)
  f.users.prediction_horizon_s = 10.0;
  const ControlTerms ahead = controls_of(f, control);
  EXPECT_NEAR(ahead.incentive(0, 0), present.incentive(1, 0) * 1.0, 1e-12);  // the regular's pull, now along x
  EXPECT_NEAR(ahead.incentive(1, 0), present.incentive(0, 0) * 1.0, 1e-12);  // the premium's, now along y
}

TEST(Anticipation, AnIdleUavSeeksWhereItsUnservedUserWillBe) {
  SwarmParams robust;
  apply_reading(Reading::robust, robust);
  Frozen f;
  f.users = make_users({{1000, 0, R, 10}});
  f.state = make_state({{0, 0}});
  f.association.serving_uav = {-1};
  f.association.nearest_uav = {-1};
  f.association.candidates = {0};
  f.association.served = {0};
  f.qos.rate_mbps = {0.0};
  f.qos.satisfied = {0};
  f.users.predicted_positions_m = Eigen::Matrix2Xd(2, 1);
  f.users.predicted_positions_m << 0, 1000;  // the user will be north of the UAV, not east
  const ControlTerms t = controls_of(f, robust);
  EXPECT_TRUE(t.seeking[0]);
  EXPECT_NEAR(t.incentive(0, 0), 0.0, 1e-12);
  EXPECT_GT(t.incentive(1, 0), 0.0);
}

}  // namespace
}  // namespace uav
