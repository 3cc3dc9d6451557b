#include "uav/dynamics.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace uav {
namespace {

using namespace testing;

TEST(Dynamics, SpeedNeverExceedsTheLimitUnderAnyInput) {
  SwarmState state = make_state({{0, 0}});
  const DynamicsParams dynamics;  // 15 m/s, 5 m/s²
  Eigen::Matrix2Xd u(2, 1);
  u << 1e6, -3e5;
  for (int step = 0; step < 500; ++step) {
    integrate(u, 0.1, dynamics, state);
    EXPECT_LE(state.velocities_mps.col(0).norm(), dynamics.max_speed_mps + 1e-12);
  }
  EXPECT_NEAR(state.velocities_mps.col(0).norm(), dynamics.max_speed_mps, 1e-9);
}

TEST(Dynamics, OneStepChangesVelocityByAtMostTheAccelerationLimitTimesDt) {
  SwarmState state = make_state({{0, 0}});
  Eigen::Matrix2Xd u(2, 1);
  u << 0.0, 100.0;
  integrate(u, 0.1, DynamicsParams{}, state);
  EXPECT_NEAR(state.velocities_mps(1, 0), 0.5, 1e-12);
  EXPECT_NEAR(state.positions_m(1, 0), 0.05, 1e-12);  // semi-implicit Euler: q += p_new·dt
}

TEST(Dynamics, BelowTheLimitsItIsADoubleIntegrator) {
  SwarmState state = make_state({{0, 0}});
  Eigen::Matrix2Xd u(2, 1);
  u << 1.0, 0.0;
  const double dt = 0.01;
  for (int step = 0; step < 100; ++step) integrate(u, dt, DynamicsParams{}, state);
  // Semi-implicit Euler of x'' = 1 over 1 s: x = dt²·n(n+1)/2.
  EXPECT_NEAR(state.positions_m(0, 0), dt * dt * 100 * 101 / 2.0, 1e-12);
  EXPECT_NEAR(state.velocities_mps(0, 0), 1.0, 1e-12);
}

TEST(Dynamics, FailedUavsStayPutAtRest) {
  SwarmState state = make_state({{5, 5}});
  state.velocities_mps.col(0) = Eigen::Vector2d(3, 0);
  state.alive[0] = 0;
  Eigen::Matrix2Xd u(2, 1);
  u << 1.0, 1.0;
  integrate(u, 0.1, DynamicsParams{}, state);
  EXPECT_EQ(state.positions_m.col(0), Eigen::Vector2d(5, 5));
  EXPECT_EQ(state.velocities_mps.col(0).norm(), 0.0);
}

TEST(Dynamics, ClampNormIsTheSquareRootFormulasBitsAtAroundAndFarFromTheLimit) {
  // clamp_norm skips the square root where ‖v‖² is surely below limit²: its result must be the formula's,
  // v when ‖v‖ ≤ limit, else v·(limit/‖v‖), bit for bit, at norms a few ulps either side of the limit,
  // tiny and huge limits, zero, and non-finite vectors.
  const auto reference = [](const Eigen::Vector2d& v, double limit) -> Eigen::Vector2d {
    const double norm = v.norm();
    return norm > limit ? Eigen::Vector2d(v * (limit / norm)) : v;
  };
  const auto same_bits = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::bit_cast<std::uint64_t>(a.x()) == std::bit_cast<std::uint64_t>(b.x()) &&
           std::bit_cast<std::uint64_t>(a.y()) == std::bit_cast<std::uint64_t>(b.y());
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  long clamped = 0, kept = 0;
  for (const double limit : {15.0, 5.0, 1.0, 0.1, 1e-3, 1e-100, 1e-160, 1e-310, 1e100, 1e154, 1e200, 0.0}) {
    for (int k = 0; k < 20000; ++k) {
      const double a = angle(rng);
      double norm = limit;
      for (int step = 0; step < k % 9; ++step) norm = std::nextafter(norm, k % 2 ? 1e300 : 0.0);
      if (k % 50 == 0) norm = limit * (0.5 + 0.01 * (k % 100));
      const Eigen::Vector2d v(norm * std::cos(a), norm * std::sin(a));
      const Eigen::Vector2d got = clamp_norm(v, limit);
      ASSERT_TRUE(same_bits(got, reference(v, limit))) << "limit " << limit << ", v " << v.transpose();
      (got == v ? kept : clamped) += 1;
    }
  }
  for (const Eigen::Vector2d& v : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-0.0, 0.0), Eigen::Vector2d(3.0, 4.0),
                                   Eigen::Vector2d(1e300, 0.0), Eigen::Vector2d(1e160, -1e160),
                                   Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0.0),
                                   Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 1.0)})
    for (const double limit : {5.0, 4.999999999999999, 0.0, 1e200, std::numeric_limits<double>::infinity()})
      EXPECT_TRUE(same_bits(clamp_norm(v, limit), reference(v, limit))) << "limit " << limit << ", v " << v.transpose();
  EXPECT_GT(clamped, 1000);  // both branches seen
  EXPECT_GT(kept, 1000);
}

TEST(DynamicsParams, RefusesNonPositiveLimitsNamingThem) {
  DynamicsParams p;
  p.max_speed_mps = 0.0;
  try {
    p.validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("uav.max_speed_mps"), std::string::npos);
  }
}

}  // namespace
}  // namespace uav
