#include "uav/swarm.h"

#include "check.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace uav {

void SwarmParams::validate() const {
  fleet.validate();
  dynamics.validate();
  radio.validate();
  control.validate();
  channel_switching.validate();
  if (control.lattice_range_m > 0.0 && control.lattice_range_m <= fleet.min_separation_m)
    detail::fail_param("control.lattice_range_m", control.lattice_range_m,
                       "must be 0 (the communication range) or > uav.min_separation_m = " +
                           std::to_string(fleet.min_separation_m));
  if (threads < 0 || threads > 256) detail::fail_param("run.threads", threads, "must be an integer in [0, 256]");
}

void apply_reading(Reading reading, SwarmParams& params) {
  ControlParams& c = params.control;
  ChannelSwitchParams& cs = params.channel_switching;
  const ControlParams paper_control;
  const ChannelSwitchParams paper_switching;
  c.reading = reading;
  c.attraction = paper_control.attraction;
  c.repulsion = paper_control.repulsion;
  c.repulsion_set = paper_control.repulsion_set;
  c.over_capacity = paper_control.over_capacity;
  c.user_terms = paper_control.user_terms;
  c.user_gradient = paper_control.user_gradient;
  c.attract_unserved = paper_control.attract_unserved;
  c.velocity_damping_per_s = paper_control.velocity_damping_per_s;
  c.separation_barrier_mps2 = paper_control.separation_barrier_mps2;
  c.lattice_range_m = paper_control.lattice_range_m;
  c.seek_speed_mps = paper_control.seek_speed_mps;
  cs.clock = paper_switching.clock;
  cs.release_idle_channels = paper_switching.release_idle_channels;
  params.fleet.overflow_to_next_uav = FleetParams{}.overflow_to_next_uav;
  if (reading == Reading::paper) return;
  // robust: each departure's reason and measured effect is in docs/model.md ("The robust reading").
  // robust keeps the paper's repulsion weight, σ_ε, Algorithm 1's per-user clock and attracts only
  // connected users (attract_unserved measured no effect once seek and overflow are on).
  c.attraction = AttractionWeight::constant;
  c.repulsion_set = RepulsionSet::co_channel;
  c.over_capacity = OverCapacityReading::neighbour_text;
  c.user_terms = UserTermWeighting::mean;
  c.velocity_damping_per_s = 1.0;
  c.separation_barrier_mps2 = 5.0;
  c.lattice_range_m = 120.0;
  c.seek_speed_mps = 12.0;
  cs.release_idle_channels = true;
  params.fleet.overflow_to_next_uav = true;
}

StageTimes& StageTimes::operator+=(const StageTimes& other) {
  associate_s += other.associate_s;
  rates_s += other.rates_s;
  channel_switching_s += other.channel_switching_s;
  control_s += other.control_s;
  integrate_s += other.integrate_s;
  return *this;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

SwarmParams validated(SwarmParams params) {
  params.validate();
  return params;
}

}  // namespace

Swarm::Swarm(SwarmParams params, SwarmState initial)
    : params_(validated(std::move(params))),
      state_(std::move(initial)),
      power_(params_.radio, params_.fleet.altitude_m),
      switcher_(state_.size(), params_.channel_switching) {
  state_.validate(params_.radio.channels);
}

void Swarm::evaluate(const Users& users, double now_s, double users_time_s) {
  if (!std::isfinite(now_s) || !std::isfinite(users_time_s))
    throw std::invalid_argument("Swarm::evaluate: times must be finite");
  last_times_ = {};
  auto start = Clock::now();
  associate(users, state_, params_.fleet, association_, params_.threads);
  last_times_.associate_s = seconds_since(start);

  start = Clock::now();
  compute_rates(users, state_, association_, params_.radio, power_, qos_, params_.threads);
  last_times_.rates_s = seconds_since(start);

  start = Clock::now();
  last_switches_.clear();
  // Decided now from the QoS at t, applied in advance(): the state at t stays the one the rates were
  // computed from (outputs recorded between the two calls agree with themselves).
  if (params_.control.mode == ControlMode::qos)
    last_switches_ = switcher_.decide(now_s, users, association_, qos_, params_.radio.channels, state_);
  if (params_.control.mode == ControlMode::kmeans) replan_if_due(users, now_s);
  last_times_.channel_switching_s = seconds_since(start);

  // The crowd's velocity (γ reference of flocking) from the centroid's motion between crowd updates.
  if (users.size() > 0 && !(last_centroid_m_ && users_time_s <= last_centroid_time_s_)) {
    const Eigen::Vector2d centroid = users.positions_m.rowwise().mean();
    if (last_centroid_m_) crowd_velocity_mps_ = (centroid - *last_centroid_m_) / (users_time_s - last_centroid_time_s_);
    last_centroid_m_ = centroid;
    last_centroid_time_s_ = users_time_s;
  }
  users_ = &users;
}

void Swarm::advance(double dt_s) {
  if (users_ == nullptr) throw std::logic_error("Swarm::advance: call evaluate() first");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("Swarm::advance: dt_s must be > 0");
  auto start = Clock::now();
  // Every input from the state frozen at the last evaluate(); integration only after all are known.
  compute_controls({*users_, state_, association_, qos_, crowd_velocity_mps_,
                    placement_ ? &placement_->targets_m : nullptr, params_.dynamics},
                   params_.fleet, params_.control, terms_, params_.threads);
  last_times_.control_s = seconds_since(start);

  apply_switches(last_switches_, state_);

  start = Clock::now();
  integrate(terms_.total, dt_s, params_.dynamics, state_);
  last_times_.integrate_s = seconds_since(start);
  total_times_ += last_times_;
  users_ = nullptr;
}

// The kmeans reference re-plans every replan_interval_s, and at once when UAVs have failed since the
// last plan (an operator reacts to a lost UAV); the new channels are switches like Algorithm 1's.
void Swarm::replan_if_due(const Users& users, double now_s) {
  if (users.size() == 0) return;
  const int alive = state_.alive_count();
  // 1e-9 s: times are sums of steps in floating point.
  if (placement_ && now_s < next_replan_s_ - 1e-9 && alive == placement_alive_) return;
  placement_ = plan_kmeans(users, state_, params_.fleet, params_.radio.channels);
  next_replan_s_ = now_s + params_.control.replan_interval_s;
  placement_alive_ = alive;
  for (int i = 0; i < state_.size(); ++i) {
    const int to = placement_->channels[static_cast<std::size_t>(i)];
    if (to != state_.channels[static_cast<std::size_t>(i)])
      last_switches_.push_back({i, state_.channels[static_cast<std::size_t>(i)], to, now_s});
  }
}

void Swarm::fail(const std::vector<int>& uav_ids) {
  mark_failed(uav_ids, state_);
  // A failure invalidates the association of the last evaluate().
  users_ = nullptr;
}

}  // namespace uav
