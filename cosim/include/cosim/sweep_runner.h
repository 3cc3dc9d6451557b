#pragma once
/// @file sweep_runner.h
/// Running a planned sweep (sweep.h): each run is its own `uavcosim run` process (libsumo holds one
/// simulation per process), N at a time on this machine, or one per job of GNU parallel or a Slurm array.
///
/// A run is done exactly when its `summary.json` says `"status": "complete"` (the run writes it last,
/// atomically) and its `build_id` is the running binary's (build_id.h): a run of another build (another
/// model, perhaps) is redone unless the user asks to reuse it (`--reuse-other-builds`). Everything else
/// is redone: a rerun of the same sweep after Ctrl-C, `kill -9` or a reboot
/// skips the complete runs and redoes the rest from an emptied folder, so it ends with the same files as
/// an uninterrupted sweep. A run that fails gets `failed.json` (exit code or signal, and the error line of
/// its `run.log`) and the others go on.

#include "cosim/sweep.h"

#include <filesystem>
#include <string>
#include <vector>

namespace cosim {

/// Where a planned run stands.
enum class RunState {
  complete,     ///< summary.json says "complete" and its build_id is this binary's
  other_build,  ///< summary.json says "complete", but another build wrote it (build_id differs, is missing or malformed)
  failed,       ///< failed.json is there (the last attempt failed)
  unfinished    ///< never run, interrupted, or being run now
};

/// The state of run `run_id` of the sweep in `sweep_dir`.
[[nodiscard]] RunState run_state(const std::filesystem::path& sweep_dir, const std::string& run_id);

/// Whether a run in `state` counts as done: complete, or of another build when `reuse_other_builds`.
[[nodiscard]] bool is_done(RunState state, bool reuse_other_builds);

/// The ids of the runs of `plan` in `sweep_dir` that another build completed (RunState::other_build).
[[nodiscard]] std::vector<std::string> other_build_runs(const SweepPlan& plan, const std::filesystem::path& sweep_dir);

/// Runs one planned run to its end in a child `uavcosim run` process (`binary`), its output in
/// run_dir(sweep_dir, run.id) (emptied first), stdout and stderr in its `run.log`; writes `failed.json`
/// when it fails. Returns the child's exit code (128 + signal when killed). A done run (is_done) is left
/// alone (returns 0).
int run_planned(const SweepPlan& plan, const std::filesystem::path& sweep_dir, const std::string& run_id,
                const std::filesystem::path& binary, bool reuse_other_builds = false);

struct SweepOptions {
  int jobs = 0;          ///< Runs at a time [-], >= 0; 0 = one per core.
  bool progress = false; ///< Progress on stderr: how many runs are already complete, then done/failed/running/ETA.
  /// stderr is a terminal: one line rewritten in place; else (a file, a pipe) one full line every
  /// `report_interval_s`, so a log shows progress without a line per step.
  bool terminal = true;
  double report_interval_s = 5.0;  ///< [s], > 0; for `terminal = false`.
  bool reuse_other_builds = false;  ///< Keep complete runs of another build instead of redoing them.
};

struct SweepOutcome {
  std::size_t planned = 0, skipped = 0, ran = 0;
  std::vector<std::string> failed_ids;
  bool interrupted = false;  ///< SIGINT or SIGTERM stopped it; rerun to resume.
};

/// Runs every unfinished run of `plan` in `sweep_dir`, `options.jobs` at a time. SIGINT/SIGTERM stop
/// launching, are passed to the running children, and return once they have exited. Holds an exclusive
/// lock on `sweep_dir/.lock` meanwhile: a second sweep in the same folder is a SweepError.
SweepOutcome execute_sweep(const SweepPlan& plan, const std::filesystem::path& sweep_dir,
                           const std::filesystem::path& binary, const SweepOptions& options);

/// One shell command per run not done (is_done), for GNU parallel: `'BINARY' task 'DIR' ID`.
[[nodiscard]] std::vector<std::string> job_commands(const SweepPlan& plan, const std::filesystem::path& sweep_dir,
                                                    const std::filesystem::path& binary, bool reuse_other_builds = false);

/// Writes `sweep_dir/slurm.sh`, a Slurm job array with one task per run not done (is_done; at most `jobs`
/// at once when > 0), one CPU each, each task's output in `sweep_dir/slurm/task-<index>.out`. Returns
/// its path and the number of tasks (0: nothing left to run, no script written).
std::pair<std::filesystem::path, std::size_t> write_slurm_script(const SweepPlan& plan,
                                                                 const std::filesystem::path& sweep_dir,
                                                                 const std::filesystem::path& binary, int jobs,
                                                                 bool reuse_other_builds = false);

/// This process's own executable (/proc/self/exe).
[[nodiscard]] std::filesystem::path self_executable();

/// Quotes `text` for a POSIX shell.
[[nodiscard]] std::string shell_quote(const std::string& text);

}  // namespace cosim
