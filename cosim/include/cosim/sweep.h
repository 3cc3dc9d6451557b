#pragma once
/// @file sweep.h
/// A sweep: one base scenario, constant overrides, axes of values and repetitions, planned into runs with
/// stable ids (docs/sweeps.md).
///
/// Planning is pure: the same sweep file and base scenario give the same plan, and a run's id depends on
/// its parameters only (the base scenario's content, the constant overrides, the axis values and the
/// repetition), never on the order of the axes or of the runs. The plan is written to the sweep's folder
/// (`plan.json` for the programs that run and collect it, `plan.csv` for people) before any run starts;
/// every executor (`uavcosim sweep`, GNU parallel, Slurm) runs the same planned runs into the same layout:
///
///     DIR/plan.json, DIR/plan.csv       the plan
///     DIR/runs/<id>/                    one `uavcosim run` each: its outputs, run.log, and failed.json
///                                       when it failed
///     DIR/sweep.csv, DIR/failed.csv     written by `uavcosim collect` (and at the end of `sweep`)

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cosim {

/// Raised for a malformed sweep file or a plan that cannot be made or kept; `what()` names the file (and
/// line:column where known), the key and what is wrong.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scenario key and one value, the value as TOML text (`12`, `0.8`, `"robust"`), the form `--set` takes.
struct KeyValue {
  std::string key;
  std::string value;
  bool operator==(const KeyValue&) const = default;
};

/// One axis: a scenario key (`section.key`, or `crowd.<element>.<id>.<attribute>`) and its values.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  ///< TOML text, as `--set` takes it.
  /// The `[axes.<group>]` table it is in, or empty. The axes of a group advance together (their i-th
  /// values go together) and count as one axis of the product, e.g. the premium and regular walking
  /// speeds, or the sizes of the two personFlows of one crowd size.
  std::string group;
};

/// A sweep file, read and checked (nothing run, the base scenario not yet loaded).
struct SweepSpec {
  enum class Combine {
    product,  ///< every combination of the axes' (and groups') values, first axis outermost
    zip       ///< the i-th value of every axis together; all axes have the same length
  };
  std::filesystem::path file;        ///< The sweep file as given.
  std::filesystem::path base;        ///< The base scenario, absolute.
  int repetitions = 1;               ///< Seeds per parameter point [-], [1, 10000].
  Combine combine = Combine::product;
  std::vector<KeyValue> set;         ///< `[set]`: constant overrides of every run, in file order.
  std::vector<SweepAxis> axes;       ///< `[axes]`, in file order.
};

/// One planned run.
struct PlannedRun {
  std::string id;                    ///< `<point>-r<repetition>`, stable: a function of the parameters only.
  std::string point;                 ///< 12 hex digits naming the parameter point (all repetitions share it).
  int repetition = 0;                ///< r in [0, repetitions).
  std::vector<KeyValue> axis_values; ///< One per axis, in the axes' order.
  std::uint64_t sumo_seed = 0;       ///< `sumo.seed` of this run: the point's (base or axis) + r.
  std::uint64_t initial_seed = 0;    ///< `uav.initial_seed` of this run: the point's + r.
  /// The complete `--set` list of the run: constant overrides, axis values (paths made absolute), seeds.
  std::vector<std::string> overrides;
};

/// A sweep's runs, in plan order (first axis outermost, repetitions innermost).
struct SweepPlan {
  std::filesystem::path sweep_file;  ///< Absolute.
  std::filesystem::path base;        ///< Absolute.
  std::vector<std::string> axis_keys;
  std::vector<PlannedRun> runs;
};

/// Reads and checks a sweep file: a malformed file, an unknown key, an empty axis, an axis also in
/// `[set]`, or zipped axes of different lengths is a SweepError before anything runs.
[[nodiscard]] SweepSpec load_sweep(const std::filesystem::path& file);

/// Plans every run of `spec`. Loads the base scenario with the constant overrides once (a ScenarioError
/// from it names the base file) for its seeds; the values of the axes are checked by each run.
[[nodiscard]] SweepPlan plan_sweep(const SweepSpec& spec);

/// Writes `plan` to `dir` (created): `plan.json` and `plan.csv`, each atomically. When `dir` already
/// holds a plan, the new one must contain every run of it (the sweep extended by new points or
/// repetitions); otherwise a SweepError says which runs would be lost, and nothing is written.
/// Returns the number of runs new to `dir`.
std::size_t write_plan(const SweepPlan& plan, const std::filesystem::path& dir);

/// Reads the plan `write_plan` wrote into `dir`; SweepError when there is none or it does not read.
[[nodiscard]] SweepPlan read_plan(const std::filesystem::path& dir);

/// The folder of a planned run.
[[nodiscard]] std::filesystem::path run_dir(const std::filesystem::path& sweep_dir, const std::string& run_id);

/// A value's TOML text as plain text for tables: strings unquoted, everything else as is.
[[nodiscard]] std::string display_value(const std::string& toml_text);

/// 64-bit FNV-1a: a stable hash (the same on every machine and build), for run ids.
[[nodiscard]] std::uint64_t fnv1a64(const std::string& bytes);

}  // namespace cosim
