// Sweeps end to end, with real runs of real SUMO: planning and its errors, stable ids, aggregation,
// resuming after SIGKILL, a failing point, and the GNU parallel front end over the same plan.

#include "cosim/collect.h"
#include "cosim/scenario.h"
#include "cosim/sweep.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <csignal>
#include <map>
#include <set>
#include <thread>

namespace cosim {
namespace {

using testing::fixture;
using testing::fresh_dir;
using testing::read_csv;
using testing::read_json;
using testing::read_text;
using testing::run_uavcosim;
using testing::write_file;

const std::filesystem::path kSweep = fixture("sweeps/walk.sweep.toml");

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// A sweep file next to the fixtures' scenarios (the base is relative to it).
std::filesystem::path sweep_file(const std::string& name, const std::string& text) {
  const auto dir = fresh_dir("sweep-files-" + name);
  return write_file(dir, name + ".toml", "base = '" + fixture("scenarios/walk.toml").string() + "'\n" + text);
}

std::vector<std::string> ids_of(const SweepPlan& plan) {
  std::vector<std::string> ids;
  for (const PlannedRun& r : plan.runs) ids.push_back(r.id);
  return ids;
}

// The column of `name` in a CSV's header.
std::size_t column(const std::vector<std::vector<std::string>>& csv, const std::string& name) {
  for (std::size_t i = 0; i < csv.front().size(); ++i)
    if (csv.front()[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(SweepFile, MalformedOrInconsistentFilesAreRefusedWithTheFileAndKey) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"repetitions = [", "TOML syntax error"},
      {"[axes]\n\"uav.nosuch\" = [1, 2]\n", "\"uav.nosuch\" is not a scenario key"},
      {"[axes]\n\"nosection.key\" = [1]\n", "is not a scenario key"},
      {"[axes]\n\"uav.count\" = []\n", "\"uav.count\" is empty"},
      {"[axes]\n\"uav.count\" = 3\n", "must be an array of values"},
      {"[axes]\n\"crowd.vType.regular\" = [1]\n", "is not a crowd key"},
      {"[axes]\n\"failures.0.when\" = [1]\n", "is not a failures key"},
      {"[axes]\n\"failures.time_s\" = [1]\n", "is not a failures key"},
      {"combine = \"zip\"\n[axes]\n\"uav.count\" = [2, 3]\n\"qos.regular_target_mbps\" = [5.0]\n",
       "needs axes of one length"},
      {"combine = \"mix\"\n", "combine must be"},
      {"repetitions = 0\n", "repetitions must be an integer in [1, 10000]"},
      {"[set]\n\"uav.count\" = 3\n[axes]\n\"uav.count\" = [2, 3]\n", "both in [set] and in [axes]"},
      {"[axes]\n\"uav.count\" = [2, 2]\n", "lists 2 twice"},
      {"typo = 1\n", "typo is not a sweep key"},
  };
  for (const Case& c : cases) {
    const auto file = sweep_file("bad", c.text);
    try {
      (void)load_sweep(file);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const SweepError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
  const auto no_base = write_file(fresh_dir("no-base"), "s.toml", "repetitions = 2\n");
  EXPECT_THROW((void)load_sweep(no_base), SweepError);
}

TEST(SweepCommand, ABadSweepFileStopsBeforeAnyRunAndWritesNothing) {
  const auto out = fresh_dir("bad-sweep") / "out";
  const auto result =
      run_uavcosim("sweep " + quoted(sweep_file("unknown", "[axes]\n\"uav.nosuch\" = [1]\n")) + " --out " + quoted(out));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("\"uav.nosuch\" is not a scenario key"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(SweepPlan, RunIdsDependOnTheParametersNotOnTheOrderOfTheAxes) {
  const auto a = plan_sweep(load_sweep(
      sweep_file("ab", "repetitions = 2\n[axes]\n\"uav.count\" = [2, 3]\n\"qos.regular_target_mbps\" = [5.0, 10.0]\n")));
  const auto b = plan_sweep(load_sweep(
      sweep_file("ba", "repetitions = 2\n[axes]\n\"qos.regular_target_mbps\" = [10.0, 5.0]\n\"uav.count\" = [3, 2]\n")));
  ASSERT_EQ(a.runs.size(), 8U);
  std::vector<std::string> ia = ids_of(a), ib = ids_of(b);
  EXPECT_NE(ia, ib);  // another order of runs ...
  std::sort(ia.begin(), ia.end());
  std::sort(ib.begin(), ib.end());
  EXPECT_EQ(ia, ib);  // ... of the same runs
  EXPECT_EQ(std::set<std::string>(ia.begin(), ia.end()).size(), 8U);
  // Another value, or another constant override, is another run.
  const auto c = plan_sweep(load_sweep(
      sweep_file("c", "repetitions = 2\n[set]\n\"run.duration_s\" = 5.0\n[axes]\n\"uav.count\" = [2, 3]\n"
                      "\"qos.regular_target_mbps\" = [5.0, 10.0]\n")));
  for (const PlannedRun& r : c.runs) EXPECT_EQ(std::count(ia.begin(), ia.end(), r.id), 0) << r.id;
}

TEST(SweepPlan, RepetitionRAddsRToBothBaseSeedsAndZipPairsTheAxes) {
  const auto plan = plan_sweep(load_sweep(sweep_file(
      "zip", "repetitions = 3\ncombine = \"zip\"\n[axes]\n\"uav.count\" = [2, 3]\n\"qos.regular_target_mbps\" = [5.0, 10.0]\n")));
  ASSERT_EQ(plan.runs.size(), 6U);  // 2 zipped points x 3 repetitions
  for (const PlannedRun& r : plan.runs) {
    EXPECT_EQ(r.sumo_seed, 42U + static_cast<unsigned>(r.repetition));  // walk.toml: seed 42
    EXPECT_EQ(r.initial_seed, 7U + static_cast<unsigned>(r.repetition));  // default initial_seed 7
    EXPECT_EQ(r.axis_values.at(0).value == "2", r.axis_values.at(1).value == "5.0") << r.id;
    EXPECT_EQ(r.id, r.point + "-r" + std::to_string(r.repetition));
  }
}

TEST(SweepPlan, AFailuresAxisMovesTheScenariosEventInEachPoint) {
  const auto plan = plan_sweep(load_sweep(sweep_file("failure-time", "[axes]\n\"failures.0.time_s\" = [1.0, 4.0]\n")));
  ASSERT_EQ(plan.runs.size(), 2U);
  std::set<double> times;
  for (const PlannedRun& r : plan.runs) {
    const Scenario s = load_scenario(plan.base, r.overrides);
    ASSERT_EQ(s.failures.size(), 1U);
    EXPECT_EQ(s.failures[0].uav_ids, (std::vector<int>{1}));  // walk.toml's event, only its time moved
    times.insert(s.failures[0].time_s);
  }
  EXPECT_EQ(times, (std::set<double>{1.0, 4.0}));
}

TEST(SweepPlan, TheAxesOfAGroupAdvanceTogetherAsOneAxisOfTheProduct) {
  const auto plan = plan_sweep(load_sweep(sweep_file(
      "group", "[axes]\n\"qos.regular_target_mbps\" = [5.0, 10.0]\n[axes.fleet]\n\"uav.count\" = [2, 3, 4]\n"
               "\"uav.capacity\" = [20, 30, 40]\n")));
  ASSERT_EQ(plan.runs.size(), 6U);  // 2 x 3, not 2 x 3 x 3
  for (const PlannedRun& r : plan.runs) {
    ASSERT_EQ(r.axis_values.size(), 3U);
    EXPECT_EQ(std::stoi(r.axis_values[2].value), 10 * std::stoi(r.axis_values[1].value)) << r.id;
  }
  std::set<std::pair<std::string, std::string>> pairs;
  for (const PlannedRun& r : plan.runs) pairs.insert({r.axis_values[0].value, r.axis_values[1].value});
  EXPECT_EQ(pairs.size(), 6U);
  try {
    (void)load_sweep(sweep_file("group-bad", "[axes.fleet]\n\"uav.count\" = [2, 3]\n\"uav.capacity\" = [20]\n"));
    ADD_FAILURE() << "a group of unequal axes was accepted";
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("[axes.fleet] advance together and need one length"), std::string::npos) << e.what();
  }
  try {
    (void)load_sweep(sweep_file("unquoted", "[axes]\nuav.count = [2, 3]\n"));
    ADD_FAILURE() << "an unquoted dotted key was accepted";
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("a dotted key must be quoted"), std::string::npos) << e.what();
  }
}

TEST(SweepStats, StudentTQuantilesAndIntervalsMatchTheTables) {
  EXPECT_NEAR(student_t_975(1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_975(2), 4.3027, 1e-4);
  EXPECT_NEAR(student_t_975(4), 2.7764, 1e-4);
  EXPECT_NEAR(student_t_975(9), 2.2622, 1e-4);
  EXPECT_NEAR(student_t_975(30), 2.0423, 1e-4);
  EXPECT_NEAR(student_t_975(100000), 1.95996, 1e-4);
  const SampleStats s = sample_stats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(s.n, 4U);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.ci95, 3.18245 * std::sqrt(5.0 / 3.0) / 2.0, 1e-4);
  const SampleStats one = sample_stats({7.0});
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_EQ(one.sd, 0.0);
  EXPECT_EQ(one.ci95, 0.0);
  EXPECT_EQ(sample_stats({}).n, 0U);
}

TEST(Sweep, FourPointsTimesTwoSeedsRunAndAggregateToTheMeanOfTheirSummaries) {
  const auto out = fresh_dir("e2e");
  const auto result = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out) + " --jobs 2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto plan = read_csv(out / "plan.csv");
  ASSERT_EQ(plan.size(), 9U);  // header + 8 runs
  const auto csv = read_csv(out / "sweep.csv");
  ASSERT_EQ(csv.size(), 5U);  // header + 4 points
  const std::size_t mean = column(csv, "premium_mean_rate_mbps_mean"), sd = column(csv, "premium_mean_rate_mbps_sd"),
                    ci = column(csv, "premium_mean_rate_mbps_ci95"), n = column(csv, "premium_mean_rate_mbps_n"),
                    complete = column(csv, "runs_complete"), reading = column(csv, "control.reading");
  std::set<std::string> readings;
  for (std::size_t row = 1; row < csv.size(); ++row) {
    EXPECT_EQ(csv[row][complete], "2");
    EXPECT_EQ(csv[row][n], "2");
    readings.insert(csv[row][reading]);
    // Closed form over the point's two summaries.
    std::vector<double> rates;
    for (const auto& p : plan)
      if (p[1] == csv[row][0])
        rates.push_back(read_json(out / "runs" / p[0] / "summary.json")["time_averaged"]["premium"]["mean_rate_mbps"]);
    ASSERT_EQ(rates.size(), 2U);
    const double m = (rates[0] + rates[1]) / 2.0, s = std::abs(rates[0] - rates[1]) / std::sqrt(2.0);
    EXPECT_NEAR(std::stod(csv[row][mean]), m, 1e-9 * std::max(1.0, m));
    EXPECT_NEAR(std::stod(csv[row][sd]), s, 1e-9 * std::max(1.0, s));
    EXPECT_NEAR(std::stod(csv[row][ci]), 12.7062 * s / std::sqrt(2.0), 1e-3 * std::max(1.0, s));
  }
  EXPECT_EQ(readings, (std::set<std::string>{"paper", "robust"}));
  // Each run got its own seeds, one swarm thread and the loop's sequential order (one core a run).
  const auto summary = read_json(out / "runs" / plan[2][0] / "summary.json");
  EXPECT_EQ(summary["seed"], 43);
  EXPECT_EQ(summary["config"]["run"]["threads"], 1);
  EXPECT_EQ(summary["config"]["run"]["overlap_sumo"], false);
  EXPECT_EQ(summary["config"]["run"]["duration_s"], 10.0);
  // Rerunning finds everything done and writes the same aggregate.
  const std::string before = read_text(out / "sweep.csv");
  const auto again = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("8 runs already complete, 0 run now"), std::string::npos) << again.output;
  EXPECT_EQ(read_text(out / "sweep.csv"), before);
}

// Starts `uavcosim ARGS…` in its own process group (as a shell job would be).
pid_t spawn_group(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    std::vector<char*> argv;
    std::vector<std::string> copy = args;
    std::string binary = UAVCOSIM_BINARY;
    argv.push_back(binary.data());
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

std::size_t complete_runs(const std::filesystem::path& out) {
  std::size_t n = 0;
  std::error_code ec;
  if (!std::filesystem::exists(out / "runs", ec)) return 0;
  for (const auto& entry : std::filesystem::directory_iterator(out / "runs", ec))
    n += testing::has_complete_summary(entry.path()) ? 1 : 0;
  return n;
}

TEST(Sweep, KilledWithSigkillMidwayAndResumedGivesAByteIdenticalSweepCsv) {
  const auto reference = fresh_dir("reference");
  ASSERT_EQ(run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(reference) + " --quiet").exit_code, 0);

  const auto out = fresh_dir("killed");
  const pid_t group = spawn_group({"sweep", kSweep.string(), "--out", out.string(), "--jobs", "1"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (complete_runs(out) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::killpg(group, SIGKILL), 0);
  int status = 0;
  ::waitpid(group, &status, 0);
  const std::size_t done = complete_runs(out);
  ASSERT_GE(done, 3U);
  ASSERT_LT(done, 8U) << "the sweep ended before it was killed: make its runs longer";
  EXPECT_FALSE(std::filesystem::exists(out / "sweep.csv"));

  const auto resumed = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(done) + " runs already complete"), std::string::npos) << resumed.output;
  EXPECT_EQ(read_text(out / "sweep.csv"), read_text(reference / "sweep.csv"));
  EXPECT_EQ(read_text(out / "plan.csv"), read_text(reference / "plan.csv"));
}

TEST(Sweep, ASecondSweepInTheSameFolderIsRefusedAndSigtermStopsTheFirstResumably) {
  const auto reference = fresh_dir("term-reference");
  ASSERT_EQ(run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(reference) + " --quiet").exit_code, 0);
  const auto out = fresh_dir("term");
  const pid_t sweep = spawn_group({"sweep", kSweep.string(), "--out", out.string(), "--jobs", "1"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (complete_runs(out) < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto second = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out));
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_NE(second.output.find("another uavcosim sweep is running in this folder"), std::string::npos) << second.output;
  // SIGTERM to the sweep alone (not its group): it passes it on to its run and stops.
  ASSERT_EQ(::kill(sweep, SIGTERM), 0);
  int status = 0;
  ::waitpid(sweep, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  ASSERT_LT(complete_runs(out), 8U) << "the sweep ended before SIGTERM: make its runs longer";
  const auto resumed = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(out / "sweep.csv"), read_text(reference / "sweep.csv"));
}

TEST(Sweep, AFailingPointIsReportedWhileTheOthersComplete) {
  // The bad point: a speed SUMO refuses when it loads the route file.
  const auto file = sweep_file("failing", "[set]\n\"run.duration_s\" = 5.0\n[axes]\n"
                                          "\"crowd.vType.regular.maxSpeed\" = [1.0, \"fast\", 2.0]\n");
  const auto out = fresh_dir("failing");
  const auto result = run_uavcosim("sweep " + quoted(file) + " --out " + quoted(out));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  const auto csv = read_csv(out / "sweep.csv");
  ASSERT_EQ(csv.size(), 4U);
  const std::size_t complete = column(csv, "runs_complete"), failed = column(csv, "runs_failed"),
                    speed = column(csv, "crowd.vType.regular.maxSpeed");
  std::string failed_point;
  for (std::size_t row = 1; row < csv.size(); ++row) {
    const bool bad = csv[row][speed] == "fast";
    EXPECT_EQ(csv[row][complete], bad ? "0" : "1") << csv[row][speed];
    EXPECT_EQ(csv[row][failed], bad ? "1" : "0") << csv[row][speed];
    if (bad) failed_point = csv[row][0];
  }
  EXPECT_NE(result.output.find("1 runs failed: " + failed_point + "-r0"), std::string::npos) << result.output;
  const auto failures = read_csv(out / "failed.csv");
  ASSERT_EQ(failures.size(), 2U);
  EXPECT_EQ(failures[1][0], failed_point + "-r0");
  EXPECT_EQ(failures[1][3], "1");  // exit code
  const auto record = read_json(out / "runs" / (failed_point + "-r0") / "failed.json");
  EXPECT_NE(record["error"].get<std::string>().find("error:"), std::string::npos) << record.dump();
  EXPECT_NE(record["error"].get<std::string>().find("fast"), std::string::npos) << record.dump();
}

TEST(Sweep, ExtendingTheSweepRunsOnlyTheNewPointsAndAChangedOneIsRefused) {
  const auto out = fresh_dir("extend");
  const auto small = sweep_file("small", "[set]\n\"run.duration_s\" = 3.0\n[axes]\n\"qos.regular_target_mbps\" = [5.0]\n");
  ASSERT_EQ(run_uavcosim("sweep " + quoted(small) + " --out " + quoted(out)).exit_code, 0);
  const auto bigger =
      sweep_file("bigger", "repetitions = 2\n[set]\n\"run.duration_s\" = 3.0\n[axes]\n\"qos.regular_target_mbps\" = [5.0, 10.0]\n");
  const auto extended = run_uavcosim("sweep " + quoted(bigger) + " --out " + quoted(out));
  ASSERT_EQ(extended.exit_code, 0) << extended.output;
  EXPECT_NE(extended.output.find("4 runs planned"), std::string::npos) << extended.output;
  EXPECT_NE(extended.output.find("(3 new)"), std::string::npos) << extended.output;
  EXPECT_NE(extended.output.find("1 runs already complete, 3 run now"), std::string::npos) << extended.output;

  const std::string plan = read_text(out / "plan.csv");
  const auto changed = sweep_file("changed", "[set]\n\"run.duration_s\" = 4.0\n[axes]\n\"qos.regular_target_mbps\" = [5.0]\n");
  const auto refused = run_uavcosim("sweep " + quoted(changed) + " --out " + quoted(out));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("runs that " + changed.string() + " does not plan"), std::string::npos) << refused.output;
  EXPECT_EQ(read_text(out / "plan.csv"), plan);
}

TEST(Sweep, TheEmittedGnuParallelJobsGiveTheSameSweepCsv) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) UAVCOSIM_SKIP_OR_FAIL("GNU parallel is not installed (scripts/setup.sh installs it)");
  const auto reference = fresh_dir("parallel-reference");
  ASSERT_EQ(run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(reference) + " --quiet").exit_code, 0);

  const auto out = fresh_dir("parallel");
  const auto jobs = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out) + " --emit jobs", false);
  ASSERT_EQ(jobs.exit_code, 0) << jobs.output;
  const auto job_file = write_file(out, "jobs.txt", jobs.output);
  EXPECT_EQ(std::count(jobs.output.begin(), jobs.output.end(), '\n'), 8);
  EXPECT_FALSE(std::filesystem::exists(out / "sweep.csv"));  // planned, not run
  const std::string command = "parallel --will-cite -j 2 --joblog " + quoted(out / "joblog") + " --resume < " +
                              quoted(job_file) + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const auto collected = run_uavcosim("collect " + quoted(out));
  ASSERT_EQ(collected.exit_code, 0) << collected.output;
  EXPECT_EQ(read_text(out / "sweep.csv"), read_text(reference / "sweep.csv"));
  // Nothing left: the job list of a finished sweep is empty.
  const auto none = run_uavcosim("sweep " + quoted(kSweep) + " --out " + quoted(out) + " --emit jobs", false);
  EXPECT_EQ(none.output, "");
}

TEST(SweepFiles, EveryShippedSweepPlansAndEachOfItsPointsLoads) {
  const std::map<std::string, std::size_t> expected_runs = {{"fig5.sweep.toml", 120},
                                                            {"fig5-walking.sweep.toml", 120},
                                                            {"rectangle-speed.sweep.toml", 60},
                                                            {"mobility.sweep.toml", 150},
                                                            {"reading-channels.sweep.toml", 50},
                                                            {"speed.sweep.toml", 200},
                                                            {"size.sweep.toml", 200},
                                                            {"share.sweep.toml", 120},
                                                            {"turn.sweep.toml", 40},
                                                            {"split.sweep.toml", 40},
                                                            {"city.sweep.toml", 40},
                                                            {"gathering.sweep.toml", 160},
                                                            {"gathering-walking.sweep.toml", 160},
                                                            {"starve.sweep.toml", 40},
                                                            {"anticipation-fast-turn.sweep.toml", 20},
                                                            {"anticipation-stop-go.sweep.toml", 20},
                                                            {"anticipation-split.sweep.toml", 20},
                                                            {"anticipation-braunschweig.sweep.toml", 20}};
  std::size_t found = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::source_dir() / "routes")) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".sweep.toml")) continue;
    ++found;
    const SweepPlan plan = plan_sweep(load_sweep(entry.path()));
    ASSERT_TRUE(expected_runs.count(name)) << "a new shipped sweep: add it here and to docs/sweeps.md: " << name;
    EXPECT_EQ(plan.runs.size(), expected_runs.at(name)) << name;
    // Every point's values load (crowd keys name elements of the route files), before any SUMO runs.
    for (const PlannedRun& r : plan.runs) {
      if (r.repetition == 0) {
        EXPECT_NO_THROW((void)load_scenario(plan.base, r.overrides)) << name << " " << r.id;
      }
    }
    EXPECT_NE(read_text(testing::source_dir() / "docs/sweeps.md").find(name), std::string::npos) << name;
  }
  EXPECT_EQ(found, expected_runs.size());
}

TEST(SweepDocs, DocsSweepsMdNamesEveryMetricOfSweepCsv) {
  const std::string doc = read_text(testing::source_dir() / "docs/sweeps.md");
  for (const SweepMetric& m : sweep_metrics()) {
    // The per-class converged_* rows are named by their first and last member.
    const bool converged = m.name.rfind("converged_premium_", 0) == 0 || m.name.rfind("converged_regular_", 0) == 0;
    if (!converged) {
      EXPECT_NE(doc.find("`" + m.name + "`"), std::string::npos) << m.name;
    }
  }
  EXPECT_NE(doc.find("`converged_premium_served_frac`"), std::string::npos);
  EXPECT_NE(doc.find("`converged_regular_mean_rate_mbps`"), std::string::npos);
}

TEST(Collect, AFolderThatIsNotASweepIsAClearError) {
  const auto result = run_uavcosim("collect " + quoted(fresh_dir("not-a-sweep")));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("not a sweep folder (no plan.json"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace cosim
