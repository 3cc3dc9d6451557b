#include "uav/constraints.h"

#include "uav/dynamics.h"
#include "uav/failures.h"
#include "uav/metrics.h"

#include "packed_swarm.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <stdexcept>

namespace uav {
namespace {

using namespace testing;

constexpr double kStep_s = 0.1;  // the shipped scenarios' SUMO step

ConstraintParams both_on() {
  ConstraintParams p;
  p.hard_separation = true;
  p.keep_backhaul = true;
  return p;
}

ConstraintParams separation_only() {
  ConstraintParams p;
  p.keep_backhaul = false;
  return p;
}

using Nominal = std::function<Eigen::Matrix2Xd(const SwarmState&)>;

// One filtered step: the filter's input integrated as the swarm integrates it.
void filtered_step(ConstraintFilter& filter, const Nominal& nominal, const DynamicsParams& limits, SwarmState& state) {
  Eigen::Matrix2Xd corrected;
  filter.apply(state, nominal(state), kStep_s, limits, corrected);
  integrate(corrected, kStep_s, limits, state);
}

// Smallest distance between alive UAVs, over every pair.
double min_distance(const SwarmState& state) { return min_alive_separation_m(state); }

// Every UAV toward `goal` at up to v_max, as k-means flies to its targets (u = 2/s·(v_des − p)).
Nominal toward(const Eigen::Vector2d& goal, const DynamicsParams& limits) {
  return [=](const SwarmState& s) {
    Eigen::Matrix2Xd u(2, s.size());
    for (int i = 0; i < s.size(); ++i) {
      const Eigen::Vector2d to = goal - s.positions_m.col(i);
      const double dist = to.norm();
      const Eigen::Vector2d v_des =
          dist > 0 ? Eigen::Vector2d(to / dist * std::min({limits.max_speed_mps, std::sqrt(limits.max_accel_mps2 * dist), dist}))
                   : Eigen::Vector2d::Zero();
      u.col(i) = 2.0 * (v_des - s.velocities_mps.col(i));
    }
    return u;
  };
}

// ---- The bounds in closed form -------------------------------------------------------------------

TEST(BrakingBounds, AtRestClearanceAndSpanAreTheDistance) {
  const Eigen::Vector2d z(30.0, 40.0);
  EXPECT_DOUBLE_EQ(braking_clearance_m(z, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()), 50.0);
  EXPECT_DOUBLE_EQ(braking_span_m(z, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()), 50.0);
}

TEST(BrakingBounds, HeadOnClearanceIsTheDistanceLessBothBrakingDistances) {
  // i at x = 0 flying +x, j at x = 400 flying −x, both at v: each needs v²/(2a) to stop.
  const double v = 15.0, a = 5.0;
  const Eigen::Vector2d e_i = braking_vector_m(Eigen::Vector2d(v, 0), a);
  const Eigen::Vector2d e_j = braking_vector_m(Eigen::Vector2d(-v, 0), a);
  EXPECT_DOUBLE_EQ(e_i.x(), v * v / (2 * a));
  EXPECT_NEAR(braking_clearance_m(Eigen::Vector2d(-400, 0), e_i, e_j), 400.0 - 2 * v * v / (2 * a), 1e-12);
}

TEST(BrakingBounds, AChasersClearanceIsTheDistanceLessItsOwnBrakingDistance) {
  // Both fly +x at v, i 200 m behind j: the worst the bound admits is i braking while j has stopped.
  const double v = 10.0, a = 5.0;
  const Eigen::Vector2d e = braking_vector_m(Eigen::Vector2d(v, 0), a);
  EXPECT_NEAR(braking_clearance_m(Eigen::Vector2d(-200, 0), e, e), 200.0 - v * v / (2 * a), 1e-12);
}

TEST(BrakingBounds, ParallelFlightCostsNoClearance) {
  // Side by side, both +x: the braking paths never approach each other.
  const Eigen::Vector2d e = braking_vector_m(Eigen::Vector2d(15, 0), 5.0);
  EXPECT_NEAR(braking_clearance_m(Eigen::Vector2d(0, 120), e, e), 120.0, 1e-12);
}

TEST(BrakingBounds, CrossingBrakingPathsGiveANegativeClearance) {
  // i at (−10, 0) flying +x and j at (0, −10) flying +y at 15 m/s: both paths pass the origin.
  const Eigen::Vector2d e_i = braking_vector_m(Eigen::Vector2d(15, 0), 5.0);
  const Eigen::Vector2d e_j = braking_vector_m(Eigen::Vector2d(0, 15), 5.0);
  EXPECT_LT(braking_clearance_m(Eigen::Vector2d(-10, 10), e_i, e_j), 0.0);
}

TEST(BrakingBounds, AnOpeningPairsSpanIsTheDistancePlusBothBrakingDistances) {
  const double v = 6.0, a = 5.0;
  const Eigen::Vector2d e_i = braking_vector_m(Eigen::Vector2d(-v, 0), a);
  const Eigen::Vector2d e_j = braking_vector_m(Eigen::Vector2d(v, 0), a);
  EXPECT_NEAR(braking_span_m(Eigen::Vector2d(-250, 0), e_i, e_j), 250.0 + 2 * v * v / (2 * a), 1e-12);
}

// ---- Separation --------------------------------------------------------------------------------

// The filter decides most pairs by these two bounds instead of their witness (constraints.cpp), with a
// margin of 1e-9 relative: they must hold for any geometry, here 100,000 random ones, and be tight for
// a head-on pair (clearance) and an opening one (span), above.
TEST(BrakingBounds, ClearanceIsAtLeastAndSpanAtMostTheDistanceLessOrPlusBothBrakingLengths) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> position(-300.0, 300.0), speed(-15.0, 15.0);
  const double a = 5.0;
  for (int trial = 0; trial < 100000; ++trial) {
    const Eigen::Vector2d z(position(rng), position(rng));
    const Eigen::Vector2d vi(speed(rng), speed(rng)), vj(speed(rng), speed(rng));
    const Eigen::Vector2d e_i = braking_vector_m(vi, a), e_j = braking_vector_m(vj, a);
    const double lengths_m = vi.squaredNorm() / (2 * a) + vj.squaredNorm() / (2 * a);
    const double scale_m = z.norm() + lengths_m;
    ASSERT_GE(braking_clearance_m(z, e_i, e_j), z.norm() - lengths_m - 1e-12 * scale_m) << trial;
    ASSERT_LE(braking_span_m(z, e_i, e_j), z.norm() + lengths_m + 1e-12 * scale_m) << trial;
  }
}

TEST(ConstraintFilter, TwoUavsHeadOnAtMaxSpeedNeverComeCloserThanD) {
  const DynamicsParams limits;
  SwarmState state = make_state({{0, 0}, {400, 0}});
  state.velocities_mps.col(0) = Eigen::Vector2d(limits.max_speed_mps, 0);
  state.velocities_mps.col(1) = Eigen::Vector2d(-limits.max_speed_mps, 0);
  // Full acceleration at each other, every step.
  const Nominal ram = [&](const SwarmState& s) {
    Eigen::Matrix2Xd u(2, 2);
    u.col(0) = Eigen::Vector2d(limits.max_accel_mps2, 0);
    u.col(1) = Eigen::Vector2d(-limits.max_accel_mps2, 0);
    (void)s;
    return u;
  };
  ConstraintFilter filter(separation_only());
  double closest = 400.0;
  for (int step = 0; step < 600; ++step) {
    filtered_step(filter, ram, limits, state);
    closest = std::min(closest, min_distance(state));
  }
  EXPECT_GE(closest, filter.params().min_separation_m - 1e-9);
  // It stops them rather than keeping them away: they end within 1 m of d.
  EXPECT_LT(min_distance(state), filter.params().min_separation_m + 1.0);
}

TEST(ConstraintFilter, WithoutItTheSameHeadOnPairPassesThroughEachOther) {
  // The control case: the braking margin is what the filter adds, not what the scenario gives.
  const DynamicsParams limits;
  SwarmState state = make_state({{0, 0}, {400, 0}});
  state.velocities_mps.col(0) = Eigen::Vector2d(15, 0);
  state.velocities_mps.col(1) = Eigen::Vector2d(-15, 0);
  double closest = 400.0;
  for (int step = 0; step < 200; ++step) {
    Eigen::Matrix2Xd u(2, 2);
    u.col(0) = Eigen::Vector2d(5, 0);
    u.col(1) = Eigen::Vector2d(-5, 0);
    integrate(u, kStep_s, limits, state);
    closest = std::min(closest, min_distance(state));
  }
  EXPECT_LT(closest, 10.0);
}

TEST(ConstraintFilter, APairAlreadyCloserThanDSeparatesMonotonicallyAndReachesD) {
  const DynamicsParams limits;
  SwarmState state = make_state({{0, 0}, {30, 0}});
  const Nominal together = toward(Eigen::Vector2d(15, 0), limits);  // pulls them onto each other
  ConstraintFilter filter(both_on());
  double previous = min_distance(state);
  int reached_at = -1;
  for (int step = 0; step < 600; ++step) {
    filtered_step(filter, together, limits, state);
    const double now = min_distance(state);
    if (reached_at < 0) {
      EXPECT_GE(now, previous - 1e-12) << "step " << step;  // never closer while recovering
      if (now >= filter.params().min_separation_m - 1e-9) reached_at = step;
    } else {
      EXPECT_GE(now, filter.params().min_separation_m - 1e-9) << "step " << step;
    }
    previous = now;
  }
  // Closed form of the recovery's pace: the gap g = d − D opens at sqrt(a·g) (both UAVs together), so
  // it takes about 2·sqrt(g/a) = 2·sqrt(70/5) ≈ 7.5 s from rest, plus the acceleration limit's lag.
  ASSERT_GE(reached_at, 0);
  EXPECT_LE(reached_at * kStep_s, 20.0);
}

TEST(ConstraintFilter, CoincidentUavsAtRestArePushedApart) {
  const DynamicsParams limits;
  SwarmState state = make_state({{50, 50}, {50, 50}});
  ConstraintFilter filter(separation_only());
  const Nominal hover = [](const SwarmState& s) { return Eigen::Matrix2Xd::Zero(2, s.size()).eval(); };
  for (int step = 0; step < 400; ++step) filtered_step(filter, hover, limits, state);
  EXPECT_GE(min_distance(state), filter.params().min_separation_m - 1e-9);
}

// An n × n grid `spacing_m` apart at rest, its corner at the origin.
SwarmState packed_grid(int n, double spacing_m) { return SwarmState::at_rest(packed_grid_positions(n, spacing_m)); }

// A packed group used to be a fixed point: the passes chased targets no input reaches, left some pair
// closer than now, the check braked it, and braking from rest is rest (docs/model.md, "A packed group").
// The group's expansion about its centre opens every pair at once. Its pace in closed form: the grid
// scales by s(t) with rate κ = ṡ/s growing at g = ½·a·D/R² (R the corner's distance from the centre,
// D the spacing: the most that keeps the closest chasing pair's clearance D − ‖e‖ opening, halved), so
// s ≈ 1 + g·t²/2 and D reaches d after t* = sqrt(2·(d/D − 1)/g): 15.5 s for 4 × 4 at 33 m, 25.9 s for 6 × 6.
TEST(ConstraintFilter, APackedGridAtRestSeparatesToDAtItsExpansionsClosedFormPaceWithoutBraking) {
  const DynamicsParams limits;
  const Nominal hover = [](const SwarmState& s) { return Eigen::Matrix2Xd::Zero(2, s.size()).eval(); };
  for (const int n : {4, 6}) {
    const double spacing_m = 33.0;
    SwarmState state = packed_grid(n, spacing_m);
    ConstraintFilter filter(separation_only());
    const double d = filter.params().min_separation_m;
    const double radius_m = 0.5 * (n - 1) * spacing_m * std::sqrt(2.0);
    const double g = 0.5 * limits.max_accel_mps2 * spacing_m / (radius_m * radius_m);
    const double expected_s = std::sqrt(2.0 * (d / spacing_m - 1.0) / g);
    double previous = min_distance(state);
    int reached_at = -1;
    for (int step = 0; step < static_cast<int>(2.0 * expected_s / kStep_s) && reached_at < 0; ++step) {
      filtered_step(filter, hover, limits, state);
      ASSERT_EQ(filter.last_report().braked_uavs, 0) << n << " x " << n << ", step " << step;
      const double now = min_distance(state);
      ASSERT_GE(now, previous - 1e-9) << n << " x " << n << ", step " << step;  // never closer
      previous = now;
      if (now >= d - 1e-6) reached_at = step;
    }
    ASSERT_GE(reached_at, 0) << n << " x " << n << " did not reach d within twice " << expected_s << " s";
    EXPECT_GE(reached_at * kStep_s, 0.8 * expected_s) << n << " x " << n;
    EXPECT_LE(reached_at * kStep_s, 1.25 * expected_s) << n << " x " << n;
  }
}

// The same kind of group inside a ring of UAVs held at d from its outer members, with the backhaul on:
// the expansion pushes the ring out and the backhaul stays connected throughout.
TEST(ConstraintFilter, APackedGroupInsideARingAtDSeparatesAndStaysConnected) {
  const DynamicsParams limits;
  SwarmState state = SwarmState::at_rest(packed_grid_positions(4, 33.0, /*ring=*/true));
  ASSERT_TRUE(backhaul_connected(state, 300.0));
  const Nominal hover = [](const SwarmState& s) { return Eigen::Matrix2Xd::Zero(2, s.size()).eval(); };
  ConstraintFilter filter(both_on());
  const double d = filter.params().min_separation_m;
  int reached_at = -1;
  for (int step = 0; step < 600; ++step) {
    filtered_step(filter, hover, limits, state);
    ASSERT_TRUE(backhaul_connected(state, filter.params().comm_range_m)) << "step " << step;
    if (reached_at < 0 && min_distance(state) >= d - 1e-6) reached_at = step;
  }
  ASSERT_GE(reached_at, 0) << "min separation after 60 s: " << min_distance(state);
  EXPECT_GE(min_distance(state), d - 1e-6);
}

// Only a group the first projection cannot hold is restarted from its expansion: a pair closer than d
// that the projection separates on its own keeps that projection's result, bit for bit, while a packed
// group 2 km away expands.
TEST(ConstraintFilter, AGroupTheFirstProjectionHoldsKeepsItsResultWhileAnotherGroupExpands) {
  const DynamicsParams limits;
  const Nominal hover = [](const SwarmState& s) { return Eigen::Matrix2Xd::Zero(2, s.size()).eval(); };
  SwarmState pair_alone = make_state({{0, 0}, {30, 0}});
  SwarmState both = packed_grid(4, 33.0);
  both.positions_m.array().row(0) += 2000.0;
  Eigen::Matrix2Xd positions(2, both.size() + 2);
  positions << pair_alone.positions_m, both.positions_m;
  both = SwarmState::at_rest(positions);
  ConstraintFilter alone(separation_only()), together(separation_only());
  int expanding_steps = 0;
  for (int step = 0; step < 100; ++step) {
    Eigen::Matrix2Xd u_alone, u_together;
    alone.apply(pair_alone, hover(pair_alone), kStep_s, limits, u_alone);
    together.apply(both, hover(both), kStep_s, limits, u_together);
    if (together.last_report().expanded_groups > 0) ++expanding_steps;
    EXPECT_EQ(alone.last_report().expanded_groups, 0) << "step " << step;
    for (int i = 0; i < 2; ++i)
      for (int r = 0; r < 2; ++r) ASSERT_EQ(u_together(r, i), u_alone(r, i)) << "step " << step << ", UAV " << i;
    integrate(u_alone, kStep_s, limits, pair_alone);
    integrate(u_together, kStep_s, limits, both);
  }
  EXPECT_GE(expanding_steps, 10);  // the grid did need its expansion
}

// Twelve UAVs at least d apart, at rest over a 1 km square.
SwarmState spread_out(unsigned seed, int count, double d) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-500.0, 500.0);
  Eigen::Matrix2Xd p(2, count);
  int placed = 0;
  while (placed < count) {
    const Eigen::Vector2d c(coord(rng), coord(rng));
    bool ok = true;
    for (int k = 0; k < placed; ++k) ok = ok && (p.col(k) - c).norm() >= d + 1.0;
    if (ok) p.col(placed++) = c;
  }
  return SwarmState::at_rest(p);
}

TEST(ConstraintFilter, AControllerThatPullsEveryUavToOnePointKeepsEveryPairAtLeastDApartFor2000Steps) {
  const DynamicsParams limits;
  SwarmState state = spread_out(3, 12, 100.0);
  ConstraintFilter filter(separation_only());
  const Nominal gather = toward(Eigen::Vector2d(0, 0), limits);
  double spread_before = 0.0;
  for (int i = 0; i < state.size(); ++i) spread_before += state.positions_m.col(i).norm();
  double closest = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 2000; ++step) {
    filtered_step(filter, gather, limits, state);
    closest = std::min(closest, min_distance(state));
  }
  EXPECT_GE(closest, filter.params().min_separation_m - 1e-9);
  double spread_after = 0.0;
  for (int i = 0; i < state.size(); ++i) spread_after += state.positions_m.col(i).norm();
  EXPECT_LT(spread_after, 0.6 * spread_before);  // they did gather, as a packed lattice
}

TEST(ConstraintFilter, CorrectedInputsStayWithinTheAccelerationAndSpeedLimits) {
  const DynamicsParams limits;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ConstraintFilter filter(both_on());
  int corrected_columns = 0;
  for (int trial = 0; trial < 50; ++trial) {
    SwarmState state = spread_out(100 + static_cast<unsigned>(trial), 8, 60.0);  // some pairs below d
    Eigen::Matrix2Xd nominal(2, 8);
    for (int i = 0; i < 8; ++i) {
      state.velocities_mps.col(i) = clamp_norm(Eigen::Vector2d(unit(rng), unit(rng)) * 15.0, 15.0);
      nominal.col(i) = Eigen::Vector2d(unit(rng), unit(rng)) * 12.0;  // beyond the limit too
    }
    Eigen::Matrix2Xd out;
    filter.apply(state, nominal, kStep_s, limits, out);
    for (int i = 0; i < 8; ++i) {
      if (out.col(i) == nominal.col(i)) continue;  // unchanged: the integrator clamps it as usual
      ++corrected_columns;
      EXPECT_LE(out.col(i).norm(), limits.max_accel_mps2 * (1 + 1e-12));
      EXPECT_LE((state.velocities_mps.col(i) + kStep_s * out.col(i)).norm(), limits.max_speed_mps * (1 + 1e-12));
    }
  }
  EXPECT_GT(corrected_columns, 0);
}

TEST(ConstraintFilter, AnInputThatViolatesNothingIsReturnedBitIdentical) {
  const DynamicsParams limits;
  // A chain 150 m apart, slow drift, small inputs: no pair near d, no link near r − margin.
  SwarmState state = make_state({{0, 0}, {150, 0}, {300, 0}, {300, 150}});
  state.velocities_mps.col(1) = Eigen::Vector2d(0.5, -0.25);
  Eigen::Matrix2Xd nominal(2, 4);
  nominal << 0.1234567891, -1.0, 0.3, 7.5,  // 7.5 m/s²: beyond the limit, still nobody's business
      0.0, 0.987654321, -0.2, 0.0;
  ConstraintFilter filter(both_on());
  Eigen::Matrix2Xd out;
  filter.apply(state, nominal, kStep_s, limits, out);
  ASSERT_EQ(out.cols(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(out(0, i), nominal(0, i));
    EXPECT_EQ(out(1, i), nominal(1, i));
  }
  EXPECT_EQ(filter.last_report().braked_uavs, 0);
  EXPECT_EQ(filter.last_report().separation_active, 0);
  EXPECT_EQ(filter.last_report().links_active, 0);
}

TEST(ConstraintFilter, ResultsAreIndependentOfTheUavsIndexOrder) {
  const DynamicsParams limits;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  SwarmState state = spread_out(21, 9, 40.0);  // several pairs below d, links beyond r
  Eigen::Matrix2Xd nominal(2, 9);
  for (int i = 0; i < 9; ++i) {
    state.velocities_mps.col(i) = Eigen::Vector2d(unit(rng), unit(rng)) * 8.0;
    nominal.col(i) = Eigen::Vector2d(unit(rng), unit(rng)) * 5.0;
  }
  state.alive[4] = 0;  // a failed one too
  state.velocities_mps.col(4).setZero();
  std::vector<int> perm(9);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  SwarmState permuted = state;
  Eigen::Matrix2Xd permuted_nominal(2, 9);
  for (int k = 0; k < 9; ++k) {
    permuted.positions_m.col(k) = state.positions_m.col(perm[static_cast<std::size_t>(k)]);
    permuted.velocities_mps.col(k) = state.velocities_mps.col(perm[static_cast<std::size_t>(k)]);
    permuted.alive[static_cast<std::size_t>(k)] = state.alive[static_cast<std::size_t>(perm[static_cast<std::size_t>(k)])];
    permuted_nominal.col(k) = nominal.col(perm[static_cast<std::size_t>(k)]);
  }
  ConstraintFilter a(both_on()), b(both_on());
  Eigen::Matrix2Xd out_a, out_b;
  a.apply(state, nominal, kStep_s, limits, out_a);
  b.apply(permuted, permuted_nominal, kStep_s, limits, out_b);
  EXPECT_GT(a.last_report().separation_active + a.last_report().links_active, 0);  // the filter did work
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(out_b(0, k), out_a(0, perm[static_cast<std::size_t>(k)])) << k;
    EXPECT_EQ(out_b(1, k), out_a(1, perm[static_cast<std::size_t>(k)])) << k;
  }
}

TEST(ConstraintFilter, ResultsAndReportsAreTheSameBitsForOneTwoAndEveryCoresThreads) {
  // From 128 alive UAVs the pairs and the tree are found on two threads: a packed 12 x 12 grid inside d
  // (its first projection falls into a cycle) and the same grid spread beyond d, cruising, under inputs
  // in random directions, both keys on; one UAV failed.
  const DynamicsParams limits;
  for (const double spacing_m : {35.0, 110.0}) {
    SCOPED_TRACE("spacing " + std::to_string(spacing_m) + " m");
    SwarmState state = SwarmState::at_rest(testing::packed_grid_positions(12, spacing_m));
    const int m = state.size();
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::Matrix2Xd nominal(2, m);
    for (int i = 0; i < m; ++i) {
      state.velocities_mps.col(i) = clamp_norm(Eigen::Vector2d(unit(rng), unit(rng)) * limits.max_speed_mps, limits.max_speed_mps);
      nominal.col(i) = clamp_norm(Eigen::Vector2d(unit(rng), unit(rng)) * limits.max_accel_mps2, limits.max_accel_mps2);
    }
    state.alive[7] = 0;
    state.velocities_mps.col(7).setZero();
    ConstraintFilter one(both_on());
    Eigen::Matrix2Xd want;
    one.apply(state, nominal, kStep_s, limits, want, 1);
    EXPECT_GT(one.last_report().separation_pairs, 0);
    EXPECT_GT(one.last_report().tree_links, 0);
    for (const int threads : {2, 0}) {
      ConstraintFilter filter(both_on());
      Eigen::Matrix2Xd got;
      filter.apply(state, nominal, kStep_s, limits, got, threads);
      for (int i = 0; i < m; ++i) {
        EXPECT_EQ(got(0, i), want(0, i)) << "threads " << threads << ", UAV " << i;
        EXPECT_EQ(got(1, i), want(1, i)) << "threads " << threads << ", UAV " << i;
      }
      const ConstraintReport& r = filter.last_report();
      const ConstraintReport& w = one.last_report();
      EXPECT_EQ(r.separation_pairs, w.separation_pairs);
      EXPECT_EQ(r.separation_active, w.separation_active);
      EXPECT_EQ(r.separation_violated, w.separation_violated);
      EXPECT_EQ(r.tree_links, w.tree_links);
      EXPECT_EQ(r.links_active, w.links_active);
      EXPECT_EQ(r.bridges, w.bridges);
      EXPECT_EQ(r.braked_uavs, w.braked_uavs);
      EXPECT_EQ(r.expanded_groups, w.expanded_groups);
    }
  }
}

// ---- Backhaul ------------------------------------------------------------------------------------

TEST(ConstraintFilter, AChainWhoseEndsArePulledApartStaysConnectedWithLinksWithinRMinusTheMargin) {
  const DynamicsParams limits;
  SwarmState state = make_state({{0, 0}, {200, 0}, {400, 0}, {600, 0}, {800, 0}});
  const Nominal pull_ends = [&](const SwarmState& s) {
    Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, s.size());
    u.col(0) = Eigen::Vector2d(-limits.max_accel_mps2, 0);
    u.col(4) = Eigen::Vector2d(limits.max_accel_mps2, 0);
    return u;
  };
  ConstraintFilter filter(both_on());
  const double keep_m = filter.params().comm_range_m - filter.params().backhaul_margin_m;
  for (int step = 0; step < 1500; ++step) {
    filtered_step(filter, pull_ends, limits, state);
    ASSERT_TRUE(backhaul_connected(state, filter.params().comm_range_m)) << "step " << step;
    for (int i = 0; i + 1 < 5; ++i)
      ASSERT_LE((state.positions_m.col(i + 1) - state.positions_m.col(i)).norm(), keep_m + 1e-9) << "step " << step;
  }
  // Pulled taut: the chain spans 4 links of r − margin.
  EXPECT_NEAR((state.positions_m.col(4) - state.positions_m.col(0)).norm(), 4 * keep_m, 1.0);
}

TEST(ConstraintFilter, AfterAFailureCutsTheGraphItReconnectsWithinBoundedTimeAndStaysConnected) {
  const DynamicsParams limits;
  SwarmState state = make_state({{0, 0}, {250, 0}, {500, 0}, {750, 0}, {1000, 0}});
  mark_failed({2}, state);  // 1 and 3 are now 500 m apart: two parts
  ASSERT_FALSE(backhaul_connected(state, 300.0));
  const Nominal hover = [](const SwarmState& s) { return Eigen::Matrix2Xd::Zero(2, s.size()).eval(); };
  ConstraintFilter filter(both_on());
  int connected_at = -1;
  for (int step = 0; step < 1200; ++step) {
    filtered_step(filter, hover, limits, state);
    const bool connected = backhaul_connected(state, filter.params().comm_range_m);
    if (connected_at < 0 && connected) connected_at = step;
    if (connected_at >= 0) {
      ASSERT_TRUE(connected) << "step " << step;
    }
  }
  // Bound: the gap beyond r − margin is 500 − 290 = 210 m, closed at up to 15 m/s relative once the
  // parts are under way (each UAV at 7.5 m/s, reached in 1.5 s at 5 m/s²): about 210/15 + 1.5 ≈ 16 s.
  ASSERT_GE(connected_at, 0);
  EXPECT_LE(connected_at * kStep_s, 30.0);
}

TEST(ConstraintFilter, OffItChangesNothing) {
  const DynamicsParams limits;
  ConstraintParams off;
  off.hard_separation = false;
  off.keep_backhaul = false;
  ConstraintFilter filter(off);
  SwarmState state = make_state({{0, 0}, {10, 0}, {900, 0}});
  Eigen::Matrix2Xd nominal(2, 3);
  nominal << 1, -2, 3, 4, 5, -6;
  Eigen::Matrix2Xd out;
  filter.apply(state, nominal, kStep_s, limits, out);
  EXPECT_TRUE(out == nominal);
}

TEST(ConstraintParams, AMarginNotBelowTheRangeIsRefusedNamingTheKey) {
  ConstraintParams p;
  p.backhaul_margin_m = p.comm_range_m;
  try {
    p.validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.backhaul_margin_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uav
