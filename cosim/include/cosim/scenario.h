#pragma once
/// @file scenario.h
/// A scenario file (TOML) resolved into one plain struct. Every key, its unit, default and range is
/// listed by `scenario_keys()` and documented in docs/scenario.md; an unknown key is an error.
///
/// Times: `[run] duration_s` and `[[failures]] time_s` count from the swarm's start, which is SUMO's
/// begin time plus `[run] warmup_s`; output `time_s` columns are SUMO's own clock. Positions: SUMO's network frame [m]. Paths: relative to the
/// scenario file's folder.

#include "cosim/crowd.h"
#include "cosim/person_source.h"
#include "cosim/route_overrides.h"
#include "uav/swarm.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cosim {

/// Raised for any problem with a scenario: `what()` names the file (and line:column where known),
/// the key and what is wrong.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where the UAVs start.
struct InitialPlacement {
  enum class Kind { random, grid, explicit_positions };
  Kind kind = Kind::random;
  std::array<double, 4> box_m{0.0, -50.0, 300.0, 50.0};  ///< [xmin, ymin, xmax, ymax] [m], network frame.
  std::uint64_t seed = 7;                               ///< Seed of `random` placement.
  std::vector<std::array<double, 2>> positions_m;       ///< `explicit` positions [m], one per UAV.
};

/// Where the users come from: SUMO's walking persons, or fixed users read from a CSV file
/// (static_source.h, docs/crowds.md "Fixed users").
struct UserSource {
  enum class Kind {
    sumo,        ///< `[users] source = "sumo"` (default): the persons of `[sumo] config`.
    static_file  ///< `[users] source = "static"`: the rows of `file`, standing still; no SUMO runs.
  };
  Kind kind = Kind::sumo;
  /// The users file (CSV) of `static_file`, absolute and normalized (given relative to the scenario
  /// file's folder); empty for `sumo`.
  std::filesystem::path file;
};

/// The run itself.
struct RunParams {
  double warmup_s = 0.0;                ///< SUMO alone before the swarm starts (fills a city) [s], [0, 1e7].
  double duration_s = 300.0;            ///< Simulated time to run, from the swarm's start [s], (0, 1e7].
  double record_users_every_s = 1.0;    ///< users.csv period [s], a whole number of SUMO steps; 0 = never.
  int swarm_substeps = 1;               ///< Swarm steps per SUMO step [-], [1, 1000].
  double converged_window_frac = 1.0 / 3.0;  ///< The last fraction of the run whose averages summary.json
                                             ///< reports as `converged` (after formation) [-], (0, 1].
  bool failures_enabled = true;         ///< `[run] failures`: false drops every [[failures]] event.
  /// `[run] overlap_sumo`: SUMO takes step k+1 on the calling thread while the swarm takes step k on a
  /// second one (cosim.h); false runs the loop's sequential order on one thread, for when other runs
  /// fill the cores (a sweep's runs). Outputs do not depend on it.
  bool overlap_sumo = true;
};

/// Everything a co-simulation run needs.
struct Scenario {
  std::filesystem::path file;  ///< The scenario file as given.
  /// `config` resolved against the scenario file's folder (empty for static users); `step_length_s` and
  /// `seed` (the seed of failure choices) apply to static users too.
  SumoLaunch sumo;
  UserSource users;            ///< SUMO's persons or fixed users from a file.
  RunParams run;
  int uav_count = 15;          ///< m [-], [1, 100000].
  InitialPlacement initial;
  uav::SwarmParams swarm;      ///< Model parameters ([uav], [radio], [control]).
  QosTargets qos{60.0, 10.0};  ///< Class targets [Mbps] for vTypes without `qos.target_mbps`.
  std::vector<uav::FailureEvent> failures;
  /// The `[crowd]` and `--set crowd.<element>.<id>.<attribute>=value` keys (route_overrides.h), one per
  /// key (the last --set of a key wins over the file), sorted by element, id and attribute.
  std::vector<CrowdOverride> crowd;
  /// What they change in the files of `sumo.config`, found when the scenario loads (summary.json's
  /// `crowd_overrides`); empty without crowd keys.
  std::vector<CrowdChange> crowd_changes;

  /// The initial swarm state from `initial` (deterministic for a seed).
  [[nodiscard]] uav::SwarmState initial_state() const;
  /// The fully resolved configuration, with the file's section and key names; `crowd` nests element →
  /// id → attribute → the attribute text.
  [[nodiscard]] nlohmann::json resolved() const;
};

/// One documented key.
struct ScenarioKey {
  std::string section;  ///< e.g. "radio" ("failures" for [[failures]] entries).
  std::string key;      ///< e.g. "tx_power_dbm".
  std::string unit;     ///< e.g. "dBm", "-" for none.
  std::string default_value;
  std::string description;  ///< Meaning and valid range.
  /// The controller whose own key this is ("qos", "kmeans", a user's …); empty for keys every controller
  /// shares. A built-in controller's keys are in section "control", any other's in "control.<name>".
  std::string controller = {};
};

/// Every key a scenario file may contain, in documentation order.
[[nodiscard]] const std::vector<ScenarioKey>& scenario_keys();

/// True for "failures.<N>.<field>", the --set and sweep form of a [[failures]] event's field: N a decimal
/// event index of at most 6 digits, field time_s, fraction or uav_ids. Whether event N exists is checked
/// by load_scenario.
[[nodiscard]] bool is_failures_key(const std::string& key);

/// The table and key of a dotted scenario key (not a crowd or failures key): "radio.noise_dbm" →
/// {"radio", "noise_dbm"}; "control.<name>.<key>", a key of a controller that keeps its keys in
/// [control.<name>], → {"control.<name>", "<key>"}. Whether the key exists is not checked; a key without
/// a dot gives an empty table.
[[nodiscard]] std::pair<std::string, std::string> split_scenario_key(const std::string& dotted);

/// Reads, resolves and validates a scenario file. `overrides` are "section.key=value" strings applied
/// on top of the file (value in TOML syntax; a bare word is a string), "crowd.<element>.<id>.<attribute>=value"
/// for crowd keys, "failures.<N>.<field>=value" for a field of the N-th [[failures]] event (N = their
/// number adds one). With `[users] source = "static"` the users file is read and checked here too, and with
/// crowd keys the route and additional files of `[sumo] config` (plan_crowd_overrides), so that a bad
/// file or key stops a run before it writes anything.
/// Throws ScenarioError.
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace cosim
