#include "uav/controller.h"
#include "uav/controller_registry.h"
#include "uav/flocking_terms.h"
#include "uav/swarm.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace uav {
namespace {

using namespace testing;

TEST(SigmaNorm, GradientMatchesCentralFiniteDifferences) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coord(-300.0, 300.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d z(coord(rng), coord(rng));
    const double h = 1e-5;
    Eigen::Vector2d numeric;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Vector2d dz = Eigen::Vector2d::Zero();
      dz[axis] = h;
      numeric[axis] = (sigma_norm(z + dz, 0.1) - sigma_norm(z - dz, 0.1)) / (2 * h);
    }
    EXPECT_NEAR((sigma_gradient(z, 0.1) - numeric).norm(), 0.0, 1e-6);
  }
}

TEST(SigmaNorm, IsZeroAtZeroAndMatchesTheScalarForm) {
  EXPECT_EQ(sigma_norm(Eigen::Vector2d::Zero(), 0.1), 0.0);
  EXPECT_DOUBLE_EQ(sigma_norm(Eigen::Vector2d(30, 40), 0.1), sigma_norm(50.0, 0.1));
  EXPECT_NEAR(sigma_norm(100.0, 0.1), (std::sqrt(1001.0) - 1.0) / 0.1, 1e-12);
}

TEST(Phi, IsZeroAtZeroForEqualAndUnequalGains) {
  EXPECT_NEAR(phi(0.0, 5.0, 5.0), 0.0, 1e-15);
  EXPECT_NEAR(phi(0.0, 2.0, 7.0), 0.0, 1e-14);  // c = |a−b|/sqrt(4ab) makes φ(0) = 0 for any a ≤ b
  EXPECT_LT(phi(-10.0, 5.0, 5.0), 0.0);        // repulsive below d
  EXPECT_GT(phi(10.0, 5.0, 5.0), 0.0);         // attractive above d
  EXPECT_NEAR(phi(1e9, 2.0, 7.0), 2.0, 1e-6);   // attraction saturates at a
  EXPECT_NEAR(phi(-1e9, 2.0, 7.0), -7.0, 1e-6); // repulsion at −b
}

TEST(Bump, IsContinuousAndOneThenHalfThenZero) {
  const double h = 0.2;
  EXPECT_EQ(bump(0.0, h), 1.0);
  EXPECT_NEAR(bump(h - 1e-12, h) - bump(h + 1e-12, h), 0.0, 1e-9);
  EXPECT_NEAR(bump(1.0 - 1e-12, h), 0.0, 1e-9);
  EXPECT_EQ(bump(1.0 + 1e-12, h), 0.0);
  EXPECT_NEAR(bump(0.6, h), 0.5, 1e-12);  // the midpoint of [h, 1]
  double previous = 1.0;
  for (double z = 0.0; z <= 1.0; z += 0.001) {
    EXPECT_LE(bump(z, h), previous + 1e-12);
    EXPECT_LE(std::abs(bump(z, h) - previous), 0.01);  // no jumps
    previous = bump(z, h);
  }
}

TEST(PhiAlpha, VanishesAtTheDesiredSeparation) {
  const ControlParams control;
  const double d_sigma = sigma_norm(100.0, control.epsilon);
  const double r_sigma = sigma_norm(300.0, control.epsilon);
  EXPECT_NEAR(phi_alpha(d_sigma, d_sigma, r_sigma, control), 0.0, 1e-14);
  EXPECT_LT(phi_alpha(sigma_norm(80.0, 0.1), d_sigma, r_sigma, control), 0.0);
  EXPECT_GT(phi_alpha(sigma_norm(150.0, 0.1), d_sigma, r_sigma, control), 0.0);
  EXPECT_EQ(phi_alpha(r_sigma * 1.01, d_sigma, r_sigma, control), 0.0);
}

struct Frozen {
  Users users;
  SwarmState state;
  Association association;
  UserQos qos;
};

// The control input of the controller `params.control.mode` names, made by its registered factory as the
// swarm makes it, for the frozen state `f`.
ControlTerms controls_of(const Frozen& f, const SwarmParams& params = {}) {
  const std::unique_ptr<Controller> controller = make_controller(params, f.state.size());
  const ControlView view{0.0, 0.0, f.users, f.state, f.association, f.qos, params.fleet, params.dynamics, params.radio, 1};
  ControlTerms terms;
  terms.reset(f.state.size());
  std::vector<ChannelSwitch> switches;
  controller->choose_channels(view, switches);
  controller->control(view, terms);
  return terms;
}

Frozen no_users(SwarmState state) {
  Frozen f;
  f.state = std::move(state);
  f.association.candidates.assign(static_cast<std::size_t>(f.state.size()), 0);
  f.association.served.assign(static_cast<std::size_t>(f.state.size()), 0);
  return f;
}

TEST(Lattice, PairForcesAreEqualAndOpposite) {
  for (double separation : {50.0, 100.0, 180.0, 290.0}) {
    const ControlTerms t = controls_of(no_users(make_state({{10, 20}, {10 + separation * 0.6, 20 + separation * 0.8}})));
    EXPECT_NEAR((t.lattice.col(0) + t.lattice.col(1)).norm(), 0.0, 1e-12) << separation;
  }
}

TEST(Lattice, RepelsBelowDAttractsBetweenDAndRIgnoresBeyondR) {
  auto pull_on_first = [](double separation) {
    return controls_of(no_users(make_state({{0, 0}, {separation, 0}}))).lattice(0, 0);
  };
  EXPECT_LT(pull_on_first(60.0), 0.0);
  EXPECT_NEAR(pull_on_first(100.0), 0.0, 1e-12);
  EXPECT_GT(pull_on_first(150.0), 0.0);
  EXPECT_EQ(pull_on_first(310.0), 0.0);
}

TEST(Lattice, ASeparateLatticeRangeIgnoresNeighboursBeyondIt) {
  SwarmParams control;
  control.control.lattice_range_m = 120.0;
  const Frozen f = no_users(make_state({{0, 0}, {150, 0}}));
  EXPECT_EQ(controls_of(f, control).lattice.norm(), 0.0);  // 150 m > 120 m: not a neighbour any more
  EXPECT_GT(controls_of(f).lattice(0, 0), 0.0);          // within r = 300 m it attracts
}

TEST(Consensus, ConservesTotalMomentum) {
  SwarmState state = make_state({{0, 0}, {120, 0}, {60, 90}, {200, 50}, {-80, 40}});
  std::mt19937_64 rng(3);
  std::normal_distribution<double> v(0.0, 3.0);
  for (int i = 0; i < state.size(); ++i) state.velocities_mps.col(i) = Eigen::Vector2d(v(rng), v(rng));
  const ControlTerms t = controls_of(no_users(state));
  EXPECT_NEAR(t.consensus.rowwise().sum().norm(), 0.0, 1e-12);
  EXPECT_GT(t.consensus.norm(), 0.1);  // and it does act
}

// o(e) = a·(1 − α_0(‖e‖_σ/‖N^max‖_σ)) with N^max = 80, ε = 0.1, a = 5: ‖z‖_σ = (sqrt(1 + 0.1z²) − 1)/0.1,
// α_0(x) = ½(1 + cos πx) on [0, 1].
TEST(OverCapacityRamp, MatchesTheClosedFormAt0_10_40_80ExcessUsers) {
  const ControlParams control;
  auto sigma = [](double x) { return (std::sqrt(1.0 + 0.1 * x * x) - 1.0) / 0.1; };
  auto expected = [&](double excess) {
    const double ratio = std::min(sigma(excess) / sigma(80.0), 1.0);
    return 5.0 * (1.0 - 0.5 * (1.0 + std::cos(M_PI * ratio)));
  };
  EXPECT_EQ(over_capacity_ramp(80, 80, control), 0.0);   // at capacity: nothing
  EXPECT_EQ(over_capacity_ramp(30, 80, control), 0.0);   // below it: nothing
  EXPECT_NEAR(over_capacity_ramp(90, 80, control), expected(10), 1e-12);
  EXPECT_NEAR(over_capacity_ramp(90, 80, control), 0.1111, 1e-4);    // ratio 23.166/243.18 = 0.0953
  EXPECT_NEAR(over_capacity_ramp(120, 80, control), expected(40), 1e-12);
  EXPECT_NEAR(over_capacity_ramp(120, 80, control), 2.348, 1e-3);    // ratio 116.89/243.18 = 0.4807
  EXPECT_NEAR(over_capacity_ramp(160, 80, control), 5.0, 1e-12);     // e = N^max: the full gain a
  EXPECT_NEAR(over_capacity_ramp(400, 80, control), 5.0, 1e-12);     // and no more beyond
}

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

TEST(RepulsionDeficit, IsTheRelativeShortfallAndZeroAtOrAboveTarget) {
  EXPECT_DOUBLE_EQ(repulsion_deficit(0.0, 100.0), 1.0);
  EXPECT_DOUBLE_EQ(repulsion_deficit(25.0, 100.0), 0.75);
  EXPECT_EQ(repulsion_deficit(100.0, 100.0), 0.0);
  EXPECT_EQ(repulsion_deficit(150.0, 100.0), 0.0);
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

TEST(Incentive, ConstantAttractionWeighsPremiumOneAndAHalfTimesRegular) {
  SwarmParams control;
  control.qos.attraction = AttractionWeight::constant;
  const ControlTerms t = controls_of(one_uav_two_users(60.0), control);
  // Both users 100 m away: σ_ε has the same magnitude, so the pull's components are c2(P) and c2(R).
  EXPECT_NEAR(t.incentive(0, 0) / t.incentive(1, 0), 1.5, 1e-12);
  EXPECT_GT(t.incentive(1, 0), 0.0);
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

TEST(Control, StaticModeNeverMoves) {
  SwarmParams control;
  control.control.mode = "static";
  const ControlTerms t = controls_of(one_uav_two_users(10.0), control);
  EXPECT_EQ(t.total.norm(), 0.0);
}

TEST(Control, FailedUavsGetNoInput) {
  Frozen f = no_users(make_state({{0, 0}, {50, 0}}));
  f.state.alive[1] = 0;
  const ControlTerms t = controls_of(f);
  EXPECT_EQ(t.total.col(1).norm(), 0.0);
  EXPECT_EQ(t.total.col(0).norm(), 0.0);  // its only neighbour is gone
}

TEST(ControlParams, RefusesBadValuesNamingTheParameter) {
  ControlParams p;
  p.epsilon = -0.1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.epsilon"), std::string::npos);
  }
  EXPECT_THROW(parse_reading("literal"), std::invalid_argument);
  EXPECT_EQ(parse_reading("robust"), Reading::robust);
  QosParams q;
  q.beta = 0.5;  // α_0(C/(βρ)) would stop pulling below target
  EXPECT_THROW(q.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace uav
