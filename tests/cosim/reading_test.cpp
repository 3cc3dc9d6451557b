// The two readings of the controller against crowds built to break them, with real SUMO: a swarm that
// starts a kilometre away, a crowd that splits in two directions, a crowd that turns a corner. And the
// [control] reading key itself: what it sets, what overrides it, what it refuses.

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cosim {
namespace {

using namespace cosim::testing;
using nlohmann::json;

struct RunOutcome {
  CommandResult command;
  json summary;
  std::filesystem::path dir;
};

RunOutcome run_fixture(const std::string& name, const std::string& scenario, const std::string& sets) {
  RunOutcome run;
  run.dir = fresh_dir(name);
  run.command = run_uavcosim("run '" + fixture("scenarios/" + scenario).string() + "' --out '" + run.dir.string() +
                             "' --quiet " + sets);
  if (run.command.exit_code == 0) run.summary = read_json(run.dir / "summary.json");
  return run;
}

double converged(const RunOutcome& run, const char* user_class, const char* metric) {
  return run.summary["converged"][user_class][metric].get<double>();
}

// The corner crowd stands around (970..1004, 0..50) m in its first minute; this box is 0.9-1.1 km east of it.
constexpr const char* far_east = "--set 'uav.initial_box_m=[1900.0,-100.0,2100.0,100.0]'";

TEST(RobustReading, ASwarmStartingAKilometreAwayFindsAndServesTheCrowd) {
  const RunOutcome run = run_fixture("far-robust", "corner.toml", std::string("--set control.reading=robust ") + far_east);
  ASSERT_EQ(run.command.exit_code, 0) << run.command.output;
  EXPECT_GE(converged(run, "premium", "served_frac"), 0.95);
  EXPECT_GE(converged(run, "regular", "served_frac"), 0.9);
  // It arrives within the time its speed allows: ~900 m to the nearest walker's range edge (~280 m) at
  // 12 m/s is ~55 s, plus ~12 s to reach speed.
  const auto rows = read_csv(run.dir / "timeseries.csv");
  ASSERT_EQ(rows[0][3], "served_frac_premium");
  double first_served_s = -1.0;
  for (std::size_t r = 1; r < rows.size() && first_served_s < 0.0; ++r)
    if (std::stod(rows[r][3]) > 0.0 || std::stod(rows[r][4]) > 0.0) first_served_s = std::stod(rows[r][0]);
  EXPECT_GT(first_served_s, 30.0);  // it did have to fly there
  EXPECT_LT(first_served_s, 90.0);
  // No out-of-range warning: the robust reading seeks the crowd. Only the one that any run serving nobody
  // for 30 s in a row gets (cosim.h), should its flight have taken that long after the first walker came.
  for (const json& w : run.summary["warnings"])
    EXPECT_EQ(w.get<std::string>().rfind("no UAV served any user from t = ", 0), 0U) << w;
}

TEST(PaperReading, ASwarmStartingOutOfRangeOfEveryUserIsWarnedAboutAndNeverServesThem) {
  const RunOutcome run = run_fixture("far-paper", "corner.toml", far_east);
  ASSERT_EQ(run.command.exit_code, 0) << run.command.output;
  EXPECT_EQ(run.summary["config"]["control"]["reading"], "paper");
  EXPECT_NE(run.command.output.find("warning: at t = "), std::string::npos) << run.command.output;
  EXPECT_NE(run.command.output.find("reading = \"robust\""), std::string::npos) << run.command.output;
  // The out-of-range warning at the first step, and the one of nobody served for 30 s in a row (cosim.h).
  ASSERT_EQ(run.summary["warnings"].size(), 2u);
  EXPECT_EQ(run.summary["warnings"][0].get<std::string>().rfind("at t = ", 0), 0U) << run.summary["warnings"];
  EXPECT_EQ(run.summary["warnings"][1].get<std::string>().rfind("no UAV served any user from t = ", 0), 0U)
      << run.summary["warnings"];
  EXPECT_EQ(run.summary["time_averaged"]["premium"]["served_frac"].get<double>(), 0.0);
  EXPECT_EQ(run.summary["time_averaged"]["regular"]["served_frac"].get<double>(), 0.0);
}

TEST(PaperReading, ASwarmStartingOverTheCrowdGetsNoOutOfRangeWarning) {
  const RunOutcome run = run_fixture("near-paper", "corner.toml", "");
  ASSERT_EQ(run.command.exit_code, 0) << run.command.output;
  EXPECT_EQ(run.command.output.find("warning: at t"), std::string::npos) << run.command.output;
  // The printed controller serves its crowd at first and then loses it (docs/reproduction.md): the
  // warning of nobody served for 30 s in a row may come, but only after the swarm had served someone.
  for (const auto& w : run.summary["warnings"]) {
    const std::string text = w.get<std::string>();
    EXPECT_NE(text.rfind("at t = ", 0), 0U) << text;
    EXPECT_EQ(text.rfind("no UAV served any user from t = ", 0), 0U) << text;
  }
  EXPECT_GT(run.summary["time_averaged"]["premium"]["served_frac"].get<double>(), 0.0);
}

TEST(RobustReading, FollowsACrowdThatSplitsInTwoDirections) {
  const RunOutcome run = run_fixture("split-robust", "split.toml", "--set control.reading=robust");
  ASSERT_EQ(run.command.exit_code, 0) << run.command.output;
  EXPECT_GE(converged(run, "premium", "served_frac"), 0.95);
  EXPECT_GE(converged(run, "regular", "served_frac"), 0.85);
  // At the end the halves are ~600 m apart, at y ≈ ±300 m: UAVs are over both.
  const auto rows = read_csv(run.dir / "uavs.csv");
  const std::string last_time = rows.back()[0];
  int north = 0, south = 0;
  for (const auto& row : rows)
    if (row[0] == last_time && row[8] == "1") {
      const double y = std::stod(row[3]);
      north += y > 150.0;
      south += y < -150.0;
    }
  ASSERT_EQ(rows[0][3], "y_m");
  ASSERT_EQ(rows[0][8], "alive");
  EXPECT_GE(north, 1);
  EXPECT_GE(south, 1);
}

TEST(RobustReading, KeepsServingACrowdThatTurnsACorner) {
  const RunOutcome run = run_fixture("corner-robust", "corner.toml", "--set control.reading=robust");
  ASSERT_EQ(run.command.exit_code, 0) << run.command.output;
  EXPECT_GE(converged(run, "premium", "served_frac"), 0.95);
  EXPECT_GE(converged(run, "premium", "satisfied_frac"), 0.9);
  EXPECT_GE(converged(run, "regular", "served_frac"), 0.9);
}

TEST(Reading, TheSummaryRecordsTheReadingAndEveryChoiceItResolvedTo) {
  const RunOutcome run = run_fixture("reading-recorded", "walk.toml", "--set control.reading=robust");
  ASSERT_EQ(run.command.exit_code, 0) << run.command.output;
  const json& control = run.summary["config"]["control"];
  EXPECT_EQ(control["reading"], "robust");
  EXPECT_EQ(control["repulsion_set"], "co_channel");
  EXPECT_EQ(control["user_terms"], "mean");
  EXPECT_EQ(control["attraction"], "constant");
  EXPECT_EQ(control["switch_clock"], "per_user");
  EXPECT_EQ(control["attract_unserved"], false);
  EXPECT_EQ(control["seek_speed_mps"], 12.0);
  EXPECT_EQ(control["lattice_range_m"], 120.0);
  EXPECT_EQ(run.summary["config"]["uav"]["overflow_to_next_uav"], true);
  const RunOutcome paper = run_fixture("reading-paper", "walk.toml", "");
  EXPECT_EQ(paper.summary["config"]["control"]["reading"], "paper");
  EXPECT_EQ(paper.summary["config"]["control"]["repulsion_set"], "unconnected");
  EXPECT_EQ(paper.summary["config"]["control"]["seek_speed_mps"], 0.0);
  EXPECT_EQ(paper.summary["config"]["radio"]["channels"], 8);
}

TEST(Reading, AnIndividualKeyOverridesTheReadingWhereverItStands) {
  const auto dir = fresh_dir("reading-override");
  std::string walk = read_text(fixture("scenarios/walk.toml"));
  const std::string relative = "\"../walk/walk.sumocfg\"";
  ASSERT_NE(walk.find(relative), std::string::npos);
  std::string absolute = "'";  // built piecewise: GCC 12 warns (-Wrestrict) on the one-line concatenation
  absolute += fixture("walk/walk.sumocfg").string();
  absolute += "'";
  walk.replace(walk.find(relative), relative.size(), absolute);
  // seek_speed_mps before reading in the file: the individual key still wins over the reading, and
  // the rest follows it.
  const auto scenario = write_file(fresh_dir("reading-override-scenario"), "override.toml",
                                   walk + "\n[control]\nseek_speed_mps = 3.0\nreading = \"robust\"\n");
  const CommandResult result = run_uavcosim("run '" + scenario.string() + "' --out '" + dir.string() +
                                            "' --quiet --set control.lattice_range_m=150");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json control = read_json(dir / "summary.json")["config"]["control"];
  EXPECT_EQ(control["reading"], "robust");
  EXPECT_EQ(control["seek_speed_mps"], 3.0);
  EXPECT_EQ(control["lattice_range_m"], 150.0);
  EXPECT_EQ(control["repulsion_set"], "co_channel");
}

TEST(Reading, AnUnknownReadingIsRefusedNamingTheFileAndKey) {
  const auto dir = fresh_dir("reading-unknown");
  const CommandResult result = run_uavcosim("run '" + fixture("scenarios/walk.toml").string() + "' --out '" +
                                            dir.string() + "' --quiet --set control.reading=literal");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.output.find("--set control.reading=literal"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("\"paper\""), std::string::npos) << result.output;
  EXPECT_FALSE(has_complete_summary(dir));

  const auto scenario = write_file(fresh_dir("reading-unknown-file"), "bad.toml",
                                   "[sumo]\nconfig = '" + fixture("walk/walk.sumocfg").string() +
                                       "'\n[control]\nreading = \"printed\"\n");
  const CommandResult from_file = run_uavcosim("run '" + scenario.string() + "' --out '" + dir.string() + "' --quiet");
  EXPECT_NE(from_file.exit_code, 0);
  EXPECT_NE(from_file.output.find(scenario.string() + ":4:"), std::string::npos) << from_file.output;
  EXPECT_NE(from_file.output.find("control.reading"), std::string::npos) << from_file.output;
}

}  // namespace
}  // namespace cosim
