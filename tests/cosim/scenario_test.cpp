// The scenario loader, without SUMO: keys, defaults, overrides and the messages of bad files.

#include "cosim/scenario.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <map>

namespace cosim {
namespace {

using testing::fresh_dir;
using testing::source_dir;
using testing::write_file;

std::string error_of(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    (void)load_scenario(file, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

const char* minimal = "[sumo]\nconfig = \"x.sumocfg\"\n";

TEST(Scenario, AMinimalFileTakesTable1DefaultsAndResolvesTheConfigAgainstItsFolder) {
  const auto dir = fresh_dir("scenario-minimal");
  const Scenario s = load_scenario(write_file(dir, "s.toml", minimal));
  EXPECT_EQ(s.sumo.config, dir / "x.sumocfg");
  EXPECT_EQ(s.swarm.radio.tx_power_dbm, 37.0);
  EXPECT_EQ(s.swarm.fleet.capacity, 80);
  EXPECT_EQ(s.swarm.control.mode, "qos");
  EXPECT_EQ(s.uav_count, 15);
  const nlohmann::json resolved = s.resolved();
  EXPECT_EQ(resolved["radio"]["bandwidth_hz"], 15.0e6);
  EXPECT_EQ(resolved["control"]["mode"], "qos");
  EXPECT_EQ(resolved["uav"]["count"], 15);
}

TEST(Scenario, OverridesWinOverTheFileAndTakeTomlValuesOrBareWords) {
  const auto dir = fresh_dir("scenario-overrides");
  const auto file = write_file(dir, "s.toml", std::string(minimal) + "[uav]\ncount = 4\n");
  const Scenario s = load_scenario(file, {"uav.count=7", "control.mode=flocking", "radio.noise_dbm=-90.5",
                                          "sumo.extra_args=[\"--begin\", \"10\"]"});
  EXPECT_EQ(s.uav_count, 7);
  EXPECT_EQ(s.swarm.control.mode, "flocking");
  EXPECT_EQ(s.swarm.radio.noise_dbm, -90.5);
  EXPECT_EQ(s.sumo.extra_args, (std::vector<std::string>{"--begin", "10"}));
}

TEST(Scenario, AnUnknownKeyIsRefusedWithItsLineAndTheKnownKeys) {
  const auto dir = fresh_dir("scenario-unknown");
  const std::string message = error_of(write_file(dir, "s.toml", std::string(minimal) + "[radio]\ntx_power_dbw = 7\n"));
  EXPECT_NE(message.find("s.toml:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("tx_power_dbw"), std::string::npos) << message;
  EXPECT_NE(message.find("tx_power_dbm"), std::string::npos) << message;  // the list of known keys
  EXPECT_NE(error_of(write_file(dir, "t.toml", std::string(minimal) + "[radios]\nx = 1\n")).find("[radios]"), std::string::npos);
  EXPECT_NE(error_of(write_file(dir, "u.toml", minimal), {"uav.colour=3"}).find("--set uav.colour=3"), std::string::npos);
}

TEST(Scenario, ATomlSyntaxErrorNamesLineAndColumn) {
  const auto dir = fresh_dir("scenario-syntax");
  const std::string message = error_of(write_file(dir, "s.toml", std::string(minimal) + "[uav]\ncount = = 3\n"));
  EXPECT_NE(message.find("s.toml:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("TOML syntax error"), std::string::npos) << message;
}

TEST(Scenario, OutOfRangeAndMistypedValuesNameTheKey) {
  const auto dir = fresh_dir("scenario-range");
  auto with = [&](const std::string& extra) { return error_of(write_file(dir, "s.toml", std::string(minimal) + extra)); };
  EXPECT_NE(with("[radio]\nbandwidth_hz = -1.0\n").find("radio.bandwidth_hz"), std::string::npos);
  EXPECT_NE(with("[radio]\nbandwidth_hz = -1.0\n").find("s.toml:4:"), std::string::npos);
  EXPECT_NE(with("[uav]\nmin_separation_m = 300.0\n").find("uav.min_separation_m"), std::string::npos);
  EXPECT_NE(with("[uav]\ncount = -2\n").find("[uav] count"), std::string::npos);
  EXPECT_NE(with("[uav]\ncount = 2.5\n").find("must be an integer"), std::string::npos);
  EXPECT_NE(with("[radio]\nnoise_dbm = \"loud\"\n").find("must be a number"), std::string::npos);
  EXPECT_NE(with("[run]\nrecord_users_every_s = 0.25\n").find("whole number of SUMO steps"), std::string::npos);
  EXPECT_NE(with("[control]\nmode = \"swarm\"\n").find("control.mode"), std::string::npos);
  EXPECT_NE(with("[uav]\ninitial = \"explicit\"\ncount = 2\ninitial_positions_m = [[0, 0]]\n").find("initial_positions_m"),
            std::string::npos);
}

TEST(ScenarioControllerKeys, BuiltInKeysStayFlatInControlAndAreValidWithEveryMode) {
  const auto dir = fresh_dir("scenario-controller-keys");
  // Keys of kmeans and qos beside mode = "static": accepted and recorded (a sweep mixes modes).
  const auto file = write_file(dir, "s.toml", std::string(minimal) + "[control]\nmode = \"static\"\nreplan_interval_s = 5\n");
  const Scenario s = load_scenario(file, {"control.attraction=constant", "control.gamma_velocity_gain_per_s=2.5"});
  EXPECT_EQ(s.swarm.control.mode, "static");
  EXPECT_EQ(s.swarm.kmeans.replan_interval_s, 5.0);
  EXPECT_EQ(s.swarm.qos.attraction, uav::AttractionWeight::constant);
  EXPECT_EQ(s.swarm.flocking.gamma_velocity_gain_per_s, 2.5);
  const nlohmann::json resolved = s.resolved();
  EXPECT_EQ(resolved["control"]["replan_interval_s"], 5.0);
  EXPECT_EQ(resolved["control"]["attraction"], "constant");
  EXPECT_EQ(resolved["control"]["gamma_velocity_gain_per_s"], 2.5);
  // The reading sets the qos controller's choices; its own keys override it in any order.
  const Scenario robust = load_scenario(file, {"control.user_terms=sum", "control.reading=robust"});
  EXPECT_EQ(robust.swarm.qos.user_terms, uav::UserTermWeighting::sum);
  EXPECT_EQ(robust.swarm.qos.attraction, uav::AttractionWeight::constant);
  EXPECT_EQ(robust.resolved()["control"]["seek_speed_mps"], 12.0);
}

TEST(ScenarioControllerKeys, AKeyNoControllerKnowsIsRefusedNamingTheKnownOnes) {
  const auto dir = fresh_dir("scenario-controller-unknown");
  const auto file = write_file(dir, "s.toml", std::string(minimal) + "[control]\nreplan_intervl_s = 5\n");
  const std::string message = error_of(file);
  EXPECT_NE(message.find("s.toml:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("replan_intervl_s is not a known key"), std::string::npos) << message;
  for (const char* known : {"replan_interval_s", "c2_regular", "gamma_velocity_gain_per_s", "epsilon"})
    EXPECT_NE(message.find(known), std::string::npos) << known << ": " << message;
  EXPECT_NE(error_of(write_file(dir, "t.toml", minimal), {"control.attraction=strong"}).find("\"qos\", \"constant\""),
            std::string::npos);
  const std::string mode = error_of(write_file(dir, "u.toml", minimal), {"control.mode=greedyy"});
  EXPECT_NE(mode.find("not a known controller (known: qos, flocking, flocking_switching, static, kmeans"), std::string::npos) << mode;
  EXPECT_NE(mode.find("--set control.mode=greedyy"), std::string::npos) << mode;
}

TEST(ScenarioControllerKeys, EveryControllersKeysAreListedWithTheirController) {
  std::map<std::string, std::string> controller_of;
  for (const ScenarioKey& k : scenario_keys())
    if (k.section == "control") controller_of[k.key] = k.controller;
  EXPECT_EQ(controller_of.at("replan_interval_s"), "kmeans");
  EXPECT_EQ(controller_of.at("c2_regular"), "qos");
  EXPECT_EQ(controller_of.at("gamma_velocity_gain_per_s"), "flocking");
  EXPECT_EQ(controller_of.at("epsilon"), "");  // shared
  EXPECT_EQ(controller_of.at("switch_interval_s"), "");  // Algorithm 1, for any controller
}

TEST(Scenario, FailuresThatLeaveNoUavAreRefused) {
  const auto dir = fresh_dir("scenario-failures");
  auto with = [&](const std::string& extra) { return error_of(write_file(dir, "s.toml", std::string(minimal) + extra)); };
  EXPECT_NE(with("[uav]\ncount = 2\n[[failures]]\ntime_s = 1.0\nuav_ids = [0, 1]\n").find("fail all 2 UAVs"),
            std::string::npos);
  EXPECT_NE(with("[[failures]]\ntime_s = 1.0\nfraction = 0.6\n[[failures]]\ntime_s = 2.0\nfraction = 0.6\n").find("fail all"),
            std::string::npos);
  EXPECT_NE(with("[[failures]]\ntime_s = 1.0\n").find("exactly one of fraction and uav_ids"), std::string::npos);
  EXPECT_NE(with("[[failures]]\ntime_s = 1.0\nuav_ids = [99]\n").find("does not exist"), std::string::npos);
  EXPECT_NE(with("[[failures]]\nwhen = 1.0\nfraction = 0.1\n").find("when"), std::string::npos);
}

TEST(Scenario, FailureOverridesChangeTheNthEventOrAddTheNextOne) {
  const auto dir = fresh_dir("scenario-failure-overrides");
  const auto file = write_file(dir, "s.toml", std::string(minimal) + "[[failures]]\ntime_s = 15.0\nfraction = 0.3\n");
  const Scenario moved = load_scenario(file, {"failures.0.time_s=150"});
  ASSERT_EQ(moved.failures.size(), 1u);
  EXPECT_EQ(moved.failures[0].time_s, 150.0);
  EXPECT_EQ(moved.failures[0].fraction, 0.3);
  // uav_ids replaces the fraction (and the other way round): still exactly one of the two.
  const Scenario by_id = load_scenario(file, {"failures.0.uav_ids=[2, 5]"});
  EXPECT_EQ(by_id.failures[0].uav_ids, (std::vector<int>{2, 5}));
  EXPECT_EQ(by_id.failures[0].time_s, 15.0);
  EXPECT_EQ(load_scenario(file, {"failures.0.uav_ids=[2]", "failures.0.fraction=0.1"}).failures[0].uav_ids.size(), 0u);
  // The next index adds an event, given its time and one of fraction and uav_ids, in any order.
  const Scenario added = load_scenario(file, {"failures.1.fraction=0.2", "failures.1.time_s=40"});
  ASSERT_EQ(added.failures.size(), 2u);
  EXPECT_EQ(added.failures[1].time_s, 40.0);
  EXPECT_EQ(added.failures[1].fraction, 0.2);
  const nlohmann::json resolved = added.resolved();
  EXPECT_EQ(resolved["failures"].size(), 2u);
  // What is wrong is named, with the --set that did it.
  EXPECT_NE(error_of(file, {"failures.2.time_s=40"}).find("--set failures.2.time_s=40: the scenario has 1 [[failures]] event"),
            std::string::npos);
  EXPECT_NE(error_of(file, {"failures.1.time_s=40"}).find("failures.1 needs exactly one of fraction and uav_ids"),
            std::string::npos);
  EXPECT_NE(error_of(file, {"failures.1.fraction=0.2"}).find("time_s is missing for the new event failures.1"),
            std::string::npos);
  EXPECT_NE(error_of(file, {"failures.0.when=3"}).find("expected failures.<N>.<field>=value"), std::string::npos);
  EXPECT_NE(error_of(file, {"failures.x.time_s=3"}).find("expected failures.<N>.<field>=value"), std::string::npos);
  EXPECT_NE(error_of(file, {"failures.0.time_s=soon"}).find("[failures] time_s must be a number"), std::string::npos);
  EXPECT_NE(error_of(file, {"failures.0.time_s=-1"}).find("time_s"), std::string::npos);  // the schedule's own check
  // run.failures = false still drops them all, the added one too.
  EXPECT_TRUE(load_scenario(file, {"failures.1.fraction=0.2", "failures.1.time_s=40", "run.failures=false"}).failures.empty());
}

TEST(Scenario, AMissingFileOrMissingConfigIsNamed) {
  EXPECT_NE(error_of("/nonexistent/s.toml").find("/nonexistent/s.toml: scenario file not found"), std::string::npos);
  const auto dir = fresh_dir("scenario-noconfig");
  EXPECT_NE(error_of(write_file(dir, "s.toml", "[uav]\ncount = 3\n")).find("[sumo] config is missing"), std::string::npos);
}

TEST(Scenario, InitialPlacementIsDeterministicAndInsideTheBox) {
  const auto dir = fresh_dir("scenario-placement");
  const auto file = write_file(dir, "s.toml", std::string(minimal) + "[uav]\ninitial_box_m = [10.0, 20.0, 110.0, 70.0]\n");
  const uav::SwarmState a = load_scenario(file).initial_state();
  const uav::SwarmState b = load_scenario(file).initial_state();
  EXPECT_EQ(a.positions_m, b.positions_m);
  EXPECT_GE(a.positions_m.row(0).minCoeff(), 10.0);
  EXPECT_LE(a.positions_m.row(0).maxCoeff(), 110.0);
  EXPECT_GE(a.positions_m.row(1).minCoeff(), 20.0);
  EXPECT_LE(a.positions_m.row(1).maxCoeff(), 70.0);
  const uav::SwarmState g = load_scenario(file, {"uav.initial=grid", "uav.count=4"}).initial_state();
  // 4 UAVs in a 100 m x 50 m box: ceil(sqrt(4 · 100/50)) = 3 columns, 2 rows, at the cells' centres.
  EXPECT_NEAR((g.positions_m.col(0) - Eigen::Vector2d(10.0 + 100.0 / 6, 20.0 + 50.0 / 4)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((g.positions_m.col(2) - Eigen::Vector2d(10.0 + 500.0 / 6, 20.0 + 50.0 / 4)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((g.positions_m.col(3) - Eigen::Vector2d(10.0 + 100.0 / 6, 20.0 + 150.0 / 4)).norm(), 0.0, 1e-12);
}

TEST(Scenario, EveryShippedScenarioFileLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(source_dir() / "routes")) {
    // Sweep files (*.sweep.toml) are planned by SweepFiles.EveryShippedSweepPlans.
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".toml" || name.ends_with(".sweep.toml")) continue;
    EXPECT_NO_THROW((void)load_scenario(entry.path())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
}

TEST(Scenario, DocsScenarioMdDocumentsEveryKey) {
  const std::string docs = testing::read_text(source_dir() / "docs/scenario.md");
  ASSERT_FALSE(docs.empty());
  for (const ScenarioKey& k : scenario_keys())
    EXPECT_NE(docs.find("`" + k.key + "`"), std::string::npos) << "[" << k.section << "] " << k.key;
}

}  // namespace
}  // namespace cosim
