#include "uav/controllers/flocking.h"

#include "uav/controllers/channel_switching.h"
#include "uav/flocking_terms.h"
#include "uav/metrics.h"
#include "uav/placement.h"

#include "frozen_step.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace uav {
namespace {

using namespace testing;

SwarmParams flocking_params(const char* mode = "flocking") {
  SwarmParams params;
  params.control.mode = mode;
  return params;
}

// Two UAVs at rest, no users: the γ-term is −k_γ·p = 0, so the lattice alone acts, Φ(‖z‖_σ)·σ_ε(z).
double lattice_pull_at(double distance_m, const SwarmParams& params) {
  const Frozen f = no_users(make_state({{0, 0}, {distance_m, 0}}));
  return controls_of(f, params).total(0, 0);
}

TEST(FlockingLattice, ItsRangeIsKappaTimesDSoANeighbourBeyond1Point2DIsNotFelt) {
  const SwarmParams params = flocking_params();
  const double eps = params.control.epsilon;
  const double d_sigma = sigma_norm(params.fleet.min_separation_m, eps);
  const double r_sigma = sigma_norm(1.2 * params.fleet.min_separation_m, eps);  // κ = 1.2: r_α = 120 m
  const double z_sigma = sigma_norm(110.0, eps);
  const double expected = phi_alpha(z_sigma, d_sigma, r_sigma, params.control) *
                          sigma_gradient(Eigen::Vector2d(110, 0), eps).x();
  EXPECT_GT(expected, 0.0);  // beyond d: attractive
  EXPECT_NEAR(lattice_pull_at(110.0, params), expected, 1e-12);
  EXPECT_EQ(lattice_pull_at(130.0, params), 0.0);  // outside r_α = 120 m
}

TEST(FlockingLattice, AnExplicitLatticeRangeOverridesKappa) {
  SwarmParams params = flocking_params();
  params.control.lattice_range_m = 300.0;  // the paper's qos range: a neighbour at 130 m now pulls
  EXPECT_GT(lattice_pull_at(130.0, params), 0.0);
}

// 600 fixed users uniform in a 500 m × 200 m rectangle, 15 UAVs at random over it, 150 s: the smallest
// UAV–UAV distance of each step, averaged over the last 50 s.
double converged_mean_min_separation_m(const SwarmParams& params) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.0, 500.0), y(-100.0, 100.0);
  Users users;
  users.positions_m.resize(2, 600);
  for (int k = 0; k < 600; ++k) {
    users.positions_m.col(k) = Eigen::Vector2d(x(rng), y(rng));
    users.classes.push_back(k < 180 ? P : R);
    users.target_rate_mbps.push_back(k < 180 ? 60.0 : 4.0);
  }
  Eigen::Matrix2Xd start(2, 15);
  for (int i = 0; i < 15; ++i) start.col(i) = Eigen::Vector2d(x(rng), y(rng));
  Swarm swarm(params, SwarmState::at_rest(start));
  double sum_m = 0.0;
  int samples = 0;
  for (int step = 0; step < 1500; ++step) {
    swarm.evaluate(users, 0.1 * step);
    swarm.advance(0.1);
    if (step >= 1000) {
      sum_m += min_alive_separation_m(swarm.state());
      ++samples;
    }
  }
  return sum_m / samples;
}

TEST(FlockingBaseline, KeepsItsAlphaLatticeAtLeast0Point8DApartOnceFormed) {
  const SwarmParams params = flocking_params();
  EXPECT_GE(converged_mean_min_separation_m(params), 0.8 * params.fleet.min_separation_m);
}

// The same crowd with the qos controller's lattice range (r) and its c1 = 6 m/s² as the γ gain: every
// UAV pulls on every other, the acceleration limit saturates and erases the repulsion, and the UAVs
// stack. This is why the baseline has its own κ and c_γ (controllers/flocking.h).
TEST(FlockingBaseline, WithTheCommunicationRangeLatticeAndAStrongGammaItStacksItsUavs) {
  SwarmParams params = flocking_params();
  params.control.lattice_range_m = params.fleet.comm_range_m;
  params.flocking.gamma_position_gain_mps2 = 6.0;
  EXPECT_LT(converged_mean_min_separation_m(params), 0.2 * params.fleet.min_separation_m);
}

TEST(FlockingSwitching, IsTheFlockingControllerWrappedInAlgorithmOne) {
  const SwarmParams params = flocking_params("flocking_switching");
  const std::unique_ptr<Controller> controller = make_controller(params, 2);
  const auto* switching = dynamic_cast<const ChannelSwitchingController*>(controller.get());
  ASSERT_NE(switching, nullptr);
  EXPECT_NE(dynamic_cast<const FlockingController*>(&switching->inner()), nullptr);
}

TEST(FlockingSwitching, FliesAsFlockingDoes) {
  Frozen f = no_users(make_state({{0, 0}, {110, 30}}));
  f.state.velocities_mps.col(1) = Eigen::Vector2d(2.0, -1.0);
  const ControlTerms plain = controls_of(f, flocking_params());
  const ControlTerms switching = controls_of(f, flocking_params("flocking_switching"));
  EXPECT_EQ(plain.total, switching.total);
}

// One premium user below target whose rate stays put, served by UAV 0: Algorithm 1 moves UAV 0 to
// channel 1 once the user has been seen for τ = 5 s; plain flocking never switches.
TEST(FlockingSwitching, SwitchesAStalledPremiumUsersUavAfterTauAndPlainFlockingDoesNot) {
  for (const char* mode : {"flocking_switching", "flocking"}) {
    const SwarmParams params = flocking_params(mode);
    const std::unique_ptr<Controller> controller = make_controller(params, 2);
    Frozen f;
    f.users = make_users({{0, 0, P, 100}});
    f.state = make_state({{0, 0}, {150, 0}});
    f.association.serving_uav = {0};
    f.association.candidates = {1, 0};
    f.association.served = {1, 0};
    f.qos.rate_mbps = {50.0};
    f.qos.sinr_db = {10.0};
    f.qos.satisfied = {0};
    std::vector<ChannelSwitch> switches;
    double switched_at_s = -1.0;
    for (int step = 0; step <= 60 && switched_at_s < 0.0; ++step) {
      const double t = 0.1 * step;
      const ControlView view{t, t, f.users, f.state, f.association, f.qos, params.fleet, params.dynamics, params.radio, 1};
      switches.clear();
      controller->choose_channels(view, switches);
      if (!switches.empty()) switched_at_s = t;
    }
    if (std::string(mode) == "flocking") {
      EXPECT_LT(switched_at_s, 0.0);
    } else {
      EXPECT_NEAR(switched_at_s, 5.0, 1e-9);
      ASSERT_EQ(switches.size(), 1u);
      EXPECT_EQ(switches[0].uav, 0);
      EXPECT_EQ(switches[0].to_channel, 1);
    }
  }
}

}  // namespace
}  // namespace uav
