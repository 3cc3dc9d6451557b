#pragma once
/// @file controller.h
/// The one controller interface: what a controller sees of a step, and what it returns.
///
/// Every controller (the paper's QoS controller, flocking, static, k-means, and any a user writes in
/// C++ or Python) implements `Controller`. The swarm (swarm.h) calls it twice per step, both times with
/// the same frozen view of time t, before any UAV moves:
///
///     evaluate(users, t):  associate → rates → channel switching: controller.choose_channels(view)
///     advance(h):          control: controller.control(view) → apply the switches → integrate
///
/// The swarm applies the requested channel switches (checked: an alive UAV, a channel in [0, K)) and
/// integrates the control input under the dynamics' speed and acceleration limits; it never reads a
/// mode. A controller that keeps memory between steps (Algorithm 1's rate histories, a k-means plan, a
/// crowd velocity estimate) keeps it in its own members, and only there.
///
/// What the view reveals: every user, as a centralised planner sees them (k-means does). A distributed
/// controller, such as the paper's, uses only the users within each UAV's range: `users_in_range()`
/// gives that view, built once per view on first use.
///
/// Frames and units: positions in the ground frame [m] (x east, y north; UAVs at altitude_m), velocities
/// [m/s], control inputs horizontal accelerations [m/s²], rates [Mbps], times [s].

#include "uav/association.h"
#include "uav/channels.h"
#include "uav/dynamics.h"
#include "uav/radio.h"
#include "uav/rates.h"
#include "uav/state.h"
#include "uav/types.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace uav {

/// The users each UAV could serve by range alone (3-D distance ≤ r, any class, any channel), as
/// compressed rows: UAV i's users are `users[offsets[i] .. offsets[i+1])`, in increasing user index.
/// Failed UAVs have none.
struct UsersInRange {
  std::vector<int> offsets;  ///< m + 1 offsets into `users`.
  std::vector<int> users;    ///< Dense user indices.
  /// The number of users within range of UAV `uav`.
  [[nodiscard]] int count(int uav) const {
    return offsets[static_cast<std::size_t>(uav) + 1] - offsets[static_cast<std::size_t>(uav)];
  }
};

/// Builds UsersInRange for `users` and `state` with the fleet's range (a horizontal radius of
/// sqrt(r² − H²)).
[[nodiscard]] UsersInRange users_in_range(const Users& users, const SwarmState& state, const FleetParams& fleet);

/// Everything a controller may read at time t, frozen: the swarm's state, the users, and the QoS the
/// swarm evaluated for them. Borrowed for the duration of one call; do not keep references to it.
struct ControlView {
  double time_s = 0.0;             ///< The swarm's time t [s].
  double users_time_s = 0.0;       ///< When the users stood where they are [s] (≤ time_s: with several
                                   ///< swarm steps per crowd update, the update's time).
  const Users& users;              ///< Positions, classes, targets and stable ids of the users.
  const SwarmState& state;         ///< Positions, velocities, channels and the alive mask of the UAVs.
  const Association& association;  ///< Who serves whom at t (association.h).
  const UserQos& qos;              ///< SINR, rate and satisfaction of every user at t (rates.h).
  const FleetParams& fleet;        ///< Altitude, separation d, range r, capacity N^max.
  const DynamicsParams& dynamics;  ///< The speed and acceleration limits the integrator applies.
  const RadioParams& radio;        ///< The link budget (radio.h); radio.channels = K.
  int threads = 1;                 ///< Worker threads the swarm uses (0: one per core); results must not
                                   ///< depend on it.
  /// The link budget as the swarm evaluated it: P_r [mW] at any horizontal distance (radio.h), so a
  /// controller can predict a user's SINR at another UAV position with the rates' own numbers. Always
  /// set by the swarm; null only in views a test builds by hand.
  const ReceivedPowerTable* power = nullptr;
  /// The step the swarm integrates this control input over [s]: set in control(), 0 in
  /// choose_channels (not yet known) and in views a test builds by hand unless it sets it. A
  /// controller that predicts the integrator's step (controllers/constrained.h) reads it.
  double step_s = 0.0;

  /// The distributed view: each UAV's users within range. Built on first use, then kept for this view.
  [[nodiscard]] const UsersInRange& users_in_range() const;

  /// The cache of users_in_range(); leave it empty.
  mutable std::optional<UsersInRange> users_in_range_cache{};
};

/// A controller's output for one step (2 x m each, [m/s²]). `total` is the control input u_i the
/// swarm integrates; the other terms are diagnostics of controllers built from the flocking terms
/// (u = f + g + h) and may stay zero. The swarm sets every matrix to zeros of the right size before
/// each call, and zeroes `total` of failed UAVs after it.
struct ControlTerms {
  Eigen::Matrix2Xd lattice;     ///< f_i
  Eigen::Matrix2Xd consensus;   ///< g_i
  Eigen::Matrix2Xd incentive;   ///< h_i (qos; the seek term for idle UAVs) or the γ-navigation term (flocking)
  Eigen::Matrix2Xd total;       ///< u_i, the control input
  std::vector<std::uint8_t> seeking;  ///< m flags: 1 where h_i is the seek term this step

  /// Zeros of the right size for m UAVs.
  void reset(int uav_count);
};

/// A swarm controller. One instance flies one swarm for one run; it is created by its registered
/// factory (controller_registry.h) with the run's parameters and the number of UAVs.
class Controller {
 public:
  virtual ~Controller() = default;
  Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Stage "channel switching" of evaluate(): appends the channel changes this controller wants at
  /// view.time_s to `switches` (which arrives empty). They are applied in advance(), after control(),
  /// so the state of time t stays the one its rates were computed from. Default: no change.
  /// Algorithm 1 is a part any controller can use for this (channels.h: ChannelSwitcher;
  /// controllers/channel_switching.h wraps any controller with it).
  virtual void choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches);

  /// Stage "control" of advance(): writes each UAV's control input into `out.total` (2 x m, [m/s²]),
  /// from the same view as choose_channels. Entries of failed UAVs are ignored.
  virtual void control(const ControlView& view, ControlTerms& out) = 0;

  /// Switches this controller wanted but found no free channel for, so far (summary.json's
  /// `blocked_channel_switches`). Default: 0.
  [[nodiscard]] virtual long blocked_switches() const { return 0; }
};

}  // namespace uav
