#include "uav/channels.h"

#include "check.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace uav {
namespace {

// The lowest channel ≥ 1 that no alive UAV uses, or -1.
int lowest_free_channel(const std::vector<std::uint8_t>& used) {
  for (std::size_t c = 1; c < used.size(); ++c)
    if (!used[c]) return static_cast<int>(c);
  return -1;
}

}  // namespace

SwitchClock parse_switch_clock(std::string_view text) {
  if (text == "per_user") return SwitchClock::per_user;
  if (text == "per_uav") return SwitchClock::per_uav;
  throw std::invalid_argument("control.switch_clock = \"" + std::string(text) +
                              "\": must be \"per_user\" (each premium user's mean rate over τ, the paper) or "
                              "\"per_uav\" (a clock per UAV on its premium users' mean rate)");
}

const char* to_string(SwitchClock clock) { return clock == SwitchClock::per_user ? "per_user" : "per_uav"; }

void ChannelSwitchParams::validate() const {
  detail::check_range("control.switch_interval_s", switch_interval_s, 0.0, 1e6, true);
  detail::check_range("control.switch_reach_horizon_s", reach_horizon_s, 0.0, 1e6);
  detail::check_range("control.switch_improvement_tolerance", improvement_tolerance, 0.0, 1.0);
}

ChannelSwitcher::ChannelSwitcher(int uav_count, ChannelSwitchParams params)
    : params_(params),
      reference_rate_mbps_(static_cast<std::size_t>(uav_count), 0.0),
      reference_time_s_(static_cast<std::size_t>(uav_count), std::numeric_limits<double>::quiet_NaN()),
      last_blocked_s_(static_cast<std::size_t>(uav_count), std::numeric_limits<double>::quiet_NaN()) {
  params_.validate();
}

std::optional<double> ChannelSwitcher::mean_rate_mbps(std::uint64_t id) const {
  const auto it = slot_of_id_.find(id);
  if (it == slot_of_id_.end()) return std::nullopt;
  const RateHistory& h = histories_[static_cast<std::size_t>(it->second)];
  if (!h.has_mean) return std::nullopt;
  return h.mean_mbps;
}

void ChannelSwitcher::RateHistory::pop_front() {
  assert(count > 0);
  head = head + 1 == ring.size() ? 0 : head + 1;
  --count;
}

void ChannelSwitcher::RateHistory::push_back(double time_s, double rate_mbps) {
  if (count == ring.size()) {  // full: twice the room, oldest first
    std::vector<std::pair<double, double>> grown(std::max<std::size_t>(8, 2 * ring.size()));
    for (std::size_t a = 0; a < count; ++a) grown[a] = ring[(head + a) % ring.size()];
    ring = std::move(grown);
    head = 0;
  }
  std::size_t back = head + count;
  if (back >= ring.size()) back -= ring.size();
  ring[back] = {time_s, rate_mbps};
  ++count;
}

void ChannelSwitcher::RateHistory::restart(double now_s) {
  // Every field from its member default (one list of them to keep), but the ring's room.
  std::vector<std::pair<double, double>> room = std::move(ring);
  *this = RateHistory{};
  ring = std::move(room);
  first_seen_s = now_s;
}

void ChannelSwitcher::flag_stalled_per_user(double now_s, const Users& users, const Association& association,
                                            const UserQos& qos) {
  ++updates_;
  const double tau_s = params_.switch_interval_s;
  const int n = users.size();
  std::vector<std::uint64_t> ids(static_cast<std::size_t>(n));
  std::vector<int> slots(static_cast<std::size_t>(n), -1);
  std::size_t seen = 0;  // distinct histories seen at this update
  for (int k = 0; k < n; ++k) {
    const auto u = static_cast<std::size_t>(k);
    const std::uint64_t id = users.ids.empty() ? static_cast<std::uint64_t>(k) : users.ids[u];
    ids[u] = id;
    if (users.classes[u] != UserClass::premium) continue;
    int slot = u < last_ids_.size() && last_ids_[u] == id ? last_slots_[u] : -1;
    if (slot < 0) {
      auto [it, joined] = slot_of_id_.try_emplace(id, -1);
      if (joined) {
        if (free_slots_.empty()) {
          it->second = static_cast<int>(histories_.size());
          histories_.emplace_back();
        } else {
          it->second = free_slots_.back();
          free_slots_.pop_back();
        }
        histories_[static_cast<std::size_t>(it->second)].restart(now_s);
      }
      slot = it->second;
    }
    slots[u] = slot;
    RateHistory& h = histories_[static_cast<std::size_t>(slot)];
    // The window [t − τ, t); 1e-9 s slack: the clock accumulates dt in floating point.
    while (h.count > 0 && h.front().first < now_s - tau_s - 1e-9) {
      h.sum_mbps -= h.front().second;
      h.time_sum_s -= h.front().first;
      h.pop_front();
    }
    h.has_mean = h.count > 0 && now_s - h.first_seen_s + 1e-9 >= tau_s;
    h.mean_mbps = h.has_mean ? h.sum_mbps / static_cast<double>(h.count) : 0.0;
    const double rate_mbps = qos.rate_mbps[u];
    const int uav = association.serving_uav[u];
    if (h.has_mean && uav >= 0 && !qos.satisfied[u]) {
      // C_m ≤ μ_m, up to the rounding of the running sum (a rate that stays put must count as not improved).
      bool stalled = rate_mbps <= h.mean_mbps * (1.0 + 1e-12) + 1e-12;
      if (!stalled && params_.reach_horizon_s > 0.0) {
        // The reach test: s_m = (C_m − μ_m)/(t − t̄_m) > 0 here, t̄_m < t since every sample is older.
        const double mean_time_s = h.time_sum_s / static_cast<double>(h.count);
        const double slope_mbps_per_s = (rate_mbps - h.mean_mbps) / (now_s - mean_time_s);
        stalled = rate_mbps + params_.reach_horizon_s * slope_mbps_per_s < users.target_rate_mbps[u];
      }
      if (stalled) premium_below_[static_cast<std::size_t>(uav)] = 1;
    }
    h.push_back(now_s, rate_mbps);
    h.sum_mbps += rate_mbps;
    h.time_sum_s += now_s;
    if (h.seen_update != updates_) ++seen;
    h.seen_update = updates_;
  }
  // Users that left are forgotten: one that comes back starts a new history.
  if (seen != slot_of_id_.size()) {
    std::erase_if(slot_of_id_, [this](const auto& entry) {
      if (histories_[static_cast<std::size_t>(entry.second)].seen_update == updates_) return false;
      free_slots_.push_back(entry.second);
      return true;
    });
  }
  last_ids_ = std::move(ids);
  last_slots_ = std::move(slots);
}

ChannelSwitcher::CoverageIndex ChannelSwitcher::CoverageIndex::of(const Users& users, const Association& association,
                                                                   int uav_count) {
  CoverageIndex index;
  index.busy.assign(static_cast<std::size_t>(uav_count), 0);
  index.first.assign(static_cast<std::size_t>(uav_count) + 1, 0);
  for (int k = 0; k < users.size(); ++k) {
    const int serving = association.serving_uav[static_cast<std::size_t>(k)];
    if (serving < 0) continue;
    index.busy[static_cast<std::size_t>(serving)] = 1;
    if (users.classes[static_cast<std::size_t>(k)] == UserClass::regular) ++index.first[static_cast<std::size_t>(serving) + 1];
  }
  for (int i = 0; i < uav_count; ++i) index.first[static_cast<std::size_t>(i) + 1] += index.first[static_cast<std::size_t>(i)];
  index.regular_users.resize(static_cast<std::size_t>(index.first.back()));
  std::vector<int> fill(index.first.begin(), index.first.end() - 1);
  for (int k = 0; k < users.size(); ++k) {
    const int serving = association.serving_uav[static_cast<std::size_t>(k)];
    if (serving < 0 || users.classes[static_cast<std::size_t>(k)] != UserClass::regular) continue;
    index.regular_users[static_cast<std::size_t>(fill[static_cast<std::size_t>(serving)]++)] = k;
  }
  return index;
}

bool ChannelSwitcher::regular_users_covered_without(int uav, const Users& users, const CoverageIndex& coverage,
                                                    const SwarmState& state, const std::vector<int>& channel_after,
                                                    const FleetParams& fleet) {
  // An idle UAV on channel 0 (serving nobody at t) will be sent to users left unserved (the seek term):
  // the switch strands nobody for good.
  const int m = state.size();
  for (int j = 0; j < m; ++j) {
    const auto v = static_cast<std::size_t>(j);
    if (j != uav && state.alive[v] && channel_after[v] == 0 && !coverage.busy[v]) return true;
  }
  // In range: 3-D distance ≤ r at altitude H, as association.h's test.
  const double reach_sq_m2 = fleet.comm_range_m * fleet.comm_range_m - fleet.altitude_m * fleet.altitude_m;
  for (int a = coverage.first[static_cast<std::size_t>(uav)]; a < coverage.first[static_cast<std::size_t>(uav) + 1]; ++a) {
    const int k = coverage.regular_users[static_cast<std::size_t>(a)];
    bool covered = false;
    for (int j = 0; j < m && !covered; ++j) {
      const auto v = static_cast<std::size_t>(j);
      covered = j != uav && state.alive[v] && channel_after[v] == 0 &&
                (state.positions_m.col(j) - users.positions_m.col(k)).squaredNorm() <= reach_sq_m2;
    }
    if (!covered) return false;
  }
  return true;
}

void apply_switches(const std::vector<ChannelSwitch>& switches, SwarmState& state) {
  for (const ChannelSwitch& cs : switches) state.channels.at(static_cast<std::size_t>(cs.uav)) = cs.to_channel;
}

std::vector<ChannelSwitch> ChannelSwitcher::decide(double now_s, const Users& users, const Association& association,
                                                   const UserQos& qos, int channels_available, const SwarmState& state,
                                                   const FleetParams& fleet) {
  const int m = state.size();
  const int n = users.size();
  premium_sum_mbps_.assign(static_cast<std::size_t>(m), 0.0);
  premium_count_.assign(static_cast<std::size_t>(m), 0);
  premium_below_.assign(static_cast<std::size_t>(m), 0);
  const bool per_user = params_.clock == SwitchClock::per_user;
  for (int k = 0; k < n; ++k) {
    const int uav = association.serving_uav[static_cast<std::size_t>(k)];
    if (uav < 0 || users.classes[static_cast<std::size_t>(k)] != UserClass::premium) continue;
    premium_sum_mbps_[static_cast<std::size_t>(uav)] += qos.rate_mbps[static_cast<std::size_t>(k)];
    ++premium_count_[static_cast<std::size_t>(uav)];
    if (!per_user && !qos.satisfied[static_cast<std::size_t>(k)]) premium_below_[static_cast<std::size_t>(uav)] = 1;
  }
  // per_user: premium_below_ marks the UAVs serving a premium user below target with C_m ≤ μ_m (or, with
  // a reach horizon, one that will not reach its target within it).
  if (per_user) flag_stalled_per_user(now_s, users, association, qos);

  std::vector<std::uint8_t> used(static_cast<std::size_t>(channels_available), 0);
  for (int i = 0; i < m; ++i)
    if (state.alive[static_cast<std::size_t>(i)]) used[static_cast<std::size_t>(state.channels[static_cast<std::size_t>(i)])] = 1;

  std::vector<ChannelSwitch> switches;
  std::vector<int> channel_after = state.channels;  // with the decisions taken so far this step
  auto take = [&](int i, int from, int to) {
    switches.push_back({i, from, to, now_s});
    channel_after[static_cast<std::size_t>(i)] = to;
  };
  // keep_regular_coverage: a switch that would strand a served regular user is held until the next step.
  // Who serves whom, indexed once per decision and only if the guard is asked.
  std::optional<CoverageIndex> coverage;
  auto held = [&](int i) {
    if (!params_.keep_regular_coverage) return false;
    if (!coverage) coverage = CoverageIndex::of(users, association, m);
    return !regular_users_covered_without(i, users, *coverage, state, channel_after, fleet);
  };
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (!state.alive[u]) continue;
    const double mean_rate = premium_count_[u] > 0 ? premium_sum_mbps_[u] / premium_count_[u] : 0.0;
    auto restart = [&] {
      reference_rate_mbps_[u] = mean_rate;
      reference_time_s_[u] = now_s;
    };
    if (state.channels[u] != 0) {
      // On a private channel: only the (optional) release back to channel 0 is left to decide.
      if (!params_.release_idle_channels || premium_count_[u] > 0 || std::isnan(reference_time_s_[u])) {
        restart();
        continue;
      }
      if (now_s - reference_time_s_[u] + 1e-9 < params_.switch_interval_s) continue;
      restart();
      used[static_cast<std::size_t>(state.channels[u])] = 0;
      take(i, state.channels[u], 0);
      continue;
    }
    if (per_user) {
      restart();  // keeps the release clock of a UAV that switches now
      if (!premium_below_[u]) continue;
      // The guard (a scan of the UAV's regular users) only where its answer matters: before a switch,
      // and before counting a blocked attempt (a held UAV is not blocked). Once every channel is taken,
      // most stalled UAVs need neither, every step: at 100,000 walkers this saved ~40 ms a step.
      const int free_channel = lowest_free_channel(used);
      if (free_channel < 0) {
        if ((std::isnan(last_blocked_s_[u]) || now_s - last_blocked_s_[u] + 1e-9 >= params_.switch_interval_s) &&
            !held(i)) {
          ++blocked_;
          last_blocked_s_[u] = now_s;
        }
        continue;
      }
      if (held(i)) continue;
      used[static_cast<std::size_t>(free_channel)] = 1;
      take(i, 0, free_channel);
      continue;
    }
    if (!premium_below_[u] || std::isnan(reference_time_s_[u])) {
      restart();
      continue;
    }
    if (mean_rate > reference_rate_mbps_[u] * (1.0 + params_.improvement_tolerance)) {
      restart();
      continue;
    }
    // 1e-9 s slack: the clock accumulates dt in floating point.
    if (now_s - reference_time_s_[u] + 1e-9 < params_.switch_interval_s || held(i)) continue;
    const int free_channel = lowest_free_channel(used);
    restart();
    if (free_channel < 0) {
      ++blocked_;
      continue;
    }
    used[static_cast<std::size_t>(free_channel)] = 1;
    take(i, 0, free_channel);
  }
  return switches;
}

}  // namespace uav
