#pragma once
/// @file channels.h
/// Channel switching (the paper's Algorithm 1).
///
/// The paper (clock = per_user, the default): every premium user m keeps its mean rate μ_m over the last
/// τ = `switch_interval_s` seconds. A UAV on the default channel 0 that serves a premium user m below its
/// target whose rate has not improved, C_m ≤ μ_m, moves to a free channel: the lowest channel ≥ 1 no
/// other alive UAV uses. μ_m exists once m has been seen for τ (before that nothing is decided for m);
/// it is the mean of m's rates sampled in [t − τ, t), unserved steps counting as 0.
///
/// Our departure for the per-user clock (`reach_horizon_s` = H > 0, the robust reading): a premium user
/// below target also counts as stalled when its present rate of improvement would not bring it to its
/// target ρ_m within H seconds, C_m + H·s_m < ρ_m, with s_m = (C_m − μ_m)/(t − t̄_m) its rate's slope
/// since the window's mean sample time t̄_m (exact for a rate rising linearly). A user whose rate creeps
/// up while damped UAVs converge slowly then triggers the switch that C_m ≤ μ_m alone never would.
/// H = 0: the paper's condition alone (docs/model.md, "Channel switching").
///
/// Our departure (clock = per_uav): a clock per UAV on the mean rate of the premium users it serves; the
/// UAV switches when that mean has not risen by more than `improvement_tolerance` (relative) for τ while
/// one of them is below target. The clock restarts at every improvement, every switch, and whenever none
/// of its premium users is below target, so τ is also the cool-down between decisions.
///
/// Our guard (`keep_regular_coverage`, the robust reading): a UAV on channel 0 does not leave it while a
/// regular user it serves has no other alive channel-0 UAV within range (after this step's decisions of
/// the UAVs before it), since regular users may use channel 0 only and would be left with no UAV at all,
/// unless another alive channel-0 UAV serves nobody (the seek term sends such a UAV to unserved users).
/// The decision is held, not blocked: it is taken again at the next step.
///
/// Either way, from then on the UAV serves premium users only (association.h: regular users use channel
/// 0 only). A UAV already on a private channel has no co-channel interference left to escape and does
/// not switch again. With no free channel nothing happens, counted in `blocked` (at most once per UAV per
/// τ). The paper keeps a switched UAV on its channel for good; with `release_idle_channels` (our option)
/// a UAV that has served no premium user for τ goes back to channel 0 and frees its channel.

#include "uav/association.h"
#include "uav/rates.h"
#include "uav/state.h"
#include "uav/types.h"

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <unordered_map>
#include <vector>

namespace uav {

/// Whose rate history decides a switch.
enum class SwitchClock { per_user, per_uav };
SwitchClock parse_switch_clock(std::string_view text);  ///< "per_user" | "per_uav"
const char* to_string(SwitchClock clock);

/// Channel-switching parameters. Defaults: the paper.
struct ChannelSwitchParams {
  double switch_interval_s = 5.0;       ///< τ, the window of μ_m (per_user) or the time without improvement
                                        ///< before a switch (per_uav) [s], (0, 1e6].
  SwitchClock clock = SwitchClock::per_user;  ///< The paper's per-user μ_m, or our per-UAV clock.
  double reach_horizon_s = 0.0;         ///< H of the reach test (per_user): switch also when C_m + H·s_m < ρ_m
                                        ///< [s], [0, 1e6]; 0 = off (the paper: C_m ≤ μ_m only).
  double improvement_tolerance = 0.01;  ///< per_uav: relative rise of the premium mean rate that counts as
                                        ///< an improvement [-], [0, 1].
  bool release_idle_channels = false;   ///< A private-channel UAV with no premium user for τ returns to 0.
  bool keep_regular_coverage = false;   ///< Hold a switch that would leave a served regular user with no
                                        ///< channel-0 UAV within range (our guard; the paper: false).
  /// Throws std::invalid_argument naming the field ("control.switch_interval_s", …).
  void validate() const;
};

/// One switch decision, for logs and outputs.
struct ChannelSwitch {
  int uav = -1;
  int from_channel = 0;
  int to_channel = 0;
  double time_s = 0.0;
};

/// Sets each switched UAV's channel.
void apply_switches(const std::vector<ChannelSwitch>& switches, SwarmState& state);

/// Per-UAV memory of Algorithm 1 across steps.
class ChannelSwitcher {
 public:
  ChannelSwitcher() = default;
  ChannelSwitcher(int uav_count, ChannelSwitchParams params);

  /// Decides the switches at time `now_s` from this step's association and rates (usually none).
  /// The state is not changed: apply them with apply_switches() when the step moves on, so the state
  /// of time t stays the one its rates were computed from. `fleet` gives the range of the
  /// keep_regular_coverage guard.
  std::vector<ChannelSwitch> decide(double now_s, const Users& users, const Association& association,
                                    const UserQos& qos, int channels_available, const SwarmState& state,
                                    const FleetParams& fleet);

  /// Switch attempts that found no free channel.
  [[nodiscard]] long blocked() const { return blocked_; }

  /// μ_m of the premium user with identity `id` (Users::ids, or its index) at the last decide(), or
  /// nullopt while it has been seen for less than τ (per_user clock only).
  [[nodiscard]] std::optional<double> mean_rate_mbps(std::uint64_t id) const;

 private:
  // A premium user's rates of the last τ seconds (per_user clock), in a ring that grows as needed.
  // Why not a deque: at 30,000 premium users the histories are tens of MB, out of cache once SUMO's step
  // has run on the other core; a ring touches one line at each end and a header, a deque several more.
  struct RateHistory {
    std::vector<std::pair<double, double>> ring;  // (time [s], rate [Mbps]); samples [head, head + count)
    std::size_t head = 0;
    std::size_t count = 0;
    double sum_mbps = 0.0;
    double time_sum_s = 0.0;  // sum of the samples' times, for t̄_m
    double first_seen_s = 0.0;
    double mean_mbps = 0.0;   // μ_m over [t − τ, t) at the last decide()
    bool has_mean = false;    // seen for τ
    long seen_update = 0;
    [[nodiscard]] const std::pair<double, double>& front() const { return ring[head]; }
    void pop_front();
    void push_back(double time_s, double rate_mbps);
    /// A new user's empty history from `now_s`, keeping the ring's room (a reused slot's).
    void restart(double now_s);
  };
  // Marks the UAVs that serve a premium user below target whose rate has not improved, or (reach
  // horizon H > 0) will not reach its target within H at its present rate of improvement (per_user).
  void flag_stalled_per_user(double now_s, const Users& users, const Association& association, const UserQos& qos);
  // keep_regular_coverage: whether UAV `uav` may leave channel 0: another alive channel-0 UAV serves
  // nobody, or every regular user `uav` serves has another alive channel-0 UAV within range
  // (channel_after: the channels once this step's decisions so far apply).
  // What the guard reads of the association: which UAVs serve anyone, and each UAV's regular users.
  struct CoverageIndex {
    std::vector<std::uint8_t> busy;   // per UAV: serves a user
    std::vector<int> first;           // per UAV: its regular users are regular_users[first[i], first[i + 1])
    std::vector<int> regular_users;   // in user order
    static CoverageIndex of(const Users& users, const Association& association, int uav_count);
  };
  [[nodiscard]] static bool regular_users_covered_without(int uav, const Users& users, const CoverageIndex& coverage,
                                                          const SwarmState& state, const std::vector<int>& channel_after,
                                                          const FleetParams& fleet);

  ChannelSwitchParams params_;
  // The histories in slots, found by user id; a user at the same index with the same id as at the last
  // update keeps its slot without a look-up (the co-simulation's dense indices are stable).
  std::vector<RateHistory> histories_;
  std::vector<int> free_slots_;
  std::unordered_map<std::uint64_t, int> slot_of_id_;
  std::vector<std::uint64_t> last_ids_;  // per user index at the last update (per_user)
  std::vector<int> last_slots_;          // their slots; -1: not premium
  long updates_ = 0;
  std::vector<double> reference_rate_mbps_;  // premium mean rate at the last improvement (per_uav)
  std::vector<double> reference_time_s_;     // when the clock last restarted; NaN = not started
  std::vector<double> last_blocked_s_;       // per UAV: when a switch was last blocked (per_user); NaN = never
  std::vector<double> premium_sum_mbps_;     // scratch
  std::vector<int> premium_count_;           // scratch
  std::vector<std::uint8_t> premium_below_;  // scratch: per UAV, a premium user below target (per_uav) or
                                             // below target and not improving (per_user)
  long blocked_ = 0;
};

}  // namespace uav
