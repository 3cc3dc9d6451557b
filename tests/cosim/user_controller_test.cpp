// A user's C++ controller compiled in with UAVCOSIM_CONTROLLERS: the shipped example
// (examples/controllers/greedy.cpp) is registered, selectable by mode, its keys listed and checked.
// Skipped in a build whose UAVCOSIM_CONTROLLERS does not hold examples/controllers.

#include "cosim/sweep.h"
#include "uav/controller_registry.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

namespace cosim {
namespace {

using namespace testing;

const std::filesystem::path greedy_scenario = fixture("controllers/greedy.toml");

#define SKIP_WITHOUT_GREEDY()                                                                                  \
  if (uav::find_controller("greedy") == nullptr)                                                               \
  UAVCOSIM_SKIP_OR_FAIL("examples/controllers is not in UAVCOSIM_CONTROLLERS")

// The error of loading a sweep over greedy's scenario with `axes` (empty when it loads).
std::string error_of_sweep(const std::filesystem::path& dir, const std::string& axes) {
  const auto file = write_file(dir, "bad.sweep.toml", "base = '" + greedy_scenario.string() + "'\n[axes]\n" + axes + "\n");
  try {
    (void)plan_sweep(load_sweep(file));
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

CommandResult run_greedy(const std::filesystem::path& out, const std::string& extra = "") {
  return run_uavcosim("run '" + greedy_scenario.string() + "' --out '" + out.string() + "' --quiet " + extra);
}

TEST(UserController, GreedyExampleIsRegisteredWithItsDeclaredKeys) {
  SKIP_WITHOUT_GREEDY();
  const uav::ControllerInfo* info = uav::find_controller("greedy");
  EXPECT_FALSE(info->builtin);
  ASSERT_EQ(info->keys.size(), 2U);
  EXPECT_EQ(info->keys[0].name, "speed_mps");
  EXPECT_EQ(info->keys[0].unit, "m/s");
  EXPECT_EQ(info->keys[1].name, "gain_per_s");
  EXPECT_EQ(info->keys[1].unit, "1/s");
}

TEST(UserController, GreedyIsSelectableByModeAndCompletesARun) {
  SKIP_WITHOUT_GREEDY();
  const auto out = fresh_dir("greedy-run") / "out";
  const CommandResult r = run_greedy(out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(has_complete_summary(out));
  EXPECT_EQ(read_json(out / "summary.json")["config"]["control"]["mode"], "greedy");
  // The controller flew them: UAV 3 starts at (600, 50), east of the crowd, and is no longer there.
  const auto rows = read_csv(out / "uavs.csv");
  ASSERT_GT(rows.size(), 10U);
  const auto& last = rows.back();
  EXPECT_EQ(last[0], "20.000");
  const auto& uav3 = rows[rows.size() - 2];
  ASSERT_EQ(uav3[1], "3");
  EXPECT_LT(std::stod(uav3[2]), 500.0);
}

TEST(UserController, GreedyKeysAreListedByUavcosimKeys) {
  SKIP_WITHOUT_GREEDY();
  const CommandResult r = run_uavcosim("keys");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("### [control.greedy]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| `speed_mps` | m/s | `10.0` |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| `gain_per_s` | 1/s | `1.0` |"), std::string::npos) << r.output;
}

TEST(UserController, GreedyKeyOutOfRangeIsRefusedNamingItBeforeAnythingIsWritten) {
  SKIP_WITHOUT_GREEDY();
  const auto out = fresh_dir("greedy-range") / "out";
  const CommandResult r = run_greedy(out, "--set control.greedy.speed_mps=0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("control.greedy.speed_mps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(0.0, 100.0]"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  // The same from the scenario file: the message names the file and line.
  const auto dir = fresh_dir("greedy-range-file");
  std::string text = read_text(greedy_scenario);
  text.replace(text.find("gain_per_s = 1.5"), 16, "gain_per_s = 50.0");
  text.replace(text.find("../../../routes"), 15, (source_dir() / "routes").string());
  const auto scenario = write_file(dir, "bad.toml", text);
  const CommandResult f = run_uavcosim("run '" + scenario.string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_NE(f.exit_code, 0);
  EXPECT_NE(f.output.find("bad.toml"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("control.greedy.gain_per_s"), std::string::npos) << f.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(UserController, GreedyUndeclaredKeyIsRefused) {
  SKIP_WITHOUT_GREEDY();
  const auto out = fresh_dir("greedy-undeclared") / "out";
  const CommandResult r = run_greedy(out, "--set control.greedy.speed=3");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("speed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(UserController, ASweepMixesModesAndTakesAUserControllersKeyAsAnAxis) {
  SKIP_WITHOUT_GREEDY();
  const auto dir = fresh_dir("greedy-sweep");
  const auto file = write_file(dir, "mixed.sweep.toml",
                               "base = '" + greedy_scenario.string() + "'\n[set]\n\"run.duration_s\" = 2.0\n[axes]\n"
                               "\"control.mode\" = [\"qos\", \"greedy\"]\n\"control.greedy.speed_mps\" = [5.0, 8.0]\n");
  const SweepPlan plan = plan_sweep(load_sweep(file));
  ASSERT_EQ(plan.runs.size(), 4U);
  const CommandResult r = run_uavcosim("sweep '" + file.string() + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Every run recorded the greedy key, whichever controller flew it.
  for (const PlannedRun& run : plan.runs) {
    const nlohmann::json summary = read_json(dir / "out" / "runs" / run.id / "summary.json");
    EXPECT_TRUE(summary["config"]["control"].contains("greedy")) << run.id;
  }
  EXPECT_NE(error_of_sweep(dir, "\"control.greedy.sped_mps\" = [5.0]"), "");
}

}  // namespace
}  // namespace cosim
