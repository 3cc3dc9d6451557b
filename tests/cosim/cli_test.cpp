// The command line as a user meets it (issue 15): the README's own command lines, options before the
// positional argument, --version, mistyped subcommands, exit statuses, a sweep's progress in a log, plot's
// output folder, SUMO's known-harmless warning. Each test runs the real uavcosim binary.

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using cosim::testing::fixture;
using cosim::testing::fresh_dir;
using cosim::testing::read_json;
using cosim::testing::read_text;
using cosim::testing::run_command;
using cosim::testing::run_uavcosim;
using cosim::testing::source_dir;
using cosim::testing::write_file;

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct ReadmeLine {
  int number = 0;
  std::string text;  // without its trailing comment
};

// The uavcosim command lines of README.md's code blocks, as a user copies them.
std::vector<ReadmeLine> readme_command_lines() {
  std::istringstream in(read_text(source_dir() / "README.md"));
  std::vector<ReadmeLine> lines;
  bool in_code = false;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.starts_with("```")) {
      in_code = !in_code;
      continue;
    }
    if (!in_code) continue;
    if (!line.starts_with("build/release/cosim/uavcosim") && !line.starts_with("xvfb-run -a build/release/cosim/uavcosim"))
      continue;
    if (const auto comment = line.find(" #"); comment != std::string::npos) line.erase(comment);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    lines.push_back({number, line});
  }
  return lines;
}

// The README line as the test runs it: this build's binary, short runs, a small sweep; "" with `why` set
// when the test does not know how to shorten it.
std::string shortened(const std::string& line, std::string& why) {
  std::string text = line;
  // "[--times 15,60,300]" marks options a user may leave out: the test gives them all.
  std::erase(text, '[');
  std::erase(text, ']');
  if (text.find_first_of("'\"$`|;&<>") != std::string::npos) {
    why = "quotes, variables or shell operators";
    return "";
  }
  std::vector<std::string> w = words(text);
  const bool xvfb = w.size() >= 2 && w[0] == "xvfb-run";
  if (xvfb) w.erase(w.begin(), w.begin() + 2);
  if (w.size() < 2) {
    why = "no subcommand";
    return "";
  }
  w[0] = std::string("'") + UAVCOSIM_BINARY + "'";
  const std::string& sub = w[1];
  bool gui = false;
  if (sub == "run") {
    w.emplace_back("--set");
    w.emplace_back("run.duration_s=5");
    gui = std::find(w.begin(), w.end(), "--gui") != w.end();
  } else if (sub == "sweep") {
    if (w.size() < 3) {
      why = "no sweep file";
      return "";
    }
    // The plot tests' sweep has the axes the README's plot line names (uav.count, control.reading).
    w[2] = quoted(fixture("sweeps/plot.sweep.toml"));
    w.emplace_back("--jobs");
    w.emplace_back("2");
  } else if (sub == "plot") {
    // The map's panels at times the 5 s run recorded.
    if (const auto times = std::find(w.begin(), w.end(), "--times"); times != w.end() && times + 1 != w.end())
      *(times + 1) = "1,3,5";
  } else if (sub != "linkbudget" && sub != "keys" && sub != "collect") {
    why = "`uavcosim " + sub + "` has no rule";
    return "";
  }
  std::string out = xvfb || gui ? "xvfb-run -a" : "";
  for (const std::string& word : w) out += (out.empty() ? "" : " ") + word;
  return out;
}

// A fresh clone's layout: the source tree's files (linked) but no out/ folder.
std::filesystem::path clone_like_dir() {
  const auto dir = fresh_dir("readme-clone");
  for (const auto& entry : std::filesystem::directory_iterator(source_dir())) {
    const std::string name = entry.path().filename().string();
    if (name == "out" || name == "build" || name == ".git") continue;
    std::filesystem::create_symlink(entry.path(), dir / name);
  }
  return dir;
}

TEST(Cli, EveryReadmeCommandLineRunsOnAFreshClone) {
  const std::vector<ReadmeLine> lines = readme_command_lines();
  ASSERT_GE(lines.size(), 10U) << "README.md's code blocks should hold the uavcosim command lines";
  const auto dir = clone_like_dir();
  for (const ReadmeLine& line : lines) {
    std::string why;
    const std::string command = shortened(line.text, why);
    if (command.empty()) {
      ADD_FAILURE() << "README.md line " << line.number << ": `" << line.text << "`: this test cannot shorten it ("
                    << why << "). Add a rule to shortened() in tests/cosim/cli_test.cpp (e.g. a short duration or "
                    << "a small fixture), so that the line stays tested";
      continue;
    }
    const auto result = run_command("cd " + quoted(dir) + " && " + command + " 2>&1 </dev/null");
    EXPECT_EQ(result.exit_code, 0) << "README.md line " << line.number << ": " << line.text << "\nran: " << command
                                   << "\n" << result.output;
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out/live/view.png"));
}

TEST(Cli, OptionsBeforeThePositionalArgumentWork) {
  const auto dir = fresh_dir("options-first");
  const std::string scenario = quoted(fixture("scenarios/walk.toml"));
  auto r = run_uavcosim("run --set uav.count=2 --set uav.initial=random --set run.duration_s=2 " + scenario + " --out " + quoted(dir / "run") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_json(dir / "run/summary.json")["config"]["uav"]["count"], 2);
  r = run_uavcosim("linkbudget --set qos.premium_target_mbps=1 " + scenario);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("premium target 1.0 Mbps"), std::string::npos) << r.output;
  r = run_uavcosim("plot --window whole " + quoted(dir / "nothing"));
  EXPECT_EQ(r.exit_code, 1) << r.output;  // parsed: plot itself says the folder is missing
  EXPECT_NE(r.output.find("no such folder"), std::string::npos) << r.output;
}

TEST(Cli, VersionOnTheProgramAndEverySubcommandNamesUavcosimAndSumo) {
  for (const std::string sub : {"", "run", "linkbudget", "keys", "sweep", "collect", "task", "plot"}) {
    const auto r = run_uavcosim(sub + " --version");
    EXPECT_EQ(r.exit_code, 0) << sub << ": " << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("^uavcosim \\d+\\.\\d+\\.\\d+"))) << sub << ": " << r.output;
    EXPECT_NE(r.output.find("SUMO"), std::string::npos) << sub << ": " << r.output;
  }
}

// UAVCOSIM_ISA caps the hot kernels' build (uav/kernels.h); every build gives the same bits, so a run of
// real SUMO walkers writes the same bytes under each (at the outputs' printed precision: a kernel 1e-9 off
// fails this, 1e-15 does not; tests/uav/cpu_dispatch_test.cpp compares the kernels' bits), and --version
// says which ran. A wrong value stops any command before it starts, naming the variable.
TEST(Cli, EveryKernelBuildWritesTheSameBytesAndAWrongUavcosimIsaIsAUsageError) {
  const auto dir = fresh_dir("cli-isa");
  const std::string scenario = quoted(fixture("scenarios/walk.toml"));
  const std::vector<std::string> files = {"uavs.csv", "users.csv", "timeseries.csv"};
  std::vector<std::string> reference;
  for (const std::string isa : {"", "avx2", "baseline"}) {
    const std::string env = isa.empty() ? "" : "UAVCOSIM_ISA=" + isa + " ";
    const std::filesystem::path out = dir / (isa.empty() ? "default" : isa);
    const auto r = run_command(env + cosim::testing::uavcosim_command() + " run " + scenario + " --out " + quoted(out) +
                               " --quiet --set control.reading=robust --set run.duration_s=8 2>&1");
    ASSERT_EQ(r.exit_code, 0) << isa << ": " << r.output;
    for (std::size_t f = 0; f < files.size(); ++f) {
      const std::string bytes = read_text(out / files[f]);
      ASSERT_GT(bytes.size(), 1000U) << files[f];
      if (isa.empty()) {
        reference.push_back(bytes);
      } else {
        EXPECT_TRUE(bytes == reference[f]) << files[f] << " differs under UAVCOSIM_ISA=" << isa;
      }
    }
    const auto v = run_command(env + cosim::testing::uavcosim_command() + " --version 2>&1");
    ASSERT_EQ(v.exit_code, 0) << v.output;
    if (isa == "baseline") {
      EXPECT_NE(v.output.find("kernels: baseline ("), std::string::npos) << v.output;
    }
    EXPECT_NE(v.output.find("kernels: "), std::string::npos) << v.output;
  }
  const auto wrong = run_command("UAVCOSIM_ISA=avx " + cosim::testing::uavcosim_command() + " run " + scenario +
                                 " --out " + quoted(dir / "wrong") + " --quiet 2>&1");
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("UAVCOSIM_ISA = \"avx\": must be baseline, avx2 or avx512"), std::string::npos)
      << wrong.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "wrong"));
}

TEST(Cli, AMistypedSubcommandIsNamedWithTheClosestAndExits2) {
  auto r = run_uavcosim("rn x.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("uavcosim: 'rn' is not a command; did you mean 'run'?"), std::string::npos) << r.output;
  r = run_uavcosim("colect out");
  EXPECT_NE(r.output.find("did you mean 'collect'?"), std::string::npos) << r.output;
  r = run_uavcosim("zzzzzzzzzz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output.find("did you mean"), std::string::npos) << r.output;
}

TEST(Cli, UsageErrorsExit2AndHelpDocumentsTheExitStatuses) {
  EXPECT_EQ(run_uavcosim("").exit_code, 2);
  EXPECT_EQ(run_uavcosim("run").exit_code, 2);                          // CLI11: 106
  EXPECT_EQ(run_uavcosim("sweep x.toml --out o --jobs -1").exit_code, 2);  // CLI11: 105
  EXPECT_EQ(run_uavcosim("keys --no-such-option").exit_code, 2);
  for (const std::string sub : {"", "run", "sweep", "plot"}) {
    const auto r = run_uavcosim(sub + " --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* code : {"0 success", "1 error", "2 usage", "3 plot", "130 interrupted"})
      EXPECT_NE(r.output.find(code), std::string::npos) << sub << " --help lacks " << code << ":\n" << r.output;
  }
  EXPECT_NE(read_text(source_dir() / "README.md").find("130 interrupted"), std::string::npos);
}

TEST(Cli, ASweepIntoAPipeReportsItsProgressAndEachFailuresFirstErrorLine) {
  const auto dir = fresh_dir("sweep-pipe");
  const auto sweep = write_file(dir, "s.sweep.toml",
                                "base = '" + fixture("scenarios/walk.toml").string() +
                                    "'\nrepetitions = 1\ncombine = \"product\"\n[set]\n\"run.duration_s\" = 2.0\n\"uav.initial\" = \"random\"\n"
                                    "[axes]\n\"uav.count\" = [2, 3, -1]\n");
  const std::string command = "sweep " + quoted(sweep) + " --out " + quoted(dir / "out") + " --jobs 2 2>&1 | cat";
  auto r = run_uavcosim(command);
  EXPECT_NE(r.output.find("uavcosim: 0 runs already complete, 3 to run"), std::string::npos) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\n  sweep: 3/3 runs done .*1 failed .*ETA"))) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no in-place line in a pipe:\n" << r.output;
  // The failed run's id, then the first line of its error (uav.count must be positive).
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\n  [0-9a-f]+-r[0-9]+: .*count"))) << r.output;
  r = run_uavcosim(command);
  EXPECT_NE(r.output.find("uavcosim: 2 runs already complete, 1 to run"), std::string::npos) << r.output;
}

// A complete run to plot, made once.
const std::filesystem::path& plotted_run() {
  static const std::filesystem::path dir = [] {
    const auto d = fresh_dir("plot-run") / "run";
    const auto r = run_uavcosim("run " + quoted(fixture("scenarios/walk.toml")) + " --out " + quoted(d) +
                                " --quiet --set run.duration_s=4");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

TEST(Cli, PlotWritesWhereOutSaysAndNamesAFolderItCannotWrite) {
  const auto dir = fresh_dir("plot-out");
  auto r = run_uavcosim("plot " + quoted(plotted_run()) + " --out " + quoted(dir / "figs"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "figs/timeline.png")) << r.output;
  // Root writes through permission bits: /proc refuses a new folder to anyone.
  r = run_uavcosim("plot " + quoted(plotted_run()) + " --out /proc/uavcosim-figures");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("uavcosim plot: error: cannot write the figures to /proc/uavcosim-figures"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
  // A run folder whose figures/ cannot be made (here a file is in the way) says so and suggests --out.
  const auto run_copy = dir / "run";
  std::filesystem::copy(plotted_run(), run_copy, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(run_copy / "figures");
  write_file(run_copy, "figures", "");
  r = run_uavcosim("plot " + quoted(run_copy));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write the figures to " + (run_copy / "figures").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--out DIR"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
}

TEST(Cli, PlotOfAFileSaysItIsNotARunOrSweepFolder) {
  const auto r = run_uavcosim("plot " + quoted(plotted_run() / "summary.json"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("is a file, not a run's or a sweep's folder"), std::string::npos) << r.output;
}

TEST(Cli, SumosIgnoreAccidentsWarningBecomesOneExplainedNoteAndNoneWithQuiet) {
  const auto dir = fresh_dir("ignore-accidents");
  const std::string base = "run " + quoted(fixture("scenarios/walk.toml")) + " --set run.duration_s=2 --out ";
  // stderr only: the note is a message, not a result.
  auto r = run_command(cosim::testing::uavcosim_command() + " " + base + quoted(dir / "a") + " 2>&1 >/dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("Warning: The option 'ignore-accidents' is deprecated"), std::string::npos) << r.output;
  const std::string note = "uavcosim: note: SUMO's --ignore-accidents is deprecated in 1.15 but still skips the O(n²) "
                           "collision check; harmless here (docs/crowds.md)";
  const auto first = r.output.find(note);
  EXPECT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(note, first + 1), std::string::npos) << "once per run:\n" << r.output;
  r = run_uavcosim(base + quoted(dir / "b") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("ignore-accidents"), std::string::npos) << r.output;
}

}  // namespace
