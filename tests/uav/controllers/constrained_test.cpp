#include "uav/controllers/constrained.h"

#include "uav/controller_registry.h"
#include "uav/controllers/static.h"
#include "uav/metrics.h"
#include "uav/swarm.h"

#include "frozen_step.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

namespace uav {
namespace {

using namespace testing;

// Asks for one switch and a fixed input, and reports blocked switches: what the wrapper must pass on.
class Scripted : public Controller {
 public:
  void choose_channels(const ControlView&, std::vector<ChannelSwitch>& switches) override {
    switches.push_back({1, 0, 3});
  }
  void control(const ControlView& view, ControlTerms& out) override {
    for (int i = 0; i < view.state.size(); ++i) out.total.col(i) = Eigen::Vector2d(0.25, -0.5);
    out.lattice.col(0) = Eigen::Vector2d(7, 7);  // a diagnostic term, kept
  }
  [[nodiscard]] long blocked_switches() const override { return 3; }
};

TEST(ConstrainedController, TheRegistryWrapsEveryBuiltInModeWhenEitherKeyIsOnAndNoneWhenBothAreOff) {
  for (const char* mode : {"qos", "flocking", "flocking_switching", "static", "kmeans"}) {
    SwarmParams params;
    params.control.mode = mode;
    EXPECT_EQ(dynamic_cast<ConstrainedController*>(make_controller(params, 3).get()), nullptr) << mode;
    params.control.hard_separation = true;
    EXPECT_NE(dynamic_cast<ConstrainedController*>(make_controller(params, 3).get()), nullptr) << mode;
    params.control.hard_separation = false;
    params.control.keep_backhaul = true;
    const std::unique_ptr<Controller> c = make_controller(params, 3);
    const auto* wrapped = dynamic_cast<ConstrainedController*>(c.get());
    ASSERT_NE(wrapped, nullptr) << mode;
    EXPECT_FALSE(wrapped->filter().params().hard_separation);
    EXPECT_TRUE(wrapped->filter().params().keep_backhaul);
    EXPECT_EQ(wrapped->filter().params().comm_range_m, params.fleet.comm_range_m);
  }
}

TEST(ConstrainedController, ChannelDecisionsAndBlockedSwitchesPassThroughUnchanged) {
  ConstrainedController c(std::make_unique<Scripted>(), ConstraintParams{});
  Frozen f = no_users(make_state({{0, 0}, {150, 0}}));
  SwarmParams params;
  ControlView view{0.0, 0.0, f.users, f.state, f.association, f.qos, params.fleet, params.dynamics, params.radio, 1};
  std::vector<ChannelSwitch> switches;
  c.choose_channels(view, switches);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(switches[0].uav, 1);
  EXPECT_EQ(switches[0].to_channel, 3);
  EXPECT_EQ(c.blocked_switches(), 3);
  // Nothing to correct at 150 m at rest: the inner input, bit for bit, and its diagnostics.
  view.step_s = 0.1;
  ControlTerms terms;
  terms.reset(2);
  c.control(view, terms);
  EXPECT_EQ(terms.total(0, 0), 0.25);
  EXPECT_EQ(terms.total(1, 1), -0.5);
  EXPECT_EQ(terms.lattice(0, 0), 7.0);
}

TEST(ConstrainedController, AViewWithoutAStepIsRefused) {
  ConstrainedController c(std::make_unique<StaticController>(), ConstraintParams{});
  Frozen f = no_users(make_state({{0, 0}, {150, 0}}));
  SwarmParams params;
  const ControlView view{0.0, 0.0, f.users, f.state, f.association, f.qos, params.fleet, params.dynamics, params.radio, 1};
  ControlTerms terms;
  terms.reset(2);
  EXPECT_THROW(c.control(view, terms), std::logic_error);
}

TEST(ConstrainedReading, IsRobustWithBothKeysOnAndEveryOtherReadingLeavesThemOff) {
  SwarmParams robust, constrained;
  apply_reading(Reading::robust, robust);
  apply_reading(Reading::constrained, constrained);
  EXPECT_TRUE(constrained.control.hard_separation);
  EXPECT_TRUE(constrained.control.keep_backhaul);
  EXPECT_EQ(constrained.control.backhaul_margin_m, ControlParams{}.backhaul_margin_m);
  // Everything else is robust's.
  constrained.control.hard_separation = robust.control.hard_separation;
  constrained.control.keep_backhaul = robust.control.keep_backhaul;
  constrained.control.reading = robust.control.reading;
  EXPECT_EQ(constrained.control.separation_barrier_mps2, robust.control.separation_barrier_mps2);
  EXPECT_EQ(constrained.control.lattice_range_m, robust.control.lattice_range_m);
  EXPECT_EQ(constrained.qos.seek_speed_mps, robust.qos.seek_speed_mps);
  EXPECT_EQ(constrained.channel_switching.reach_horizon_s, robust.channel_switching.reach_horizon_s);
  EXPECT_EQ(constrained.fleet.overflow_to_next_uav, robust.fleet.overflow_to_next_uav);
  for (Reading r : {Reading::paper, Reading::robust, Reading::proactive}) {
    SwarmParams p = constrained;  // from the constrained reading back to r: both off again
    apply_reading(r, p);
    EXPECT_FALSE(p.control.hard_separation) << to_string(r);
    EXPECT_FALSE(p.control.keep_backhaul) << to_string(r);
  }
}

TEST(ConstrainedReading, AMarginOutsideItsRangeIsRefusedNamingTheKey) {
  for (double margin : {-1.0, 300.0}) {
    SwarmParams p;
    p.control.backhaul_margin_m = margin;
    try {
      p.validate();
      FAIL() << margin << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("control.backhaul_margin_m"), std::string::npos) << e.what();
    }
  }
}

// 300 fixed users in two blocks 150 m × 150 m, 350 m apart (200 m between them), 8 UAVs dropped at
// random over the first (several pairs closer than d at the start): P0 under the constrained reading.
// The robust reading serves every premium user here too, with pairs at 67 m.
struct Flight {
  double min_after_recovery_m = std::numeric_limits<double>::infinity();
  double connected_frac = 0.0;
  double premium_satisfied = 0.0;
  bool separations_never_fell = true;  // while below d, no pair's distance fell
};

Flight fly(Reading reading, const char* mode) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> ux(0.0, 150.0), uy(-75.0, 75.0);
  Users users;
  users.positions_m.resize(2, 300);
  for (int k = 0; k < 300; ++k) {
    const double offset = k < 150 ? 0.0 : 350.0;
    users.positions_m.col(k) = Eigen::Vector2d(ux(rng) + offset, uy(rng));
    users.classes.push_back(k % 3 == 0 ? P : R);
    users.target_rate_mbps.push_back(k % 3 == 0 ? 60.0 : 4.0);
  }
  SwarmParams params;
  apply_reading(reading, params);
  params.control.mode = mode;
  std::uniform_real_distribution<double> sx(0.0, 200.0), sy(-100.0, 100.0);
  Eigen::Matrix2Xd start(2, 8);
  for (int i = 0; i < 8; ++i) start.col(i) = Eigen::Vector2d(sx(rng), sy(rng));
  Swarm swarm(params, SwarmState::at_rest(start));
  const double d = params.fleet.min_separation_m;
  Flight run;
  Eigen::MatrixXd before = Eigen::MatrixXd::Zero(8, 8);
  auto distances = [&](Eigen::MatrixXd& out) {
    out.resize(8, 8);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) out(i, j) = (swarm.state().positions_m.col(i) - swarm.state().positions_m.col(j)).norm();
  };
  distances(before);
  const int steps = 2400, converged_from = 1200;  // 240 s at 0.1 s; the last 120 s are "converged"
  int connected = 0;
  double premium = 0.0;
  for (int step = 0; step < steps; ++step) {
    swarm.evaluate(users, step * 0.1);
    if (step >= converged_from) {
      connected += backhaul_connected(swarm.state(), params.fleet.comm_range_m);
      premium += summarize_qos(users, swarm.association(), swarm.qos()).premium.satisfied_frac;
      run.min_after_recovery_m = std::min(run.min_after_recovery_m, min_alive_separation_m(swarm.state()));
    }
    swarm.advance(0.1);
    Eigen::MatrixXd after;
    distances(after);
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j)
        if (before(i, j) < d && after(i, j) < before(i, j) - 1e-9) run.separations_never_fell = false;
    before = after;
  }
  run.connected_frac = connected / static_cast<double>(steps - converged_from);
  run.premium_satisfied = premium / (steps - converged_from);
  return run;
}

TEST(ConstrainedReading, TheQosSwarmRecoversDFromAStartThatViolatesItKeepsItAndStaysConnected) {
  const Flight run = fly(Reading::constrained, "qos");
  EXPECT_TRUE(run.separations_never_fell);
  EXPECT_GE(run.min_after_recovery_m, SwarmParams{}.fleet.min_separation_m - 1e-9);
  EXPECT_GE(run.connected_frac, 0.99);
  EXPECT_GE(run.premium_satisfied, 0.95);  // it still serves both blocks
}

TEST(ConstrainedReading, EveryBuiltInModeKeepsDAndTheBackhaulUnderIt) {
  for (const char* mode : {"flocking", "static", "kmeans"}) {
    const Flight run = fly(Reading::constrained, mode);
    EXPECT_TRUE(run.separations_never_fell) << mode;
    EXPECT_GE(run.min_after_recovery_m, SwarmParams{}.fleet.min_separation_m - 1e-9) << mode;
    EXPECT_GE(run.connected_frac, 0.99) << mode;
  }
}

}  // namespace
}  // namespace uav
