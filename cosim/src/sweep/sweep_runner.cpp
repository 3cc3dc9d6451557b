// Running a planned sweep: child `uavcosim run` processes, N at a time, and the job lists of GNU parallel
// and Slurm over the same runs (sweep_runner.h).

#include "cosim/sweep_runner.h"

#include "cosim/build_id.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <spawn.h>
#include <sstream>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace cosim {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int signal) { g_stop_signal = signal; }

// Installs the stop handler for SIGINT and SIGTERM while alive; restores the previous ones after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

const PlannedRun& find_run(const SweepPlan& plan, const std::string& run_id) {
  for (const PlannedRun& r : plan.runs)
    if (r.id == run_id) return r;
  throw SweepError("run " + run_id + " is not in the plan of this sweep (plan.csv lists its runs)");
}

// What a run's log says went wrong: from its last "error:" line to the end (SUMO's own message follows
// ours on the next lines), else its last line; on one line.
std::string error_text(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  std::size_t last_error = std::string::npos;
  for (std::string line; std::getline(in, line);) {
    // A progress line rewritten in place keeps only its last version.
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (line.empty()) continue;
    if (line.find("error:") != std::string::npos) last_error = lines.size();
    lines.push_back(line);
  }
  if (lines.empty()) return "(no output)";
  std::string text;
  for (std::size_t i = last_error == std::string::npos ? lines.size() - 1 : last_error; i < lines.size(); ++i)
    text += (text.empty() ? "" : " ") + lines[i];
  if (text.size() > 2000) text = text.substr(0, 2000) + "…";
  return text;
}

// A started child run.
struct Child {
  pid_t pid = -1;
  std::string run_id;
};

// Empties the run's folder and starts `binary run BASE --out RUNDIR --quiet --set …` with its output in run.log.
Child start_run(const SweepPlan& plan, const std::filesystem::path& sweep_dir, const PlannedRun& run,
                const std::filesystem::path& binary) {
  const std::filesystem::path dir = run_dir(sweep_dir, run.id);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (ec) throw SweepError("cannot empty " + dir.string() + ": " + ec.message());
  std::filesystem::create_directories(dir, ec);
  if (ec) throw SweepError("cannot create " + dir.string() + ": " + ec.message());

  std::vector<std::string> args = {binary.string(), "run", plan.base.string(), "--out", dir.string(), "--quiet"};
  for (const std::string& o : run.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log = (dir / "run.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw SweepError("cannot start " + binary.string() + ": " + std::strerror(error));
  return {pid, run.id};
}

// Records how a child ended; returns its exit code (128 + signal when killed).
int finish_run(const std::filesystem::path& sweep_dir, const std::string& run_id, int status) {
  const std::filesystem::path dir = run_dir(sweep_dir, run_id);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  // Completion is what is checked here: a child of a binary rebuilt meanwhile still completed its run.
  const RunState state = run_state(sweep_dir, run_id);
  if (code == 0 && (state == RunState::complete || state == RunState::other_build)) return 0;
  json failed = {{"id", run_id},
                 {"exit_code", WIFEXITED(status) ? json(WEXITSTATUS(status)) : json(nullptr)},
                 {"signal", WIFSIGNALED(status) ? json(WTERMSIG(status)) : json(nullptr)},
                 {"error", code == 0 ? std::string("exited 0 without a complete summary.json") : error_text(dir / "run.log")}};
  std::ofstream(dir / "failed.json") << failed.dump(1) << "\n";
  return code == 0 ? 1 : code;
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60) : fmt::format("{}m{:02}s", s / 60, s % 60);
}

}  // namespace

std::filesystem::path self_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

RunState run_state(const std::filesystem::path& sweep_dir, const std::string& run_id) {
  const std::filesystem::path dir = run_dir(sweep_dir, run_id);
  std::ifstream in(dir / "summary.json");
  if (in) {
    try {
      const json summary = json::parse(in);
      if (summary.is_object() && summary.value("status", "") == "complete")
        return is_current_build(summary.value("build_id", json())) ? RunState::complete : RunState::other_build;
    } catch (const json::exception&) {
      // A summary that does not read is no proof of completion.
    }
  }
  std::error_code ec;
  return std::filesystem::exists(dir / "failed.json", ec) ? RunState::failed : RunState::unfinished;
}

bool is_done(RunState state, bool reuse_other_builds) {
  return state == RunState::complete || (reuse_other_builds && state == RunState::other_build);
}

std::vector<std::string> other_build_runs(const SweepPlan& plan, const std::filesystem::path& sweep_dir) {
  std::vector<std::string> ids;
  for (const PlannedRun& r : plan.runs)
    if (run_state(sweep_dir, r.id) == RunState::other_build) ids.push_back(r.id);
  return ids;
}

int run_planned(const SweepPlan& plan, const std::filesystem::path& sweep_dir, const std::string& run_id,
                const std::filesystem::path& binary, bool reuse_other_builds) {
  const PlannedRun& run = find_run(plan, run_id);
  if (is_done(run_state(sweep_dir, run_id), reuse_other_builds)) return 0;
  const Child child = start_run(plan, sweep_dir, run, binary);
  int status = 0;
  while (waitpid(child.pid, &status, 0) < 0)
    if (errno != EINTR) throw SweepError(std::string("waitpid: ") + std::strerror(errno));
  return finish_run(sweep_dir, run_id, status);
}

namespace {

// An exclusive lock on DIR/.lock for as long as a sweep runs there: two sweeps in one folder would run
// the same runs at once. Released by the kernel when the process ends, however it ends.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir) {
    const std::string file = (dir / ".lock").string();
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw SweepError("cannot open " + file + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw SweepError(dir.string() + ": another uavcosim sweep is running in this folder; wait for it, or stop it "
                       "(its runs resume when you rerun)");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

SweepOutcome execute_sweep(const SweepPlan& plan, const std::filesystem::path& sweep_dir,
                           const std::filesystem::path& binary, const SweepOptions& options) {
  const FolderLock lock(sweep_dir);
  SweepOutcome outcome;
  outcome.planned = plan.runs.size();
  std::vector<const PlannedRun*> pending;
  for (const PlannedRun& r : plan.runs) {
    if (is_done(run_state(sweep_dir, r.id), options.reuse_other_builds)) {
      ++outcome.skipped;
    } else {
      pending.push_back(&r);
    }
  }
  const int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const std::size_t total = pending.size();
  const StopSignals stop_signals;
  std::map<pid_t, std::string> running;
  std::size_t next = 0, done = 0;
  const auto start = Clock::now();
  if (options.progress)
    fmt::print(stderr, "uavcosim: {} runs already complete, {} to run\n", outcome.skipped, total);
  auto last_print = Clock::time_point{};
  // On a terminal, one line rewritten twice a second; in a file or a pipe, where "\r" piles up, a full line
  // every report_interval_s (and at the end), which is what someone tailing a log wants.
  const auto interval = options.terminal ? std::chrono::duration<double>(0.5)
                                         : std::chrono::duration<double>(std::max(0.1, options.report_interval_s));
  auto print_progress = [&](bool force) {
    if (!options.progress) return;
    const auto now = Clock::now();
    if (!force && now - last_print < interval) return;
    last_print = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const std::string eta =
        done > 0 ? clock_text(elapsed * static_cast<double>(total - done) / static_cast<double>(done)) : std::string("?");
    fmt::print(stderr, "{}  sweep: {}/{} runs done ({} already complete), {} running, {} failed | {} elapsed, ETA {}{}",
               options.terminal ? "\r" : "", outcome.skipped + done, outcome.planned, outcome.skipped, running.size(),
               outcome.failed_ids.size(), clock_text(elapsed), eta, options.terminal ? "   " : "\n");
    std::fflush(stderr);
  };
  bool forwarded = false;
  // Until every run has been started and has ended, or, once interrupted, until the running ones have ended.
  while ((!outcome.interrupted && next < total) || !running.empty()) {
    if (g_stop_signal != 0) {
      outcome.interrupted = true;
      if (!forwarded) {
        // A terminal's Ctrl-C reaches the children already (same process group); a SIGTERM to us alone does not.
        for (const auto& [pid, id] : running) kill(pid, SIGTERM);
        forwarded = true;
      }
    }
    while (!outcome.interrupted && next < total && static_cast<int>(running.size()) < jobs) {
      const Child child = start_run(plan, sweep_dir, *pending[next++], binary);
      running[child.pid] = child.run_id;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const std::string id = it->second;
      running.erase(it);
      ++outcome.ran;
      if (outcome.interrupted) continue;  // cut short by the signal: unfinished, redone on resume
      ++done;
      if (finish_run(sweep_dir, id, status) != 0) outcome.failed_ids.push_back(id);
      print_progress(options.terminal);
      continue;
    }
    if (pid < 0 && errno != EINTR && errno != ECHILD) throw SweepError(std::string("waitpid: ") + std::strerror(errno));
    print_progress(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  print_progress(true);
  if (options.progress && options.terminal) fmt::print(stderr, "\n");
  std::sort(outcome.failed_ids.begin(), outcome.failed_ids.end());
  return outcome;
}

std::vector<std::string> job_commands(const SweepPlan& plan, const std::filesystem::path& sweep_dir,
                                      const std::filesystem::path& binary, bool reuse_other_builds) {
  std::vector<std::string> commands;
  for (const PlannedRun& r : plan.runs)
    if (!is_done(run_state(sweep_dir, r.id), reuse_other_builds))
      commands.push_back(shell_quote(binary.string()) + " task " + shell_quote(sweep_dir.string()) + " " + r.id);
  return commands;
}

std::pair<std::filesystem::path, std::size_t> write_slurm_script(const SweepPlan& plan,
                                                                 const std::filesystem::path& sweep_dir,
                                                                 const std::filesystem::path& binary, int jobs,
                                                                 bool reuse_other_builds) {
  std::vector<std::string> ids;
  for (const PlannedRun& r : plan.runs)
    if (!is_done(run_state(sweep_dir, r.id), reuse_other_builds)) ids.push_back(r.id);
  const std::filesystem::path script = sweep_dir / "slurm.sh";
  if (ids.empty()) return {script, 0};
  // #SBATCH lines are not shell: Slurm splits them at white space.
  const std::string dir = sweep_dir.string();
  if (dir.find_first_of(" \t\n'\"") != std::string::npos)
    throw SweepError(dir + ": a Slurm script's #SBATCH --output cannot name a folder with spaces or quotes; use another --out");
  std::error_code ec;
  std::filesystem::create_directories(sweep_dir / "slurm", ec);
  if (ec) throw SweepError("cannot create " + (sweep_dir / "slurm").string() + ": " + ec.message());
  std::string text = "#!/bin/bash\n";
  text += "# The unfinished runs of the uavcosim sweep in " + dir + ", one Slurm array task each\n";
  text += "# (written by `uavcosim sweep --emit slurm`). Submit: sbatch " + script.string() + "\n";
  text += "# When all have ended: uavcosim collect " + dir + "\n";
  text += "#SBATCH --job-name=uavcosim-sweep\n";
  text += fmt::format("#SBATCH --array=0-{}{}\n", ids.size() - 1, jobs > 0 ? fmt::format("%{}", jobs) : std::string());
  text += "#SBATCH --cpus-per-task=1\n";
  text += "#SBATCH --ntasks=1\n";
  text += "#SBATCH --output=" + (sweep_dir / "slurm" / "task-%a.out").string() + "\n";
  text += "set -euo pipefail\nids=(\n";
  for (const std::string& id : ids) text += "  " + id + "\n";
  text += ")\n";
  text += "exec " + shell_quote(binary.string()) + " task " + shell_quote(dir) + " \"${ids[$SLURM_ARRAY_TASK_ID]}\"\n";
  const std::filesystem::path temporary = script.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << text;
    if (!out) throw SweepError("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, script, ec);
  if (ec) throw SweepError("cannot write " + script.string() + ": " + ec.message());
  std::filesystem::permissions(script, std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec,
                               std::filesystem::perm_options::add, ec);
  return {script, ids.size()};
}

}  // namespace cosim
