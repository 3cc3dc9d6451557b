#pragma once
/// @file cosim.h
/// The co-simulation loop: SUMO walks the crowd, the swarm follows.
///
/// Order of one run (Δ = sumo.step_length_s, h = Δ / run.swarm_substeps):
///
///     OUT/crowd/ ← the route files crowd keys change (route_overrides.h), for SUMO to load instead
///     source ← open SUMO (libsumo in this process; with --gui a sumo-gui process through libtraci, the
///              same coupling code), or fixed users from a CSV (any PersonSource works)
///     live   ← source.live_view()                # --gui only (sumo-gui draws); else none (nullptr)
///     swarm  ← Swarm(model, initial placement); failures ← FailureSchedule(events, seed)
///     step SUMO alone for run.warmup_s; t0 ← source.time  # the swarm's start
///     while source.time − t0 < run.duration_s:
///         stop requested (Ctrl-C)? → failed summary, RunInterrupted  # checked before each step
///         live.show(newest published view)       # --gui only, if one came since: POIs and polygons,
///                                                #   drawn with SUMO's next frame; never read back
///         source.step()                          # SUMO advances to t = t0 + kΔ
///         crowd.update(source)                   # read every walking person at t; new ids → dense
///                                                #   indices, class/target from their vType, once
///         swarm.fail(failures.fire_due(t − t0))  # scheduled failures take effect at t
///         for s in 0 … substeps−1:               # persons stand still between SUMO steps
///             swarm.evaluate(crowd.users, t + s·h)   # associate → rates → channel switching
///             once, when the first users are there:  # warn (stderr, summary.warnings) if no UAV is
///                 warn_if_out_of_reach()             #   in range of any and nothing seeks them
///             if s = 0:
///                 record(t)                      # timeseries + uavs every step, users every
///                                                #   record_users_every_s: rates of exactly the
///                                                #   positions written in the same rows
///                 warn once if nobody served for 30 s in a row while users were there (any controller)
///                 publish view(t)                # --gui only: a copy of the UAVs (positions,
///                                                #   channels, alive) and served premium users
///             swarm.advance(h)                   # control from the frozen state → integrate
///     end_time ← source.time
///     live.finish_view(view of the last t)       # --gui only: draw it, frame it, --screenshot (steps
///                                                #   sumo-gui on: its screenshots come after a step)
///     recorder.complete(summary)                 # CSVs renamed, summary.json written last (whole-run
///                                                #   and converged-window averages, docs/outputs.md)
///
/// Two threads: SUMO never reads the swarm, so the loop body after `crowd.update` (failures, the
/// swarm's steps, recording, publishing views) runs on a second thread, on a copy of the crowd (a
/// frame), while SUMO computes the next steps; at most seven frames wait (two with a live view).
/// Frames are taken in order, so the outputs are byte for byte those of the sequential loop above.
/// SUMO (libsumo, libtraci) is called from the first thread only: a view published by the swarm thread
/// waits in a one-slot mailbox that the SUMO thread empties before each step, so the UAVs drawn trail the
/// persons drawn by one to three steps;
/// a view not taken before the next is published is dropped, and so is any the live view draws no time for
/// (sumo-gui draws at most 25 a second of wall time). Views only ever flow from the swarm to SUMO, which
/// is why a run with --gui writes the same CSVs as one without. `run.overlap_sumo = false` runs the
/// sequential loop above as written, on one thread (a sweep's runs: the runs fill the cores).
///
/// Wall time is split into SUMO (step + reading persons; with --gui the step waits for sumo-gui's
/// frame), swarm (its stages), recording and, with --gui, drawing; swarm and recording overlap SUMO.

#include "cosim/crowd.h"
#include "cosim/live_view.h"
#include "cosim/person_source.h"
#include "cosim/recorder.h"
#include "cosim/scenario.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

namespace cosim {

/// A snapshot for progress displays, once per SUMO step.
struct Progress {
  double elapsed_s = 0.0;   ///< Simulated time since SUMO's begin [s].
  double duration_s = 0.0;  ///< The run's duration [s].
  uav::QosMetrics qos;
  int uavs_alive = 0;
  int channel_switches = 0;
};

using ProgressCallback = std::function<void(const Progress&)>;

/// Opens the users of `scenario`: libsumo loaded with `scenario.sumo` (`[users] source = "sumo"`), or
/// the fixed users of `scenario.users.file` stepping at `scenario.sumo.step_length_s` (`"static"`).
/// With crowd keys (`scenario.crowd`), first writes the files they change to `out_dir`/crowd/ and has
/// SUMO load those (route_overrides.h); as that is the run's first write to `out_dir`, it removes a
/// summary.json an earlier run left there. Without crowd keys it writes nothing.
/// With `gui`, SUMO is a sumo-gui process that shows the run live (open_sumo_gui): the display and `gui`
/// are checked before anything is written.
/// Throws SumoError when SUMO refuses its configuration (or, with `gui`, there is no display or sumo-gui
/// fails to start), StaticUsersError when the users file no longer reads (load_scenario has checked it
/// once), CrowdOverrideError when the route files changed since the scenario loaded or cannot be written,
/// std::invalid_argument for `gui` with fixed users (no SUMO to show them in) or bad `gui` options,
/// std::logic_error when libsumo is already open here.
[[nodiscard]] std::unique_ptr<PersonSource> open_person_source(const Scenario& scenario, const std::filesystem::path& out_dir,
                                                               const std::optional<GuiOptions>& gui = std::nullopt);

/// Thrown by run_cosimulation when asked to stop (`stop`, e.g. Ctrl-C through SigintStop): the run ended
/// at the step it had reached, its CSVs left as `.partial` files and its summary.json "failed" with
/// `error` = what(), "interrupted at t = 42.0 s of 300 s".
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(double time_s, double duration_s);
  double time_s;      ///< Simulated time the swarm had reached, since its start [s].
  double duration_s;  ///< The run's duration [s].
};

/// While alive, SIGINT (Ctrl-C) sets requested() instead of ending the process, so that a run can stop
/// between two steps and say where it stopped; a second SIGINT ends the process as before (the handler
/// is installed once: the default action comes back with the first). Restores the previous handler.
class SigintStop {
 public:
  SigintStop();
  ~SigintStop();
  SigintStop(const SigintStop&) = delete;
  SigintStop& operator=(const SigintStop&) = delete;
  /// True once SIGINT came.
  [[nodiscard]] const std::atomic<bool>& requested() const;
};

/// Runs `scenario` against `source` (from open_person_source, or any PersonSource), writing outputs to `out_dir`;
/// draws the swarm in `source.live_view()` when it has one.
/// Returns the summary written to summary.json. On any error, writes a failed summary and rethrows.
/// When `stop` is set (checked before every SUMO step), ends the run there with a failed summary and
/// throws RunInterrupted; so does any error that follows a stop (a sumo-gui that got the same Ctrl-C).
/// A run without crowd keys removes the files of `out_dir`/crowd/ an earlier run wrote (route_overrides.h).
nlohmann::json run_cosimulation(const Scenario& scenario, PersonSource& source, const std::filesystem::path& out_dir,
                                const ProgressCallback& progress = {}, const std::atomic<bool>* stop = nullptr);

/// The link-budget report of a scenario's targets: best rate, per-class reach and feasibility.
[[nodiscard]] nlohmann::json link_budget_report(const Scenario& scenario);

}  // namespace cosim
