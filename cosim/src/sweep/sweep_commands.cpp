// The command-line verbs over sweeps (sweep_commands.h).

#include "cosim/sweep_commands.h"

#include "cosim/collect.h"
#include "cosim/sweep.h"
#include "cosim/sweep_runner.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string_view>
#include <unistd.h>

namespace cosim {
namespace {

std::filesystem::path absolute_dir(const std::filesystem::path& dir) {
  return std::filesystem::absolute(dir).lexically_normal();
}

constexpr std::size_t kShownIds = 5;  // failed or unfinished runs named in a message

// "a, b, c and 4 more"
std::string id_list(const std::vector<std::string>& ids, std::size_t shown = kShownIds) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < shown; ++i) out += (i > 0 ? ", " : "") + ids[i];
  if (ids.size() > shown) out += fmt::format(" and {} more", ids.size() - shown);
  return out;
}

// The first line of the error a run's failed.json records, shortened to fit a terminal's line.
std::string first_error_line(const std::filesystem::path& failed_json) {
  std::ifstream in(failed_json);
  std::string error;
  try {
    error = nlohmann::json::parse(in).value("error", "");
  } catch (const nlohmann::json::exception&) {
    return "(" + failed_json.string() + " does not read)";
  }
  error = error.substr(0, error.find('\n'));
  if (error.starts_with("uavcosim: error: ")) error.erase(0, std::string_view("uavcosim: error: ").size());
  constexpr std::size_t kWidth = 160;
  if (error.size() > kWidth) error = error.substr(0, kWidth) + "…";
  return error.empty() ? "(no error recorded)" : error;
}

// Prints what collect found; returns 0 when every run is complete.
int report_collect(const CollectOutcome& c, const std::filesystem::path& dir) {
  fmt::print("uavcosim: {} of {} runs complete{}, {} failed, {} unfinished -> {}\n", c.complete, c.planned,
             c.other_build > 0 ? fmt::format(" ({} of them of another build, kept)", c.other_build) : std::string(),
             c.failed_ids.size(), c.unfinished_ids.size(), c.sweep_csv.string());
  if (!c.failed_ids.empty()) {
    fmt::print(stderr, "uavcosim: error: {} runs failed: {} (errors in {}, logs in runs/<id>/run.log)\n",
               c.failed_ids.size(), id_list(c.failed_ids), (dir / "failed.csv").string());
    // What went wrong, beside the ids shown: the first line of each one's recorded error.
    for (std::size_t i = 0; i < c.failed_ids.size() && i < kShownIds; ++i)
      fmt::print(stderr, "  {}: {}\n", c.failed_ids[i], first_error_line(run_dir(dir, c.failed_ids[i]) / "failed.json"));
  }
  if (!c.unfinished_ids.empty())
    fmt::print(stderr, "uavcosim: {} runs are not finished ({}): rerun the sweep to finish them\n",
               c.unfinished_ids.size(), id_list(c.unfinished_ids));
  return c.failed_ids.empty() && c.unfinished_ids.empty() ? 0 : 1;
}

}  // namespace

int sweep_command(const SweepCommand& command) {
  const std::filesystem::path dir = absolute_dir(command.out_dir);
  const SweepPlan plan = plan_sweep(load_sweep(command.sweep_file));
  const std::size_t added = write_plan(plan, dir);
  const std::filesystem::path binary = self_executable();
  if (!command.quiet)
    fmt::print(stderr, "uavcosim: sweep {}: {} runs planned in {} ({} new)\n", command.sweep_file.string(),
               plan.runs.size(), dir.string(), added);
  // Said whatever --quiet: a rerun of runs thought done changes what the sweep costs and what it means.
  if (const std::size_t others = other_build_runs(plan, dir).size(); others > 0) {
    if (command.reuse_other_builds)
      fmt::print(stderr, "uavcosim: {} runs of another build are kept (--reuse-other-builds): sweep.csv's "
                         "runs_other_build counts them\n", others);
    else
      fmt::print(stderr, "uavcosim: {} runs of another build will be rerun (--reuse-other-builds keeps them)\n", others);
  }

  if (command.emit == "jobs") {
    const std::vector<std::string> jobs = job_commands(plan, dir, binary, command.reuse_other_builds);
    for (const std::string& j : jobs) fmt::print("{}\n", j);
    fmt::print(stderr,
               "uavcosim: {} unfinished runs, one command per line. Save them and run them with GNU parallel, e.g.\n"
               "  parallel --will-cite -j {} --joblog {} --resume < jobs.txt\n"
               "then: uavcosim collect {}\n",
               jobs.size(), command.jobs > 0 ? command.jobs : 2, (dir / "joblog").string(), dir.string());
    return 0;
  }
  if (command.emit == "slurm") {
    const auto [script, tasks] = write_slurm_script(plan, dir, binary, command.jobs, command.reuse_other_builds);
    if (tasks == 0) {
      fmt::print(stderr, "uavcosim: every run is complete, no Slurm script needed: uavcosim collect {}\n", dir.string());
      return 0;
    }
    fmt::print("{}\n", script.string());
    fmt::print(stderr, "uavcosim: {} array tasks in {}. Submit with: sbatch {}\nthen, when they have ended: uavcosim collect {}\n",
               tasks, script.string(), script.string(), dir.string());
    return 0;
  }
  if (!command.emit.empty()) throw SweepError("--emit takes \"jobs\" or \"slurm\", got \"" + command.emit + "\"");

  SweepOptions options;
  options.jobs = command.jobs;
  options.progress = !command.quiet;
  options.terminal = isatty(STDERR_FILENO) != 0;
  options.reuse_other_builds = command.reuse_other_builds;
  const SweepOutcome outcome = execute_sweep(plan, dir, binary, options);
  if (outcome.interrupted) {
    fmt::print(stderr, "uavcosim: sweep interrupted: rerun the same command to resume (complete runs are kept)\n");
    return 130;
  }
  const CollectOutcome collected = collect_sweep(dir, command.reuse_other_builds);
  if (!command.quiet)
    fmt::print(stderr, "uavcosim: {} runs already complete, {} run now\n", outcome.skipped, outcome.ran);
  return report_collect(collected, dir);
}

int collect_command(const std::filesystem::path& sweep_dir, bool reuse_other_builds) {
  const std::filesystem::path dir = absolute_dir(sweep_dir);
  return report_collect(collect_sweep(dir, reuse_other_builds), dir);
}

int task_command(const std::filesystem::path& sweep_dir, const std::string& run_id, bool reuse_other_builds) {
  const std::filesystem::path dir = absolute_dir(sweep_dir);
  const SweepPlan plan = read_plan(dir);
  if (run_state(dir, run_id) == RunState::other_build && !reuse_other_builds)
    fmt::print(stderr, "uavcosim: run {} is of another build: rerunning it (--reuse-other-builds keeps it)\n", run_id);
  const int code = run_planned(plan, dir, run_id, self_executable(), reuse_other_builds);
  if (code != 0)
    fmt::print(stderr, "uavcosim: error: run {} failed (exit {}): see {}\n", run_id, code,
               (run_dir(dir, run_id) / "failed.json").string());
  return code;
}

}  // namespace cosim
