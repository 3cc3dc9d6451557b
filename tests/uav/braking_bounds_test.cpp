// The constraint filter's shortcuts (uav/src/braking_bounds.h): each "surely" decision must be the one the
// exact witness (braking_clearance_m / braking_span_m, constraints.h) gives, so that skipping the witness
// leaves the filter's output bit-identical.

#include "braking_bounds.h"
#include "uav/constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace uav {
namespace {

using detail::clearance_surely_at_least;
using detail::clearance_surely_at_least_along_z;
using detail::span_surely_at_most;

Eigen::Vector2d polar(double length_m, double angle_rad) { return length_m * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad)); }

TEST(BrakingShortcuts, PerpendicularBrakingPathsCostNoClearanceAndTheBoundAlongZSaysSo) {
  // z ⟂ both braking vectors: every point of the parallelogram is z plus a vector ⟂ z, so the clearance
  // is ‖z‖ = 120 m, where the triangle inequality only gives 120 − 40 = 80 m.
  const Eigen::Vector2d z(120.0, 0.0), e_i(0.0, 20.0), e_j(0.0, -20.0);
  EXPECT_DOUBLE_EQ(braking_clearance_m(z, e_i, e_j), 120.0);
  EXPECT_FALSE(clearance_surely_at_least(z, 20.0, 20.0, 100.0));
  EXPECT_TRUE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 100.0));
  EXPECT_TRUE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 119.99));
  EXPECT_FALSE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 120.0));  // within the margin
  EXPECT_FALSE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 120.01));
}

TEST(BrakingShortcuts, HeadOnTheBoundAlongZIsTheClearanceExactly) {
  // i (at +x) brakes 20 m toward j, j 20 m toward i: clearance 120 − 40 = 80 m; L/‖z‖ = (14400 − 2400 − 2400)/120.
  const Eigen::Vector2d z(120.0, 0.0), e_i(-20.0, 0.0), e_j(20.0, 0.0);
  EXPECT_DOUBLE_EQ(braking_clearance_m(z, e_i, e_j), 80.0);
  EXPECT_TRUE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 79.99));
  EXPECT_FALSE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 80.01));
  // Paths that cross (the origin inside the parallelogram): never decided.
  EXPECT_FALSE(clearance_surely_at_least_along_z(Eigen::Vector2d(30.0, 0.0), e_i, e_j, 20.0, 20.0, 1.0));
  EXPECT_FALSE(clearance_surely_at_least_along_z(z, e_i, e_j, 20.0, 20.0, 0.0));
}

TEST(BrakingShortcuts, EverySurelyDecisionIsTheWitnessesOnAMillionCrowdedPairsWithThresholdsAtTheirValues) {
  // Pairs as a crowded swarm has them (‖z‖ up to the filter's reach of ~150 m, braking vectors up to
  // v_max²/(2a) = 22.5 m in any direction, some of them zero), each with thresholds at its exact
  // clearance and span, a hair either side, and spread around them.
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double two_pi = 2.0 * std::numbers::pi;
  long decided_along_z_only = 0, left_by_triangle = 0;
  for (int trial = 0; trial < 1000000; ++trial) {
    const Eigen::Vector2d z = polar(150.0 * unit(rng), two_pi * unit(rng));
    const double ei_m = trial % 17 == 0 ? 0.0 : 22.5 * unit(rng);
    const double ej_m = trial % 13 == 0 ? 0.0 : 22.5 * unit(rng);
    Eigen::Vector2d e_i = polar(ei_m, two_pi * unit(rng)), e_j = polar(ej_m, two_pi * unit(rng));
    if (trial % 4 == 0) {
      // Where the bound along z is tight (braking along or across z, a random turn of the head-on and
      // perpendicular cases): only its margin keeps it from deciding a threshold at the clearance itself.
      const Eigen::Vector2d along = z.norm() > 0.0 ? Eigen::Vector2d(z / z.norm()) : Eigen::Vector2d(1.0, 0.0);
      const Eigen::Vector2d across(-along.y(), along.x());
      e_i = ei_m * (trial % 8 == 0 ? Eigen::Vector2d(-along) : across);
      e_j = ej_m * (trial % 8 == 0 ? along : Eigen::Vector2d(-across));
    }
    const double clearance = braking_clearance_m(z, e_i, e_j);
    const double span = braking_span_m(z, e_i, e_j);
    const double spread = 20.0 * (unit(rng) - 0.5);
    for (const double t : {clearance, std::nextafter(clearance, -1e9), std::nextafter(clearance, 1e9),
                           clearance * (1.0 - 1e-9), clearance - spread, 100.0}) {
      const bool triangle = clearance_surely_at_least(z, e_i.norm(), e_j.norm(), t);
      const bool along_z = clearance_surely_at_least_along_z(z, e_i, e_j, e_i.norm(), e_j.norm(), t);
      if (triangle || along_z) {
        ASSERT_GE(clearance, t) << "trial " << trial << (triangle ? " (triangle)" : " (along z)");
      }
      if (t == 100.0 && !triangle && clearance >= t) {  // the filter's threshold, d
        ++left_by_triangle;
        if (along_z) ++decided_along_z_only;
      }
    }
    for (const double t : {span, std::nextafter(span, -1e9), std::nextafter(span, 1e9), span * (1.0 + 1e-9),
                           span + spread, 290.0}) {
      if (span_surely_at_most(z, e_i.norm(), e_j.norm(), t)) {
        ASSERT_LE(span, t) << "trial " << trial;
      }
    }
  }
  // The bound along z is what it is for: at d = 100 m it decides most of the clear pairs the triangle
  // inequality leaves to the witness.
  EXPECT_GT(static_cast<double>(decided_along_z_only), 0.5 * static_cast<double>(left_by_triangle));
}

}  // namespace
}  // namespace uav
