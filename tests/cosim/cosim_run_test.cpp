// End-to-end runs of the uavcosim binary against real SUMO: outputs, determinism, classes from route
// params, persons joining and leaving, failures, and what bad input does.

#include "cosim/scenario.h"
#include "uav/swarm.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace cosim {
namespace {

using namespace testing;

const std::string walk_scenario = fixture("scenarios/walk.toml").string();

CommandResult run_walk(const std::filesystem::path& out, const std::string& extra = "") {
  return run_uavcosim("run '" + walk_scenario + "' --out '" + out.string() + "' " + extra);
}

TEST(CosimRun, WritesEveryOutputAndASummaryThatSaysComplete) {
  const auto out = fresh_dir("run-outputs");
  const CommandResult r = run_walk(out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"timeseries.csv", "uavs.csv", "users.csv", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  EXPECT_FALSE(std::filesystem::exists(out / "users.csv.partial"));
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["status"], "complete");
  EXPECT_NE(s["sumo_version"].get<std::string>().find("1.15"), std::string::npos);
  EXPECT_EQ(s["seed"], 42);
  EXPECT_EQ(s["config"]["uav"]["count"], 3);
  EXPECT_EQ(s["config"]["qos"]["premium_target_mbps"], 100.0);
  EXPECT_EQ(s["config"]["radio"]["tx_power_dbm"], 37.0);  // defaults are resolved too
  EXPECT_EQ(s["steps"], 200);
  EXPECT_TRUE(s["time_averaged"]["premium"].contains("fulfilment"));
  EXPECT_GT(s["wall_time_s"]["sumo"].get<double>(), 0.0);
  EXPECT_GT(s["wall_time_s"]["swarm"].get<double>(), 0.0);
  // The header of every CSV is the documented one.
  EXPECT_EQ(read_csv(out / "timeseries.csv")[0].size(), 14u);
  EXPECT_EQ(read_csv(out / "uavs.csv")[0],
            (std::vector<std::string>{"time_s", "uav_id", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "channel", "alive", "n_users"}));
  EXPECT_EQ(read_csv(out / "users.csv")[0],
            (std::vector<std::string>{"time_s", "person_id", "class", "x_m", "y_m", "uav_id", "channel", "sinr_db",
                                      "rate_mbps", "target_mbps"}));
}

TEST(CosimRun, TheSameSeedGivesByteIdenticalCsvsWhateverTheThreadCountAndWithOrWithoutOverlap) {
  const auto a = fresh_dir("run-determinism-a");
  const auto b = fresh_dir("run-determinism-b");
  const auto d = fresh_dir("run-determinism-d");
  ASSERT_EQ(run_walk(a, "--set run.threads=1").exit_code, 0);
  ASSERT_EQ(run_walk(b, "--set run.threads=2").exit_code, 0);
  // The loop's sequential order on one thread (what a sweep's runs use) writes the same bytes.
  ASSERT_EQ(run_walk(d, "--set run.threads=1 --set run.overlap_sumo=false").exit_code, 0);
  for (const char* name : {"timeseries.csv", "uavs.csv", "users.csv"}) {
    const std::string first = read_text(a / name);
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, read_text(b / name)) << name;
    EXPECT_EQ(first, read_text(d / name)) << name;
  }
  EXPECT_EQ(read_json(d / "summary.json")["config"]["run"]["overlap_sumo"], false);
  EXPECT_EQ(read_json(a / "summary.json")["config"]["run"]["overlap_sumo"], true);
  const auto c = fresh_dir("run-determinism-c");
  ASSERT_EQ(run_walk(c, "--set sumo.seed=43").exit_code, 0);
  EXPECT_NE(read_text(a / "users.csv"), read_text(c / "users.csv"));  // SUMO's seed sets walking speeds
}

TEST(CosimRun, ClassesAndTargetsComeFromTheRouteFilesVTypeParams) {
  const auto out = fresh_dir("run-classes");
  ASSERT_EQ(run_walk(out).exit_code, 0);
  std::map<std::string, std::pair<std::string, std::string>> seen;  // id -> (class, target)
  for (const auto& row : read_csv(out / "users.csv")) {
    if (row[0] == "time_s") continue;
    seen[row[1]] = {row[2], row[9]};
  }
  EXPECT_EQ(seen["p0"], std::make_pair(std::string("premium"), std::string("100.0000")));
  EXPECT_EQ(seen["v0"], std::make_pair(std::string("premium"), std::string("42.0000")));  // qos.target_mbps
  EXPECT_EQ(seen["r0"], std::make_pair(std::string("regular"), std::string("20.0000")));  // no param: regular
  EXPECT_EQ(seen.size(), 6u);
}

TEST(CosimRun, PersonsJoinAndLeaveMidRun) {
  const auto out = fresh_dir("run-join-leave");
  ASSERT_EQ(run_walk(out, "--set run.duration_s=150").exit_code, 0);
  std::map<std::string, int> users_at;  // time -> users
  for (const auto& row : read_csv(out / "timeseries.csv")) {
    if (row[0] == "time_s") continue;
    users_at[row[0]] = std::stoi(row[1]) + std::stoi(row[2]);
  }
  EXPECT_EQ(users_at["1.000"], 3);    // three depart at t = 0
  EXPECT_EQ(users_at["10.000"], 6);   // three more join at t = 5 s
  EXPECT_LT(users_at["149.000"], 6);  // and walkers arrive and leave
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["persons_seen"], 6);
}

TEST(CosimRun, AScheduledFailureFiresAtItsTime) {
  const auto out = fresh_dir("run-failure");
  ASSERT_EQ(run_walk(out).exit_code, 0);
  std::map<std::string, std::string> alive_of_uav1;
  for (const auto& row : read_csv(out / "uavs.csv"))
    if (row[1] == "1") alive_of_uav1[row[0]] = row[8];
  EXPECT_EQ(alive_of_uav1["2.900"], "1");
  EXPECT_EQ(alive_of_uav1["3.000"], "0");
  EXPECT_EQ(alive_of_uav1["20.000"], "0");
  const nlohmann::json s = read_json(out / "summary.json");
  ASSERT_EQ(s["failures_fired"].size(), 1u);
  EXPECT_NEAR(s["failures_fired"][0]["time_s"].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(s["failures_fired"][0]["uav_ids"], nlohmann::json::array({1}));
  // A failed UAV serves nobody.
  for (const auto& row : read_csv(out / "users.csv"))
    if (row[0] != "time_s" && std::stod(row[0]) >= 3.0) {
      EXPECT_NE(row[5], "1");
    }
}

TEST(CosimRun, RecordedRatesFollowFromThePositionsRecordedAtTheSameTime) {
  const auto out = fresh_dir("run-consistency");
  ASSERT_EQ(run_walk(out).exit_code, 0);
  const Scenario scenario = load_scenario(walk_scenario);
  std::map<std::string, std::vector<std::vector<std::string>>> uavs_at, users_at;
  for (const auto& row : read_csv(out / "uavs.csv"))
    if (row[0] != "time_s") uavs_at[row[0]].push_back(row);
  for (const auto& row : read_csv(out / "users.csv"))
    if (row[0] != "time_s") users_at[row[0]].push_back(row);
  int checked = 0;
  for (const auto& [time, user_rows] : users_at) {
    const auto& uav_rows = uavs_at.at(time);
    Eigen::Matrix2Xd p(2, static_cast<Eigen::Index>(uav_rows.size()));
    for (std::size_t i = 0; i < uav_rows.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = Eigen::Vector2d(std::stod(uav_rows[i][2]), std::stod(uav_rows[i][3]));
    uav::SwarmState state = uav::SwarmState::at_rest(p);
    for (std::size_t i = 0; i < uav_rows.size(); ++i) {
      state.channels[i] = std::stoi(uav_rows[i][7]);
      state.alive[i] = static_cast<std::uint8_t>(std::stoi(uav_rows[i][8]));
    }
    uav::Users users;
    users.positions_m.resize(2, static_cast<Eigen::Index>(user_rows.size()));
    for (std::size_t k = 0; k < user_rows.size(); ++k) {
      users.positions_m.col(static_cast<Eigen::Index>(k)) = Eigen::Vector2d(std::stod(user_rows[k][3]), std::stod(user_rows[k][4]));
      users.classes.push_back(user_rows[k][2] == "premium" ? uav::UserClass::premium : uav::UserClass::regular);
      users.target_rate_mbps.push_back(std::stod(user_rows[k][9]));
    }
    uav::Association association;
    uav::associate(users, state, scenario.swarm.fleet, association);
    const uav::ReceivedPowerTable power(scenario.swarm.radio, scenario.swarm.fleet.altitude_m);
    uav::UserQos qos;
    uav::compute_rates(users, state, association, scenario.swarm.radio, power, qos);
    for (std::size_t k = 0; k < user_rows.size(); ++k) {
      const std::string& serving = user_rows[k][5];
      EXPECT_EQ(serving.empty() ? -1 : std::stoi(serving), association.serving_uav[k]) << time << " " << user_rows[k][1];
      // Positions are written to the millimetre: rates agree to a few kbit/s.
      EXPECT_NEAR(std::stod(user_rows[k][8]), qos.rate_mbps[k], 0.01) << time << " " << user_rows[k][1];
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(CosimRun, ARunWithNoPersonsYetHasDefinedMetricsAndNoNaN) {
  const auto dir = fresh_dir("run-empty");
  const auto scenario = write_file(dir, "late.toml",
                                   "[sumo]\nconfig = \"" + fixture("late/late.sumocfg").string() +
                                       "\"\n[run]\nduration_s = 5.0\n[uav]\ncount = 2\n");
  const CommandResult r = run_uavcosim("run '" + scenario.string() + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string timeseries = read_text(dir / "out/timeseries.csv");
  EXPECT_EQ(timeseries.find("nan"), std::string::npos);
  EXPECT_NE(timeseries.find("5.000,0,0,0.000000,0.000000,0.0000,0.0000"), std::string::npos) << timeseries.substr(0, 400);
  const nlohmann::json s = read_json(dir / "out/summary.json");
  EXPECT_EQ(s["final"]["premium"]["satisfied_frac"], 0.0);
  EXPECT_EQ(s["time_averaged"]["regular"]["steps_with_users"], 0);
  EXPECT_EQ(s["persons_seen"], 0);
}

TEST(CosimRun, PaperTargetsAreReportedInfeasible) {
  const auto out = fresh_dir("run-infeasible");
  const CommandResult r = run_walk(out, "--set qos.premium_target_mbps=300 --set run.duration_s=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("premium target 300.0 Mbps exceeds the best rate any user can get (191.5 Mbps)"),
            std::string::npos)
      << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_FALSE(s["link_budget"]["premium"]["feasible"].get<bool>());
  EXPECT_TRUE(s["link_budget"]["regular"]["feasible"].get<bool>());
  EXPECT_EQ(s["infeasible_targets_mbps"], nlohmann::json::array({300.0}));

  const CommandResult budget = run_uavcosim("linkbudget '" + (source_dir() / "routes/parade/parade-paper-targets.toml").string() + "'");
  EXPECT_EQ(budget.exit_code, 0);
  EXPECT_NE(budget.output.find("best rate 191.5 Mbps"), std::string::npos) << budget.output;
  EXPECT_NE(budget.output.find("300.0 Mbps INFEASIBLE"), std::string::npos) << budget.output;
}

TEST(CosimRun, FlockingAndStaticModesRunFromTheCommandLine) {
  const auto out = fresh_dir("run-modes");
  ASSERT_EQ(run_walk(out / "static", "--mode static").exit_code, 0);
  const auto rows = read_csv(out / "static/uavs.csv");
  EXPECT_EQ(rows[1][2], "0.000");  // UAV 0 never moves from its explicit start
  EXPECT_EQ(rows[rows.size() - 3][2], "0.000");
  EXPECT_EQ(read_json(out / "static/summary.json")["config"]["control"]["mode"], "static");
  ASSERT_EQ(run_walk(out / "flocking", "--mode flocking").exit_code, 0);
  EXPECT_TRUE(read_json(out / "flocking/summary.json")["channel_switches"].empty());
}

TEST(CosimRun, EveryShippedParadeScenarioRuns) {
  for (const char* scenario : {"routes/parade/parade.toml", "routes/parade/parade-paper-targets.toml", "routes/turn/turn.toml"}) {
    const auto out = fresh_dir(std::string("shipped-") + std::filesystem::path(scenario).stem().string());
    const CommandResult r = run_uavcosim("run '" + (source_dir() / scenario).string() + "' --out '" + out.string() +
                                         "' --quiet --set run.duration_s=20");
    EXPECT_EQ(r.exit_code, 0) << scenario << "\n" << r.output;
    EXPECT_TRUE(has_complete_summary(out)) << scenario;
    const nlohmann::json s = read_json(out / "summary.json");
    EXPECT_GT(s["peak_users"].get<long>(), 50) << scenario;  // the crowd is walking within 20 s
    EXPECT_EQ(s["failures_fired"].size(), 1u) << scenario;   // 30 % of the UAVs at t = 15 s
    EXPECT_EQ(s["final"]["uavs_alive"], 10) << scenario;
  }
}

// routes/paper: the paper's fixed users (static) and the rectangle's crowd walking in SUMO. 16 s takes in
// the failure of 30 % of the UAVs at t = 15 s.
TEST(CosimRun, EveryShippedPaperScenarioRuns) {
  struct Expected {
    const char* scenario;
    long users;
    int failures;
    int uavs_alive;
    bool static_users;
  };
  for (const Expected& e : {Expected{"routes/paper/first-experiment.toml", 3, 0, 2, true},
                            Expected{"routes/paper/first-experiment-walking.toml", 3, 0, 2, false},
                            Expected{"routes/paper/rectangle.toml", 600, 1, 10, true},
                            Expected{"routes/paper/rectangle-paper-targets.toml", 600, 1, 10, true},
                            Expected{"routes/paper/rectangle-walking.toml", 600, 1, 10, false}}) {
    const auto out = fresh_dir(std::string("shipped-") + std::filesystem::path(e.scenario).stem().string());
    const CommandResult r = run_uavcosim("run '" + (source_dir() / e.scenario).string() + "' --out '" + out.string() +
                                         "' --quiet --set run.duration_s=16");
    EXPECT_EQ(r.exit_code, 0) << e.scenario << "\n" << r.output;
    ASSERT_TRUE(has_complete_summary(out)) << e.scenario;
    const nlohmann::json s = read_json(out / "summary.json");
    EXPECT_EQ(s["peak_users"].get<long>(), e.users) << e.scenario;
    EXPECT_EQ(s["failures_fired"].size(), static_cast<std::size_t>(e.failures)) << e.scenario;
    EXPECT_EQ(s["final"]["uavs_alive"], e.uavs_alive) << e.scenario;
    EXPECT_EQ(s["config"]["users"]["source"], e.static_users ? "static" : "sumo") << e.scenario;
  }
  const nlohmann::json paper = read_json(scratch_root() / "shipped-rectangle-paper-targets/summary.json");
  EXPECT_EQ(paper["infeasible_targets_mbps"], nlohmann::json::array({300.0}));
}

// A shipped fixed-users CSV as id -> {class, x_m, y_m}.
std::map<std::string, std::vector<std::string>> fixed_users_of(const std::string& relative_path) {
  std::map<std::string, std::vector<std::string>> fixed;
  for (const auto& row : read_csv(source_dir() / relative_path))
    if (!row.empty() && row[0][0] != '#' && row[0] != "person_id") fixed[row[0]] = {row[1], row[2], row[3]};
  return fixed;
}

// The first experiment's three walkers start where its fixed users stand (first-experiment.users.csv),
// on the row y = 0 whose sidewalk SUMO reports at y = 0, and walk east.
TEST(CosimRun, TheFirstExperimentsWalkersStartWhereItsFixedUsersStandAndWalkEast) {
  auto fixed = fixed_users_of("routes/paper/first-experiment.users.csv");
  ASSERT_EQ(fixed.size(), 3u);
  const auto out = fresh_dir("first-walking-start");
  const CommandResult r = run_uavcosim("run '" + (source_dir() / "routes/paper/first-experiment-walking.toml").string() +
                                       "' --out '" + out.string() + "' --quiet --set run.duration_s=10" +
                                       " --set run.record_users_every_s=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, std::pair<double, double>> first_x, last_x;  // id -> (time, x) of first and last row
  for (const auto& row : read_csv(out / "users.csv")) {
    if (row.empty() || row[0] == "time_s") continue;
    ASSERT_TRUE(fixed.count(row[1])) << "a walker that is not a fixed user: " << row[1];
    EXPECT_EQ(row[2], fixed[row[1]][0]) << row[1];
    EXPECT_NEAR(std::stod(row[4]), std::stod(fixed[row[1]][2]), 1e-6) << row[1];
    const std::pair<double, double> at{std::stod(row[0]), std::stod(row[3])};
    if (!first_x.count(row[1])) first_x[row[1]] = at;
    last_x[row[1]] = at;
  }
  ASSERT_EQ(first_x.size(), 3u);
  for (const auto& [id, first] : first_x) {
    // At most one 0.1 s step of walking (pedestrian speeds are below 2 m/s) before the first row.
    EXPECT_NEAR(first.second, std::stod(fixed[id][1]), 2.0 * first.first + 1e-6) << id;
    const double speed_mps = (last_x[id].second - first.second) / (last_x[id].first - first.first);
    EXPECT_GT(speed_mps, 0.5) << id << " walks east";
    EXPECT_LT(speed_mps, 2.5) << id;
  }
}

// The walking rectangle's persons start where the fixed users of rectangle.users.csv stand: same ids and
// classes, x within one step's walk, y snapped to a row at most 6 m away (scripts/make-paper-crowd.py).
TEST(CosimRun, ThePaperRectanglesWalkersStartWhereItsFixedUsersStand) {
  auto fixed = fixed_users_of("routes/paper/rectangle.users.csv");
  ASSERT_EQ(fixed.size(), 600u);
  const auto out = fresh_dir("paper-walking-start");
  const CommandResult r = run_uavcosim("run '" + (source_dir() / "routes/paper/rectangle-walking.toml").string() +
                                       "' --out '" + out.string() +
                                       "' --quiet --set run.duration_s=0.1 --set run.record_users_every_s=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::set<std::string> seen;
  for (const auto& row : read_csv(out / "users.csv")) {
    if (row[0] == "time_s") continue;
    ASSERT_TRUE(fixed.count(row[1])) << row[1];
    const auto& f = fixed.at(row[1]);
    EXPECT_EQ(row[2], f[0]) << row[1];
    const double dx_m = std::stod(row[3]) - std::stod(f[1]);
    EXPECT_GE(dx_m, 0.0) << row[1];  // walking east, at most 0.1 s of it
    EXPECT_LE(dx_m, 0.3) << row[1];
    EXPECT_LE(std::abs(std::stod(row[4]) - std::stod(f[2])), 6.0 + 0.01) << row[1];
    seen.insert(row[1]);
  }
  EXPECT_EQ(seen.size(), 600u);
}

// The shipped crowd files are what scripts/make-paper-crowd.py writes (it draws with a fixed seed).
TEST(CosimRun, ThePaperCrowdFilesAreWhatTheirScriptWrites) {
  const auto root = fresh_dir("paper-crowd-script");
  const std::string command = "python3 '" + (source_dir() / "scripts/make-paper-crowd.py").string() + "' --root '" +
                              root.string() + "' >/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* file : {"routes/paper/rectangle.users.csv", "routes/paper/rectangle-walking.rou.xml",
                           "networks/paper-rect/paper-rect.nod.xml", "networks/paper-rect/paper-rect.edg.xml"}) {
    const std::string shipped = read_text(source_dir() / file);
    EXPECT_FALSE(shipped.empty()) << file;
    EXPECT_EQ(read_text(root / file), shipped) << file << ": rerun scripts/make-paper-crowd.py (and networks/build.sh paper-rect)";
  }
}

// Bad input: one clear message naming the file and the fault, a non-zero exit, no complete summary.
void expect_refused(const std::string& args, const std::filesystem::path& out, const std::vector<std::string>& phrases) {
  const CommandResult r = run_uavcosim(args);
  EXPECT_NE(r.exit_code, 0) << r.output;
  for (const std::string& phrase : phrases) EXPECT_NE(r.output.find(phrase), std::string::npos) << "want '" << phrase << "' in:\n" << r.output;
  EXPECT_NE(r.output.find("uavcosim: error: "), std::string::npos) << r.output;
  EXPECT_FALSE(has_complete_summary(out));
}

std::string scenario_with_config(const std::filesystem::path& dir, const std::filesystem::path& sumocfg) {
  return write_file(dir, "s.toml", "[sumo]\nconfig = \"" + sumocfg.string() + "\"\n[run]\nduration_s = 2.0\n").string();
}

TEST(CosimBadInput, AMissingSumocfgIsNamed) {
  const auto dir = fresh_dir("bad-missing-cfg");
  const auto s = scenario_with_config(dir, dir / "nowhere.sumocfg");
  expect_refused("run '" + s + "' --out '" + (dir / "out").string() + "'", dir / "out", {"nowhere.sumocfg"});
}

TEST(CosimBadInput, ARouteWithAnUnknownEdgePassesOnSumosMessage) {
  const auto dir = fresh_dir("bad-unknown-edge");
  const auto s = scenario_with_config(dir, fixture("broken/unknown_edge.sumocfg"));
  expect_refused("run '" + s + "' --out '" + (dir / "out").string() + "'", dir / "out", {"unknown_edge", "nowhere"});
}

TEST(CosimBadInput, MalformedRouteXmlAndAMissingNetworkAreNamed) {
  const auto dir = fresh_dir("bad-malformed");
  auto s = scenario_with_config(dir, fixture("broken/malformed.sumocfg"));
  expect_refused("run '" + s + "' --out '" + (dir / "out").string() + "'", dir / "out", {"malformed"});
  s = scenario_with_config(dir, fixture("broken/missing_net.sumocfg"));
  expect_refused("run '" + s + "' --out '" + (dir / "out2").string() + "'", dir / "out2", {"missing_net"});
}

TEST(CosimBadInput, AMalformedSumocfgPassesOnSumosParserMessage) {
  const auto dir = fresh_dir("bad-malformed-config");
  const auto s = scenario_with_config(dir, fixture("broken/malformed_config.sumocfg"));
  expect_refused("run '" + s + "' --out '" + (dir / "out").string() + "'", dir / "out",
                 {"malformed_config.sumocfg", "unterminated start tag", "line/column"});
}

TEST(CosimBadInput, AnInvalidQosClassInTheRouteFileNamesTheVType) {
  const auto dir = fresh_dir("bad-class");
  const auto s = scenario_with_config(dir, fixture("broken/bad_class.sumocfg"));
  expect_refused("run '" + s + "' --out '" + (dir / "out").string() + "'", dir / "out", {"bad_class.sumocfg", "vType 'gold'", "qos.class"});
  EXPECT_TRUE(std::filesystem::exists(dir / "out/summary.json"));
  EXPECT_EQ(read_json(dir / "out/summary.json")["status"], "failed");
}

TEST(CosimBadInput, BadTomlUnknownKeysAndOutOfRangeValuesAreNamed) {
  const auto dir = fresh_dir("bad-toml");
  const auto out = (dir / "out").string();
  write_file(dir, "syntax.toml", "[sumo\nconfig = 1\n");
  expect_refused("run '" + (dir / "syntax.toml").string() + "' --out '" + out + "'", dir / "out", {"syntax.toml:1:", "TOML syntax error"});
  expect_refused("run '" + walk_scenario + "' --out '" + out + "' --set radio.tx_power_dbw=7", dir / "out", {"tx_power_dbw", "not a known key"});
  expect_refused("run '" + walk_scenario + "' --out '" + out + "' --set uav.min_separation_m=500", dir / "out", {"uav.min_separation_m"});
  expect_refused("run '" + walk_scenario + "' --out '" + out + "' --set radio.bandwidth_hz=nan", dir / "out", {"radio.bandwidth_hz"});
  expect_refused("run '" + walk_scenario + "' --out '" + out + "' --set uav.count=0", dir / "out", {"[uav] count"});
  // Out of range, and (a radio whose power grows with distance) the approximate interference sum's bound
  // not holding: both refused when the scenario loads, before anything is written.
  expect_refused("run '" + walk_scenario + "' --out '" + out + "' --set radio.interference_tolerance=0.5", dir / "out",
                 {"radio.interference_tolerance = 0.5", "must be in [0, 0.2]"});
  expect_refused("run '" + walk_scenario + "' --out '" + out +
                     "' --set radio.interference_tolerance=0.05 --set radio.eta_los_db=30",
                 dir / "out", {"radio.interference_tolerance = 0.05", "grow with distance"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));  // not even a failed one: no run began
}

TEST(CosimBadInput, FailuresOfEveryUavAreRefused) {
  const auto dir = fresh_dir("bad-all-failed");
  const auto s = write_file(dir, "s.toml", "[sumo]\nconfig = \"" + fixture("walk/walk.sumocfg").string() +
                                                 "\"\n[uav]\ncount = 2\n[[failures]]\ntime_s = 1.0\nfraction = 1.0\n");
  expect_refused("run '" + s.string() + "' --out '" + (dir / "out").string() + "'", dir / "out", {"s.toml", "fail all 2 UAVs"});
}

TEST(CosimBadInput, ARunRefusedBeforeItStartsLeavesAnEarlierRunsOutputsUntouched) {
  const auto out = fresh_dir("bad-rerun");
  ASSERT_EQ(run_walk(out, "--set run.duration_s=1").exit_code, 0);
  const std::string before = read_text(out / "summary.json");
  const CommandResult r = run_walk(out, "--set sumo.config=\"../broken/unknown_edge.sumocfg\"");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(read_text(out / "summary.json"), before);  // still the earlier run's, with its own config
}

TEST(CosimBadInput, ARunThatFailsMidwayReplacesAnEarlierCompleteSummaryWithAFailedOne) {
  const auto out = fresh_dir("bad-rerun-midway");
  ASSERT_EQ(run_walk(out, "--set run.duration_s=1").exit_code, 0);
  ASSERT_TRUE(has_complete_summary(out));
  const CommandResult r = run_walk(out, "--set sumo.config=\"../broken/bad_class.sumocfg\"");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(has_complete_summary(out));
  EXPECT_FALSE(std::filesystem::exists(out / "users.csv"));  // the old complete CSVs are gone too
}

TEST(CosimBadInput, AKilledRunLeavesNoCompleteSummary) {
  const auto out = fresh_dir("bad-killed");
  // Killed once its outputs are open (not after a fixed time: a loaded machine, or the sanitizer build,
  // may still be loading SUMO then, and a kill before the start would prove nothing). 60 s at most.
  const std::string partial = (out / "timeseries.csv.partial").string();
  // (Appended piece by piece: GCC 12's -Wrestrict misreads a long chain of "literal" + std::string.)
  std::string cmd = uavcosim_command();
  cmd += " run '" + (source_dir() / "routes/parade/parade.toml").string() + "' --out '" + out.string() + "'";
  cmd += " --quiet --set run.duration_s=100000 >/dev/null 2>&1 & pid=$!; i=0; while [ ! -e '";
  cmd += partial;
  cmd += "' ] && [ $i -lt 1200 ] && kill -0 $pid 2>/dev/null; do sleep 0.05; i=$((i+1)); done; kill -KILL $pid 2>/dev/null; wait $pid; echo $?";
  const CommandResult r = run_command(cmd);
  ASSERT_TRUE(std::filesystem::exists(partial)) << "the run had not started (no " << partial << "); exit " << r.output;
  EXPECT_EQ(r.output, "137\n");  // 128 + SIGKILL: it was killed, not ended
  EXPECT_FALSE(has_complete_summary(out));
  EXPECT_FALSE(std::filesystem::exists(out / "timeseries.csv"));  // only the .partial
}

}  // namespace
}  // namespace cosim
