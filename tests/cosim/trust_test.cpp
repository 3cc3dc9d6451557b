// Results a user can trust (issue 15): a sweep reuses only runs of the same build, a run that serves
// nobody says so, a run never deletes files it did not write, and Ctrl-C says what it left behind.

#include "cosim/build_id.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <thread>

namespace cosim {
namespace {

using namespace cosim::testing;
using nlohmann::json;

std::string quoted(const std::filesystem::path& p) {
  // Appended, not `"'" + p.string() + "'"`: GCC 12 warns falsely (-Wrestrict) on that once inlined here.
  std::string text = "'";
  text += p.string();
  text += '\'';
  return text;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// --- build_id ---------------------------------------------------------------------------------------

TEST(BuildId, Sha256GivesTheFips180TestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Lengths around the padding's block boundary (55, 56, 64 bytes), against sha256sum.
  for (const std::size_t n : {55U, 56U, 63U, 64U, 65U}) {
    const auto dir = fresh_dir("sha-" + std::to_string(n));
    const auto file = write_file(dir, "x", std::string(n, 'x'));
    const CommandResult r = run_command("sha256sum " + quoted(file) + " | cut -d' ' -f1");
    EXPECT_EQ(sha256_hex(std::string(n, 'x')) + "\n", r.output) << n;
    EXPECT_EQ(sha256_file_hex(file), sha256_hex(std::string(n, 'x'))) << n;
  }
}

// Two fixed users at x = user_x_m (0: under the UAVs; 20 km: out of reach of every controller in the run).
std::filesystem::path static_scenario(const std::filesystem::path& dir, double duration_s, double user_x_m) {
  write_file(dir, "users.csv",
             "person_id,class,x_m,y_m,target_mbps\np1,premium," + std::to_string(user_x_m) + ",0.0,\nr1,regular," +
                 std::to_string(user_x_m + 40.0) + ",10.0,\n");
  return write_file(dir, "scenario.toml",
                    "[users]\nsource = \"static\"\nfile = \"users.csv\"\n[sumo]\nstep_length_s = 0.1\nseed = 42\n"
                    "[run]\nduration_s = " + std::to_string(duration_s) +
                        "\nrecord_users_every_s = 1.0\n[uav]\ncount = 3\ninitial = \"explicit\"\n"
                        "initial_positions_m = [[-100.0, 80.0], [120.0, -40.0], [300.0, 50.0]]\n"
                        "[qos]\npremium_target_mbps = 100.0\nregular_target_mbps = 20.0\n");
}

TEST(BuildId, TheSummaryRecordsTheBinarysBuildIdAsBuildIdPrintsIt) {
  const auto dir = fresh_dir("build-id-run");
  const auto scenario = static_scenario(dir, 2.0, 0.0);
  const CommandResult run = run_uavcosim("run " + quoted(scenario) + " --out " + quoted(dir / "out") + " --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const json recorded = read_json(dir / "out/summary.json")["build_id"];
  const CommandResult printed = run_uavcosim("--build-id", false);
  ASSERT_EQ(printed.exit_code, 0) << printed.output;
  EXPECT_EQ(json::parse(printed.output), recorded);
  EXPECT_EQ(recorded["binary_sha256"], sha256_file_hex(UAVCOSIM_BINARY));
  EXPECT_EQ(recorded["version"], "0.1.0");
  const std::string commit = recorded["commit"];
  EXPECT_TRUE(commit == "unknown" || (commit.size() == 40 && commit.find_first_not_of("0123456789abcdef") == std::string::npos))
      << commit;
  EXPECT_TRUE(recorded["modified"].is_boolean());
}

// A sweep of two short runs of fixed users, and the summary of one of them edited to be another build's.
struct TwoRunSweep {
  std::filesystem::path file, out;
  std::string first, second;  // run ids, plan order
};

TwoRunSweep two_run_sweep(const std::string& name) {
  TwoRunSweep s;
  const auto dir = fresh_dir(name);
  const auto scenario = static_scenario(dir, 2.0, 0.0);
  s.file = write_file(dir, "two.sweep.toml",
                      "base = '" + scenario.string() + "'\n[axes]\n\"qos.regular_target_mbps\" = [5.0, 10.0]\n");
  s.out = dir / "sweep";
  const CommandResult r = run_uavcosim("sweep " + quoted(s.file) + " --out " + quoted(s.out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto plan = read_csv(s.out / "plan.csv");
  EXPECT_EQ(plan.size(), 3U);
  if (plan.size() == 3U) {
    s.first = plan[1][0];
    s.second = plan[2][0];
  }
  return s;
}

void set_build_id(const std::filesystem::path& summary_file, const json& build_id) {
  json summary = read_json(summary_file);
  if (build_id.is_null())
    summary.erase("build_id");
  else
    summary["build_id"] = build_id;
  std::ofstream(summary_file) << summary.dump(2) << "\n";
}

std::string csv_value(const std::filesystem::path& csv_file, const std::string& point_prefix, const std::string& column) {
  const auto csv = read_csv(csv_file);
  std::size_t c = 0;
  while (c < csv.front().size() && csv.front()[c] != column) ++c;
  if (c == csv.front().size()) return "(no column " + column + ")";
  for (std::size_t r = 1; r < csv.size(); ++r)
    if (point_prefix.rfind(csv[r][0], 0) == 0) return csv[r][c];
  return "(no point)";
}

TEST(SweepBuilds, ARunOfAnotherBuildIsRerunBySweepAndTaskAndRefusedByCollectUnlessReused) {
  const TwoRunSweep s = two_run_sweep("other-build");
  ASSERT_FALSE(s.first.empty());
  const auto summary = s.out / "runs" / s.first / "summary.json";
  // The binary's, not this test process's (current_build_id here would hash cosim_tests).
  const json current = json::parse(run_uavcosim("--build-id", false).output);
  json other = read_json(summary)["build_id"];
  EXPECT_EQ(other, current);
  other["commit"] = "0123456789abcdef0123456789abcdef01234567";

  // collect names the run and both builds, and writes nothing.
  set_build_id(summary, other);
  const std::string csv_before = read_text(s.out / "sweep.csv");
  const CommandResult refused = run_uavcosim("collect " + quoted(s.out));
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("run " + s.first + " was written by another build"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("commit 0123456789ab"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find(build_id_text(current)), std::string::npos)
      << refused.output;
  EXPECT_EQ(read_text(s.out / "sweep.csv"), csv_before);

  // --reuse-other-builds keeps it, and sweep.csv says so for its point.
  const CommandResult kept = run_uavcosim("collect " + quoted(s.out) + " --reuse-other-builds");
  EXPECT_EQ(kept.exit_code, 0) << kept.output;
  EXPECT_EQ(csv_value(s.out / "sweep.csv", s.first, "runs_other_build"), "1");
  EXPECT_EQ(csv_value(s.out / "sweep.csv", s.second, "runs_other_build"), "0");
  const CommandResult sweep_kept =
      run_uavcosim("sweep " + quoted(s.file) + " --out " + quoted(s.out) + " --reuse-other-builds");
  EXPECT_EQ(sweep_kept.exit_code, 0) << sweep_kept.output;
  EXPECT_NE(sweep_kept.output.find("2 runs already complete, 0 run now"), std::string::npos) << sweep_kept.output;
  EXPECT_EQ(read_json(summary)["build_id"], other);
  EXPECT_EQ(csv_value(s.out / "sweep.csv", s.first, "runs_other_build"), "1");

  // task reruns it.
  const CommandResult task = run_uavcosim("task " + quoted(s.out) + " " + s.first);
  EXPECT_EQ(task.exit_code, 0) << task.output;
  EXPECT_EQ(read_json(summary)["build_id"], current);

  // sweep reruns one whose build_id is missing (an older uavcosim), and says so.
  set_build_id(summary, json());
  const CommandResult rerun = run_uavcosim("sweep " + quoted(s.file) + " --out " + quoted(s.out));
  EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find("1 runs of another build will be rerun"), std::string::npos) << rerun.output;
  EXPECT_NE(rerun.output.find("1 runs already complete, 1 run now"), std::string::npos) << rerun.output;
  EXPECT_EQ(read_json(summary)["build_id"], current);
  EXPECT_EQ(csv_value(s.out / "sweep.csv", s.first, "runs_other_build"), "0");

  // A malformed one is another build too.
  set_build_id(summary, "not an object");
  EXPECT_EQ(run_uavcosim("collect " + quoted(s.out)).exit_code, 1);
}

// --- Nobody served ----------------------------------------------------------------------------------

const char* kNobodyServed = "no UAV served any user from t = ";

TEST(NobodyServed, ARunThatServesNobodyFor30SecondsSaysSoOnceWhateverTheController) {
  const std::vector<std::pair<std::string, std::string>> controllers = {
      {"qos-paper", "--set control.mode=qos --set control.reading=paper"},
      {"qos-robust", "--set control.mode=qos --set control.reading=robust"},
      {"flocking", "--mode flocking"},
      {"static", "--mode static"},
      {"kmeans", "--mode kmeans"}};
  for (const auto& [name, sets] : controllers) {
    const auto dir = fresh_dir("nobody-served-" + name);
    const auto scenario = static_scenario(dir, 45.0, 20000.0);
    const CommandResult r = run_uavcosim("run " + quoted(scenario) + " --out " + quoted(dir / "out") + " --quiet " + sets);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_EQ(count_of(r.output, std::string("warning: ") + kNobodyServed), 1U) << name << ": " << r.output;
    const json summary = read_json(dir / "out/summary.json");
    EXPECT_EQ(summary["time_averaged"]["premium"]["served_frac"].get<double>(), 0.0) << name;
    std::size_t said = 0;
    for (const json& w : summary["warnings"]) said += w.get<std::string>().rfind(kNobodyServed, 0) == 0 ? 1 : 0;
    EXPECT_EQ(said, 1U) << name << ": " << summary["warnings"].dump();
  }
}

TEST(NobodyServed, ARunThatServesSomeoneHasNoSuchWarning) {
  const auto dir = fresh_dir("somebody-served");
  const auto scenario = static_scenario(dir, 45.0, 0.0);
  const CommandResult r = run_uavcosim("run " + quoted(scenario) + " --out " + quoted(dir / "out") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find(kNobodyServed), std::string::npos) << r.output;
  const json summary = read_json(dir / "out/summary.json");
  EXPECT_GT(summary["time_averaged"]["premium"]["served_frac"].get<double>(), 0.0);
  EXPECT_TRUE(summary["warnings"].empty()) << summary["warnings"].dump();
}

// --- The user's files in --out ------------------------------------------------------------------------

TEST(RunOutputs, ARunRemovesOnlyItsOwnFilesAndNeverTheUsersInOutOrOutCrowd) {
  const auto out = fresh_dir("users-files");
  const auto crowd = out / "crowd";
  std::filesystem::create_directories(crowd);
  write_file(out, "notes.txt", "mine\n");
  write_file(crowd, "mine.rou.xml", "<routes/>\n");
  const std::string run = "run " + quoted(fixture("scenarios/crowd.toml")) + " --out " + quoted(out) + " --quiet ";

  // With crowd keys changing two files: both written, the user's kept.
  CommandResult r = run_uavcosim(run + "--set crowd.personFlow.regular.number=3 --set crowd.vType.regular.maxSpeed=0.8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(crowd / "flows.rou.xml"));
  EXPECT_TRUE(std::filesystem::exists(crowd / "types.add.xml"));
  EXPECT_EQ(read_text(crowd / "mine.rou.xml"), "<routes/>\n");
  EXPECT_EQ(read_text(out / "notes.txt"), "mine\n");

  // Another key changing one file: that one replaced, the earlier run's other one gone, the user's kept.
  r = run_uavcosim(run + "--set crowd.personFlow.regular.number=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_text(crowd / "flows.rou.xml").find("number=\"2\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(crowd / "types.add.xml"));
  EXPECT_EQ(read_text(crowd / "mine.rou.xml"), "<routes/>\n");

  // No crowd keys: the earlier run's crowd files gone, the user's kept, and the run complete.
  r = run_uavcosim(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(crowd / "flows.rou.xml"));
  EXPECT_EQ(read_text(crowd / "mine.rou.xml"), "<routes/>\n");
  EXPECT_EQ(read_text(out / "notes.txt"), "mine\n");
  EXPECT_TRUE(has_complete_summary(out));

  // Once the user's file goes too, a run without crowd keys leaves no empty crowd/ behind.
  ASSERT_EQ(run_uavcosim(run + "--set crowd.personFlow.regular.number=2").exit_code, 0);
  std::filesystem::remove(crowd / "mine.rou.xml");
  ASSERT_EQ(run_uavcosim(run).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(crowd));
}

// --- Ctrl-C -------------------------------------------------------------------------------------------

TEST(RunInterrupt, SigintEndsARunWithExit130AndSaysWhatItLeft) {
  const auto dir = fresh_dir("sigint");
  const auto scenario = static_scenario(dir, 1.0e6, 0.0);
  const auto out = dir / "out";
  const auto log = dir / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::dup2(fd, STDOUT_FILENO);
    std::string binary = UAVCOSIM_BINARY;
    std::vector<std::string> args = {binary, "run", scenario.string(), "--out", out.string(), "--quiet"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(out / "timeseries.csv.partial") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the loop
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string said = read_text(log);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << ": " << said;
  EXPECT_EQ(WEXITSTATUS(status), 130) << said;
  EXPECT_NE(said.find("uavcosim: interrupted at t = "), std::string::npos) << said;
  EXPECT_NE(said.find(" s of 1e+06 s: outputs left as .partial files in " + out.string() + "; rerun to redo\n"),
            std::string::npos)
      << said;
  EXPECT_TRUE(std::filesystem::exists(out / "timeseries.csv.partial"));
  const json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["error"].get<std::string>().rfind("interrupted at t = ", 0), 0U) << summary["error"];
}

}  // namespace
}  // namespace cosim
