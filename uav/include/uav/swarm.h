#pragma once
/// @file swarm.h
/// The facade: a const model (SwarmParams) and an explicit state (SwarmState), stepped in named stages.
///
/// One swarm step at time t, every stage timed:
///   evaluate(users, t):  associate → rates → channel switching      (QoS of the state at t; the
///                                                                    controller's switches are decided,
///                                                                    not yet applied)
///   advance(dt):         control (the controller, from the frozen state at t) → apply switches →
///                        integrate to t + dt
/// Callers that record outputs do so between the two, so recorded rates belong to recorded positions.
/// The swarm never branches on a mode: the controller (controller.h) named by control.mode is made by
/// its registered factory (controller_registry.h), or handed in.

#include "uav/approximate_interference.h"
#include "uav/association.h"
#include "uav/channels.h"
#include "uav/control_params.h"
#include "uav/controller.h"
#include "uav/controller_registry.h"
#include "uav/controllers/flocking.h"
#include "uav/controllers/kmeans.h"
#include "uav/controllers/qos.h"
#include "uav/dynamics.h"
#include "uav/failures.h"
#include "uav/metrics.h"
#include "uav/placement.h"
#include "uav/radio.h"
#include "uav/rates.h"
#include "uav/state.h"
#include "uav/types.h"

#include <memory>
#include <vector>

namespace uav {

/// The whole model. Sections mirror the scenario file's ([uav], [radio], [control]).
struct SwarmParams {
  FleetParams fleet;
  DynamicsParams dynamics;
  RadioParams radio;
  ControlParams control;                  ///< [control]: the mode, the reading, the shared gains.
  QosParams qos;                          ///< The qos controller's own keys (flat in [control]).
  FlockingParams flocking;                ///< flocking's own keys (flat in [control]).
  KmeansParams kmeans;                    ///< kmeans' own keys (flat in [control]).
  ChannelSwitchParams channel_switching;  ///< Algorithm 1, for any controller that uses it.
  /// Worker threads of the O(users × UAVs) stages [-], [0, 256]; 0 = one per core. Results are
  /// identical for every value (fixed chunking, ordered reduction).
  int threads = 0;

  /// Validates every section, that control.mode names a registered controller, and every value of
  /// control.options against its controller's declared keys; throws std::invalid_argument naming the
  /// parameter.
  void validate() const;
};

/// Wall time of each stage of the last step [s].
struct StageTimes {
  double associate_s = 0.0;
  double rates_s = 0.0;
  double channel_switching_s = 0.0;
  double control_s = 0.0;
  double integrate_s = 0.0;
  [[nodiscard]] double total_s() const {
    return associate_s + rates_s + channel_switching_s + control_s + integrate_s;
  }
  StageTimes& operator+=(const StageTimes& other);
};

/// Sets every model choice to `reading` and records it in params.control.reading:
///   paper   every choice as printed (the fields' defaults): attraction = qos, repulsion = deficit over
///           every unconnected user in range, over-capacity ramp on the UAV's own |M_i|, plain sums of
///           σ_ε, no damping, barrier, seek, unserved attraction or channel release, a lattice over r,
///           Algorithm 1 on each premium user's μ_m.
///   robust  the project's recommended departures (docs/model.md measures each): see the definition.
///   proactive   robust, with control.anticipation_s = 5 s on SUMO's plans: the user terms look ahead.
///   constrained robust, holding the minimum separation d and the backhaul graph as hard constraints.
/// Gains (a, b, c1, c2, β, ε, …) are Table 1's in both. Call it before applying individual overrides.
void apply_reading(Reading reading, SwarmParams& params);

class Swarm {
 public:
  /// Validates `params` and `initial` and makes the controller control.mode names; throws
  /// std::invalid_argument naming the parameter.
  Swarm(SwarmParams params, SwarmState initial);
  /// The same with a controller of the caller's (control.mode is then only recorded); null is API misuse.
  Swarm(SwarmParams params, SwarmState initial, std::unique_ptr<Controller> controller);

  /// Evaluates QoS of the current state for `users` at time `now_s` (associate, rates) and asks the
  /// controller for channel switches. Users are only borrowed, until advance(): the swarm keeps no
  /// per-user state. `users_time_s` is when the users stood where they are (default: now_s); with
  /// several swarm steps per crowd update it stays the update's time, so the crowd's velocity is
  /// estimated between updates, not between swarm steps.
  void evaluate(const Users& users, double now_s) { evaluate(users, now_s, now_s); }
  void evaluate(const Users& users, double now_s, double users_time_s);

  /// Asks the controller for every control input from the state frozen at the last evaluate(), applies
  /// the switches, then integrates over `dt_s` (> 0). Requires evaluate() before each advance().
  /// A controller that returns the wrong shape, a non-finite input for an alive UAV, or a switch to a
  /// failed UAV or a channel outside [0, K) makes it throw std::runtime_error naming the controller.
  void advance(double dt_s);

  /// Marks UAVs failed now (API misuse — an index out of range — throws std::out_of_range).
  void fail(const std::vector<int>& uav_ids);

  [[nodiscard]] const SwarmParams& params() const { return params_; }
  [[nodiscard]] const SwarmState& state() const { return state_; }
  [[nodiscard]] const Association& association() const { return association_; }
  [[nodiscard]] const UserQos& qos() const { return qos_; }
  [[nodiscard]] const ControlTerms& control_terms() const { return terms_; }
  [[nodiscard]] const std::vector<ChannelSwitch>& last_switches() const { return last_switches_; }
  /// Switches the controller wanted but found no free channel for (Controller::blocked_switches).
  [[nodiscard]] long blocked_switches() const { return controller_->blocked_switches(); }
  /// The controller flying this swarm.
  [[nodiscard]] const Controller& controller() const { return *controller_; }
  [[nodiscard]] const StageTimes& last_times() const { return last_times_; }
  /// Counters of the last rates stage's approximate interference sum (radio.interference_tolerance > 0;
  /// all 0 with the exact sum).
  [[nodiscard]] const InterferenceStats& interference_stats() const { return approximate_.stats(); }
  [[nodiscard]] const StageTimes& total_times() const { return total_times_; }

 private:
  [[nodiscard]] ControlView view() const;
  void check_switches() const;

  SwarmParams params_;
  SwarmState state_;
  ReceivedPowerTable power_;
  ApproximateInterference approximate_;  // buffers of the approximate interference sum, when on
  std::unique_ptr<Controller> controller_;
  Association association_;
  UserQos qos_;
  ControlTerms terms_;
  std::vector<ChannelSwitch> last_switches_;
  const Users* users_ = nullptr;  // borrowed between evaluate() and advance(); null: evaluate() first
  double now_s_ = 0.0;            // of the last evaluate()
  double users_time_s_ = 0.0;
  StageTimes last_times_;
  StageTimes total_times_;
};

}  // namespace uav
