#pragma once
/// @file sweep_commands.h
/// The command-line verbs over sweeps (`sweep`, `collect`, `task`): what they print and their exit
/// codes. main.cpp only parses the command line and calls these.

#include <filesystem>
#include <string>

namespace cosim {

struct SweepCommand {
  std::filesystem::path sweep_file;
  std::filesystem::path out_dir;
  int jobs = 0;          ///< Runs at a time, 0 = one per core (with `emit = "slurm"`: the array's limit, 0 = none).
  std::string emit;      ///< "" (run here), "jobs" (print GNU parallel commands) or "slurm" (write slurm.sh).
  bool quiet = false;    ///< No progress line and no closing table.
  bool reuse_other_builds = false;  ///< Keep complete runs of another build (sweep_runner.h) instead of redoing them.
};

/// `uavcosim sweep`: plans (or extends) the sweep in `out_dir`, then runs what is unfinished here and
/// collects, or emits the jobs. Returns 0 when every run is complete (or the jobs were emitted), 1 when
/// a run failed or the plan was refused, 130 when interrupted.
int sweep_command(const SweepCommand& command);

/// `uavcosim collect DIR`: writes sweep.csv and failed.csv. Returns 0 when every planned run is
/// complete, 1 otherwise (the files are written either way, with the counts of each point). A complete
/// run of another build is refused (SweepError, nothing written) unless `reuse_other_builds`.
int collect_command(const std::filesystem::path& sweep_dir, bool reuse_other_builds = false);

/// `uavcosim task DIR ID`: runs one planned run (what the emitted jobs call), redoing a complete run of
/// another build unless `reuse_other_builds`. Returns its exit code.
int task_command(const std::filesystem::path& sweep_dir, const std::string& run_id, bool reuse_other_builds = false);

}  // namespace cosim
