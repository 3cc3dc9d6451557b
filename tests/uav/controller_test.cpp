#include "uav/controller.h"
#include "uav/controller_registry.h"
#include "uav/controllers/channel_switching.h"
#include "uav/controllers/qos.h"
#include "uav/controllers/static.h"

#include "frozen_step.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace uav {
namespace {

using namespace testing;

TEST(Control, StaticModeNeverMoves) {
  SwarmParams control;
  control.control.mode = "static";
  Frozen f = no_users(make_state({{0, 0}, {50, 0}}));  // 50 m < d: the lattice would push them apart
  EXPECT_GT(controls_of(f).total.norm(), 0.0);
  EXPECT_EQ(controls_of(f, control).total.norm(), 0.0);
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

// A controller of a user's: a constant push east, with one declared key.
class ConstantPush : public Controller {
 public:
  explicit ConstantPush(const ControllerSetup& setup) : accel_mps2_(setup.options.real("accel_mps2")) {}
  static std::string description() { return "Pushes every UAV east (a test controller)."; }
  static std::vector<ControllerKey> keys() {
    ControllerKey k;
    k.name = "accel_mps2";
    k.unit = "m/s²";
    k.default_value = 1.0;
    k.min = 0.0;
    k.max = 10.0;
    k.description = "The push, [0, 10].";
    return {k};
  }
  void control(const ControlView& view, ControlTerms& out) override {
    for (int i = 0; i < view.state.size(); ++i) out.total.col(i) = Eigen::Vector2d(accel_mps2_, 0.0);
  }

 private:
  double accel_mps2_;
};
UAVCOSIM_REGISTER_CONTROLLER("test_constant_push", ConstantPush);

TEST(Registry, TheBuiltInControllersComeFirstInTheirOrderThenTheRegisteredOnes) {
  std::vector<std::string> names;
  for (const ControllerInfo* c : registered_controllers()) names.push_back(c->name);
  ASSERT_GE(names.size(), 6u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
            (std::vector<std::string>{"qos", "flocking", "flocking_switching", "static", "kmeans"}));
  EXPECT_NE(std::find(names.begin(), names.end(), "test_constant_push"), names.end());
  EXPECT_TRUE(find_controller("qos")->builtin);
  EXPECT_FALSE(find_controller("test_constant_push")->builtin);
  EXPECT_EQ(find_controller("swarm"), nullptr);
}

TEST(Registry, AnUnknownModeIsRefusedNamingTheKnownControllers) {
  SwarmParams params;
  params.control.mode = "swarm";
  try {
    (void)make_controller(params, 1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.mode = \"swarm\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("qos, flocking, flocking_switching, static, kmeans"), std::string::npos) << e.what();
  }
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

TEST(Registry, RegisteringANameTwiceOrABadNameIsRefused) {
  EXPECT_THROW(register_controller(detail::controller_info_of<ConstantPush>("test_constant_push")), std::logic_error);
  EXPECT_THROW(register_controller(detail::controller_info_of<ConstantPush>("qos")), std::logic_error);
  EXPECT_THROW(register_controller(detail::controller_info_of<ConstantPush>("Bad-Name")), std::logic_error);
}

TEST(Registry, AUserControllerFliesTheSwarmWithItsKeyOrItsDefault) {
  SwarmParams params;
  params.control.mode = "test_constant_push";
  // Default 1 m/s²: after one 0.1 s step the UAV moves east at 0.1 m/s.
  Swarm with_default(params, make_state({{0, 0}}));
  const Users nobody;
  with_default.evaluate(nobody, 0.0);
  with_default.advance(0.1);
  EXPECT_NEAR(with_default.state().velocities_mps(0, 0), 0.1, 1e-12);
  params.control.options["test_constant_push"]["accel_mps2"] = 3.0;
  Swarm with_key(params, make_state({{0, 0}}));
  with_key.evaluate(nobody, 0.0);
  with_key.advance(0.1);
  EXPECT_NEAR(with_key.state().velocities_mps(0, 0), 0.3, 1e-12);
  EXPECT_EQ(with_key.state().velocities_mps(1, 0), 0.0);
}

TEST(Registry, OwnKeysAreCheckedByTheirDeclarationWhicheverControllerIsSelected) {
  SwarmParams params;  // mode qos: the push's keys are still checked (a sweep mixes modes)
  params.control.options["test_constant_push"]["accel_mps2"] = 11.0;
  try {
    params.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.test_constant_push.accel_mps2 = 11.0: must be in [0.0, 10.0]"),
              std::string::npos)
        << e.what();
  }
  params.control.options["test_constant_push"] = {{"accel_mps2", std::string("fast")}};
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params.control.options["test_constant_push"] = {{"acel_mps2", 2.0}};
  try {
    params.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("its keys: accel_mps2"), std::string::npos) << e.what();
  }
  params.control.options.clear();
  params.control.options["nosuch"]["x"] = 1.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params.control.options.clear();
  params.control.options["test_constant_push"]["accel_mps2"] = std::int64_t{2};  // an integer is a number
  EXPECT_NO_THROW(params.validate());
}

TEST(Registry, BuiltInKeysAreBoundToTheirParameterFields) {
  const ControllerInfo* kmeans = find_controller("kmeans");
  const ControllerKey* key = find_key(*kmeans, "replan_interval_s");
  ASSERT_NE(key, nullptr);
  SwarmParams params;
  key->set(params, 4.0);
  EXPECT_EQ(params.kmeans.replan_interval_s, 4.0);
  EXPECT_EQ(std::get<double>(key->get(params)), 4.0);
  EXPECT_EQ(key->default_text(), "10.0");
  const ControllerKey* attraction = find_key(*find_controller("qos"), "attraction");
  attraction->set(params, std::string("constant"));
  EXPECT_EQ(params.qos.attraction, AttractionWeight::constant);
  EXPECT_THROW((void)attraction->checked(std::string("strong"), "control.attraction"), std::invalid_argument);
}

// A controller that returns what it is told to, for the swarm's checks.
class Scripted : public Controller {
 public:
  Eigen::Matrix2Xd input;
  std::vector<ChannelSwitch> requests;
  std::vector<double> channel_times_s, control_times_s;
  std::vector<Eigen::Matrix2Xd> seen_positions_m;
  void choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches) override {
    channel_times_s.push_back(view.time_s);
    seen_positions_m.push_back(view.state.positions_m);
    switches = requests;
  }
  double power_at_100m_mw = -1.0;
  void control(const ControlView& view, ControlTerms& out) override {
    if (view.power) power_at_100m_mw = view.power->at_sq(100.0 * 100.0);
    control_times_s.push_back(view.time_s);
    seen_positions_m.push_back(view.state.positions_m);
    out.total = input;
  }
};

struct ScriptedSwarm {
  Scripted* controller;
  Swarm swarm;
};

ScriptedSwarm scripted_swarm(int uavs, int channels = 2) {
  auto controller = std::make_unique<Scripted>();
  Scripted* raw = controller.get();
  raw->input = Eigen::Matrix2Xd::Zero(2, uavs);
  SwarmParams params;
  params.radio.channels = channels;
  Eigen::Matrix2Xd at(2, uavs);
  for (int i = 0; i < uavs; ++i) at.col(i) = Eigen::Vector2d(100.0 * i, 0.0);
  return {raw, Swarm(params, SwarmState::at_rest(at), std::move(controller))};
}

std::string error_of_one_step(Swarm& swarm) {
  const Users nobody;
  try {
    swarm.evaluate(nobody, 1.0);
    swarm.advance(0.1);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SwarmChecksTheController, BothCallsSeeTheSameFrozenStateBeforeAnyoneMoves) {
  auto [controller, swarm] = scripted_swarm(2);
  controller->input.col(0) = Eigen::Vector2d(2.0, 0.0);
  const Users nobody;
  for (int step = 0; step < 3; ++step) {
    swarm.evaluate(nobody, 0.1 * step);
    swarm.advance(0.1);
  }
  EXPECT_EQ(controller->channel_times_s, controller->control_times_s);
  ASSERT_EQ(controller->seen_positions_m.size(), 6u);
  for (std::size_t k = 0; k < 6; k += 2) EXPECT_EQ(controller->seen_positions_m[k], controller->seen_positions_m[k + 1]);
  EXPECT_GT(swarm.state().positions_m(0, 0), 0.0);  // and its input was integrated
  // The link budget the rates were computed with.
  const SwarmParams defaults;
  EXPECT_EQ(controller->power_at_100m_mw, ReceivedPowerTable(defaults.radio, defaults.fleet.altitude_m).at_sq(1e4));
}

TEST(SwarmChecksTheController, AWrongShapeIsRefusedNamingTheController) {
  auto [controller, swarm] = scripted_swarm(3);
  controller->input = Eigen::Matrix2Xd::Zero(2, 2);
  EXPECT_NE(error_of_one_step(swarm).find("returned a control input of 2 x 2, not 2 x 3"), std::string::npos);
}

TEST(SwarmChecksTheController, ANonFiniteInputOfAnAliveUavIsRefusedAFailedUavsIsIgnored) {
  auto [controller, swarm] = scripted_swarm(2);
  controller->input(0, 1) = std::nan("");
  EXPECT_NE(error_of_one_step(swarm).find("non-finite control input for UAV 1"), std::string::npos);
  swarm.fail({1});
  EXPECT_EQ(error_of_one_step(swarm), "");
  EXPECT_EQ(swarm.state().positions_m.col(1), Eigen::Vector2d(100.0, 0.0));
}

TEST(SwarmChecksTheController, SwitchesToAFailedUavOrAChannelOutOfRangeAreRefused) {
  auto [controller, swarm] = scripted_swarm(2, 2);
  controller->requests = {{0, 0, 2, 1.0}};
  EXPECT_NE(error_of_one_step(swarm).find("to channel 2, outside [0, radio.channels = 2)"), std::string::npos);
  controller->requests = {{5, 0, 1, 1.0}};
  EXPECT_NE(error_of_one_step(swarm).find("UAV 5, which does not exist"), std::string::npos);
  swarm.fail({1});
  controller->requests = {{1, 0, 1, 1.0}};
  EXPECT_NE(error_of_one_step(swarm).find("UAV 1, which has failed"), std::string::npos);
  controller->requests = {{0, 0, 1, 1.0}};
  EXPECT_EQ(error_of_one_step(swarm), "");
  EXPECT_EQ(swarm.state().channels[0], 1);  // applied in advance()
}

TEST(ChannelSwitchingController, AddsExactlyAlgorithm1sDecisionsToAnyController) {
  // A premium user far below target whose rate never improves, served by UAV 0 on channel 0.
  Users users = make_users({{0, 0, P, 100}});
  SwarmState state = make_state({{0, 0}, {150, 0}});
  Association association;
  association.serving_uav = {0};
  association.nearest_uav = {0};
  association.candidates = {1, 0};
  association.served = {1, 0};
  UserQos qos;
  qos.rate_mbps = {10.0};
  qos.satisfied = {0};
  qos.sinr_db = {0.0};
  const SwarmParams params;
  ChannelSwitchingController wrapped(std::make_unique<StaticController>(), params.channel_switching, 2);
  ChannelSwitcher bare(2, params.channel_switching);
  int switched = 0;
  for (int step = 0; step <= 100; ++step) {
    const double t = 0.1 * step;
    const ControlView view{t, t, users, state, association, qos, params.fleet, params.dynamics, params.radio, 1};
    std::vector<ChannelSwitch> from_wrapped;
    wrapped.choose_channels(view, from_wrapped);
    const std::vector<ChannelSwitch> from_bare = bare.decide(t, users, association, qos, 2, state, FleetParams{});
    ASSERT_EQ(from_wrapped.size(), from_bare.size()) << t;
    for (std::size_t k = 0; k < from_bare.size(); ++k) {
      EXPECT_EQ(from_wrapped[k].uav, from_bare[k].uav);
      EXPECT_EQ(from_wrapped[k].to_channel, from_bare[k].to_channel);
    }
    switched += static_cast<int>(from_wrapped.size());
    apply_switches(from_wrapped, state);
    ControlTerms terms;
    terms.reset(2);
    wrapped.control(view, terms);
    EXPECT_EQ(terms.total.norm(), 0.0);  // the inner (static) controller's input, untouched
  }
  EXPECT_EQ(switched, 1);
  EXPECT_EQ(state.channels[0], 1);
}

TEST(ChannelSwitchingController, TheRegisteredQosControllerIsThePapersWrappedInAlgorithm1) {
  const SwarmParams params;
  const std::unique_ptr<Controller> qos = make_controller(params, 3);
  const auto* wrapped = dynamic_cast<const ChannelSwitchingController*>(qos.get());
  ASSERT_NE(wrapped, nullptr);
  EXPECT_NE(dynamic_cast<const QosController*>(&wrapped->inner()), nullptr);
}

TEST(UsersInRange, AreThoseWithinTheHorizontalReachOfEachAliveUavInIndexOrder) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-600.0, 600.0);
  Users users;
  users.positions_m.resize(2, 400);
  for (int k = 0; k < 400; ++k) {
    users.positions_m.col(k) = Eigen::Vector2d(coord(rng), coord(rng));
    users.classes.push_back(k % 3 == 0 ? P : R);
    users.target_rate_mbps.push_back(10.0);
  }
  SwarmState state = make_state({{0, 0}, {300, 300}, {-400, 100}});
  state.alive[2] = 0;
  const FleetParams fleet;  // r = 300 m at H = 100 m: a horizontal reach of sqrt(300² − 100²) = 282.8 m
  const UsersInRange in_range = users_in_range(users, state, fleet);
  const double reach_m = std::sqrt(300.0 * 300.0 - 100.0 * 100.0);
  for (int i = 0; i < 3; ++i) {
    std::vector<int> expected;
    for (int k = 0; k < 400; ++k)
      if (state.alive[static_cast<std::size_t>(i)] && (users.positions_m.col(k) - state.positions_m.col(i)).norm() <= reach_m)
        expected.push_back(k);
    const std::vector<int> got(in_range.users.begin() + in_range.offsets[static_cast<std::size_t>(i)],
                               in_range.users.begin() + in_range.offsets[static_cast<std::size_t>(i) + 1]);
    EXPECT_EQ(got, expected) << "UAV " << i;
    EXPECT_EQ(in_range.count(i), static_cast<int>(expected.size()));
  }
  EXPECT_GT(in_range.count(0), 10);
  EXPECT_EQ(in_range.count(2), 0);  // failed
}

}  // namespace
}  // namespace uav
