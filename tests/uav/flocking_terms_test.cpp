#include "uav/flocking_terms.h"

#include "frozen_step.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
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

// The lattice and consensus as the equations read, one ordered pair at a time: every alive j ≠ i within
// r in increasing j (flocking_terms.cpp computes each pair's square roots and cosine once and sums the
// same terms in the same order).
void reference_lattice(const ControlView& view, const ControlParams& control, bool own_load, Eigen::Matrix2Xd& f_out,
                       Eigen::Matrix2Xd& g_out) {
  const SwarmState& s = view.state;
  const int m = s.size();
  const double eps = control.epsilon, r = view.fleet.comm_range_m;
  const double r_sigma = sigma_norm(r, eps), d_sigma = sigma_norm(view.fleet.min_separation_m, eps);
  f_out = g_out = Eigen::Matrix2Xd::Zero(2, m);
  for (int i = 0; i < m; ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector2d f = Eigen::Vector2d::Zero(), g = Eigen::Vector2d::Zero();
    for (int j = 0; j < m; ++j) {
      if (j == i || !s.alive[static_cast<std::size_t>(j)]) continue;
      const Eigen::Vector2d z = s.positions_m.col(j) - s.positions_m.col(i);
      if (z.squaredNorm() >= r * r) continue;
      const double z_sigma = sigma_norm(z, eps);
      const int load_of = own_load ? i : j;
      const double weight = phi_alpha(z_sigma, d_sigma, r_sigma, control) +
                            over_capacity_ramp(view.association.candidates[static_cast<std::size_t>(load_of)],
                                               view.fleet.capacity, control);
      f += weight * sigma_gradient(z, eps);
      const double distance = std::sqrt(z.squaredNorm());
      if (control.separation_barrier_mps2 > 0.0 && distance < view.fleet.min_separation_m) {
        const Eigen::Vector2d unit = distance > 1e-9 ? Eigen::Vector2d(z / distance) : Eigen::Vector2d(j > i ? 1.0 : -1.0, 0.0);
        f -= control.separation_barrier_mps2 * (view.fleet.min_separation_m / std::max(distance, 1e-3) - 1.0) * unit;
      }
      g += bump(z_sigma / r_sigma, control.bump_h) * (s.velocities_mps.col(j) - s.velocities_mps.col(i));
    }
    f_out.col(i) = f;
    g_out.col(i) = g;
  }
}

TEST(Lattice, EachUavsTermsAreTheOrderedPairScanInIncreasingNeighbourIndexBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(0.0, 900.0), speed(-12.0, 12.0);
  std::uniform_int_distribution<int> load(0, 200);
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int m = 150;
    Eigen::Matrix2Xd p(2, m);
    for (int i = 0; i < m; ++i) p.col(i) = Eigen::Vector2d(coordinate(rng), trial % 2 ? 0.25 * coordinate(rng) : coordinate(rng));
    p.col(7) = p.col(3);  // coincident
    p.col(40) = p.col(41) + Eigen::Vector2d(1e-12, 0.0);
    Frozen f = no_users(SwarmState::at_rest(p));
    for (int i = 0; i < m; ++i) {
      f.state.velocities_mps.col(i) = Eigen::Vector2d(speed(rng), speed(rng));
      f.association.candidates[static_cast<std::size_t>(i)] = load(rng);
      if (i % 17 == 5) f.state.alive[static_cast<std::size_t>(i)] = 0;
    }
    SwarmParams params;
    params.fleet.capacity = 80;
    params.control.separation_barrier_mps2 = trial < 4 ? 2.0 : 0.0;
    const bool own_load = trial % 3 != 2;
    const ControlView view{0.0, 0.0, f.users, f.state, f.association, f.qos, params.fleet, params.dynamics, params.radio, 1};
    ControlTerms got;
    got.reset(m);
    lattice_and_consensus(view, params.control,
                          {true, own_load ? OverCapacityReading::own_equation : OverCapacityReading::neighbour_text}, got);
    Eigen::Matrix2Xd want_f, want_g;
    reference_lattice(view, params.control, own_load, want_f, want_g);
    for (int i = 0; i < m; ++i)
      for (int axis = 0; axis < 2; ++axis) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got.lattice(axis, i)), std::bit_cast<std::uint64_t>(want_f(axis, i)))
            << "UAV " << i << " axis " << axis;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got.consensus(axis, i)), std::bit_cast<std::uint64_t>(want_g(axis, i)))
            << "UAV " << i << " axis " << axis;
      }
    EXPECT_GT(want_f.norm(), 1.0);
  }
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
