#pragma once
/// @file collect.h
/// Aggregating a sweep (sweep.h) from its recorded outputs only: `DIR/sweep.csv`, one row per parameter
/// point with mean, standard deviation and 95 % confidence interval (Student t) of every summary metric
/// over the point's complete runs, and `DIR/failed.csv` listing the runs that failed (docs/sweeps.md).
/// The same runs give the same bytes, whatever ran them and in which order.

#include <filesystem>
#include <string>
#include <vector>

namespace cosim {

/// Sample statistics of one metric over a point's runs.
struct SampleStats {
  std::size_t n = 0;    ///< Runs with a value.
  double mean = 0.0;
  double sd = 0.0;      ///< Sample standard deviation (n − 1); 0 for n = 1.
  double ci95 = 0.0;    ///< Half-width of the 95 % confidence interval of the mean, t(0.975, n−1)·sd/√n; 0 for n = 1.
};

/// The statistics of `values` (empty: n = 0).
[[nodiscard]] SampleStats sample_stats(const std::vector<double>& values);

/// The 0.975 quantile of Student's t distribution with `dof` ≥ 1 degrees of freedom (12.706 for 1,
/// 2.776 for 4, → 1.960).
[[nodiscard]] double student_t_975(int dof);

/// One metric of sweep.csv: its column stem and where summary.json keeps it.
struct SweepMetric {
  std::string name;         ///< Column stem, e.g. "premium_satisfied_frac".
  std::string description;  ///< For docs/sweeps.md.
};

/// Every metric of sweep.csv, in column order.
[[nodiscard]] const std::vector<SweepMetric>& sweep_metrics();

struct CollectOutcome {
  std::size_t planned = 0, complete = 0;  ///< `complete` includes the runs of another build kept (reuse_other_builds).
  std::size_t other_build = 0;             ///< Complete runs of another build, kept (reuse_other_builds).
  std::vector<std::string> failed_ids;      ///< Runs whose last attempt failed.
  std::vector<std::string> unfinished_ids;  ///< Runs never run, interrupted or still running.
  std::filesystem::path sweep_csv;
};

/// Reads the plan and every run's summary.json in `sweep_dir` and writes `sweep.csv` and `failed.csv`
/// (atomically). A complete run of another build (sweep_runner.h, RunState::other_build) is refused, so
/// that one sweep.csv never mixes two builds' results: SweepError naming the run and both builds, and
/// nothing written. With `reuse_other_builds` such runs count as complete, and sweep.csv's
/// `runs_other_build` says how many of each point's are. Throws SweepError when `sweep_dir` is not a
/// sweep folder.
CollectOutcome collect_sweep(const std::filesystem::path& sweep_dir, bool reuse_other_builds = false);

}  // namespace cosim
