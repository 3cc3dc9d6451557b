#pragma once
// The statistics of a run's summary.json (internal to cosim/src): averages over a window of recorded
// steps (the whole run, the converged window), the recovery after each failure event, and the JSON of
// QoS metrics. The loop (cosim.cpp) feeds them one recorded step at a time; they never see the swarm.

#include "cosim/recorder.h"
#include "uav/metrics.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace cosim::detail {

// One class's figures of one step, as summary.json's `final` reports them.
nlohmann::json class_json(const uav::ClassMetrics& m);

// JSON has no infinity: a figure that never got a value (fewer than two UAVs alive) is null.
nlohmann::json finite_or_null(double value);

// Time averages over the steps in which a class had users (a class absent from a step says nothing).
struct ClassAverage {
  long steps = 0;
  double served = 0, rate = 0, satisfied = 0, fulfilment = 0;
  void add(const uav::ClassMetrics& m);
  [[nodiscard]] nlohmann::json to_json() const;
};

// What summary.json reports of a window of recorded steps (the whole run, or the converged window): the
// per-class averages, the smallest UAV-UAV distance, its time average (the smallest distance of each
// step, averaged over the steps with two UAVs alive: P0's d ≤ ‖q_i − q_j‖ held on average, where the
// minimum shows the worst moment), the fraction of steps with a connected backhaul, and the fraction in
// which a connected backhaul could reach every user at all (uav::backhaul_span_feasible: a necessary
// condition, so the steps it calls infeasible certainly are).
struct WindowStats {
  ClassAverage premium, regular;
  long steps = 0, connected_steps = 0, feasible_steps = 0;
  double min_separation_m = std::numeric_limits<double>::infinity();  // +inf: never two UAVs alive
  double separation_sum_m = 0.0;
  long separation_steps = 0;
  void add(const uav::QosMetrics& qos, const SwarmFigures& figures);
  [[nodiscard]] double backhaul_connected_frac() const;
  [[nodiscard]] double backhaul_feasible_frac() const;
  /// The per-step minimum separation averaged over the window [m]; +inf when never two UAVs were alive.
  [[nodiscard]] double mean_min_separation_m() const;
};

// Time to recover after a failure event, per class: the satisfied fraction at the last recorded step
// before the event is the level to get back to; once it has dropped below that level, the first step at
// or above it again ends the recovery. No drop: 0 s. Never back: null. No users before, or none of them
// satisfied (nothing to recover: a level of 0 cannot drop): null.
struct RecoveryTracker {
  struct ClassState {
    std::optional<double> before;
    bool dropped = false;
    std::optional<double> recovery_s;
    bool done = false;
  };
  double event_time_s = 0.0;
  std::array<ClassState, 2> classes;  // premium, regular

  // `last_qos`: the last recorded step before the event at `time_s`, if `recorded_before`.
  RecoveryTracker(double time_s, const uav::QosMetrics& last_qos, bool recorded_before);
  // A recorded step at `time_s`, after the event.
  void add(double time_s, const uav::QosMetrics& qos);
  // Class `c`'s recovery time [s] (0 premium, 1 regular), nullopt for null.
  [[nodiscard]] std::optional<double> result(std::size_t c) const;
  [[nodiscard]] nlohmann::json to_json() const;
};

// The longest recovery of class `c` over the run's failure events; null when none fired, or when one
// never recovered (or had no users of the class before it).
[[nodiscard]] nlohmann::json worst_recovery_s(const std::vector<RecoveryTracker>& recoveries, std::size_t c);

}  // namespace cosim::detail
