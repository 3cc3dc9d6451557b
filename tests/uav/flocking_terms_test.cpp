#include "uav/flocking_terms.h"

#include "frozen_step.h"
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

}  // namespace
}  // namespace uav
