// Integration tests of control.anticipation_s through the whole co-simulation (uavcosim run), real SUMO:
// what summary.json records, that the prediction changes the flight and not the QoS bookkeeping, and that
// a run that looks ahead is as reproducible as one that does not.

#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace cosim::testing;

std::string quoted(const std::filesystem::path& p) {
  std::string q = "'";  // appended, not concatenated: GCC 12's -Wrestrict misfires on "'" + s + "'"
  q += p.string();
  q += '\'';
  return q;
}

std::string run_corner(const std::filesystem::path& out, const std::string& sets) {
  const CommandResult r = run_uavcosim("run " + quoted(fixture("scenarios/corner.toml")) + " --out " + quoted(out) +
                                       " --quiet --set run.duration_s=30 " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_text(out / "uavs.csv");
}

TEST(AnticipationRun, SummaryRecordsTheHorizonAndThePredictorUsed) {
  const auto dir = fresh_dir("anticipation-summary");
  run_corner(dir / "off", "");
  run_corner(dir / "plan", "--set control.anticipation_s=10");
  run_corner(dir / "velocity", "--set control.anticipation_s=10 --set control.anticipation_predictor=velocity");
  const auto off = read_json(dir / "off/summary.json");
  EXPECT_EQ(off["config"]["control"]["anticipation_s"], 0.0);
  EXPECT_TRUE(off["anticipation_predictor_used"].is_null());
  const auto plan = read_json(dir / "plan/summary.json");
  EXPECT_EQ(plan["config"]["control"]["anticipation_s"], 10.0);
  EXPECT_EQ(plan["config"]["control"]["anticipation_predictor"], "plan");
  EXPECT_EQ(plan["anticipation_predictor_used"], "plan");
  EXPECT_EQ(read_json(dir / "velocity/summary.json")["anticipation_predictor_used"], "velocity");
}

TEST(AnticipationRun, FixedUsersFallBackToTheVelocityPredictor) {
  const auto dir = fresh_dir("anticipation-static");
  const CommandResult r = run_uavcosim("run " + quoted(fixture("static/four.toml")) + " --out " + quoted(dir) +
                                       " --quiet --set run.duration_s=5 --set control.anticipation_s=10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_json(dir / "summary.json")["anticipation_predictor_used"], "velocity");
}

TEST(AnticipationRun, LookingAheadChangesTheFlightAndIsReproducible) {
  const auto dir = fresh_dir("anticipation-bytes");
  const std::string off = run_corner(dir / "off", "--set control.reading=robust");
  const std::string a = run_corner(dir / "a", "--set control.reading=proactive");
  const std::string b = run_corner(dir / "b", "--set control.reading=proactive");
  EXPECT_NE(off, a);  // the UAVs fly elsewhere
  EXPECT_EQ(a, b);    // same configuration and seed: the same bytes
  EXPECT_EQ(read_text(dir / "a/timeseries.csv"), read_text(dir / "b/timeseries.csv"));
}

TEST(AnticipationRun, AHorizonOutOfRangeIsRefusedNamingTheKey) {
  const auto dir = fresh_dir("anticipation-bad");
  const CommandResult r = run_uavcosim("run " + quoted(fixture("scenarios/corner.toml")) + " --out " + quoted(dir) +
                                       " --set control.anticipation_s=-1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("control.anticipation_s"), std::string::npos) << r.output;
  const CommandResult p = run_uavcosim("run " + quoted(fixture("scenarios/corner.toml")) + " --out " + quoted(dir) +
                                       " --set control.anticipation_predictor=psychic");
  EXPECT_NE(p.exit_code, 0);
  EXPECT_NE(p.output.find("control.anticipation_predictor"), std::string::npos) << p.output;
}

}  // namespace
