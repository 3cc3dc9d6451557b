#include "uav/swarm.h"

#include "check.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace uav {

void SwarmParams::validate() const {
  fleet.validate();
  dynamics.validate();
  radio.validate();
  control.validate();
  qos.validate();
  flocking.validate();
  kmeans.validate();
  channel_switching.validate();
  if (control.lattice_range_m > 0.0 && control.lattice_range_m <= fleet.min_separation_m)
    detail::fail_param("control.lattice_range_m", control.lattice_range_m,
                       "must be 0 (the communication range) or > uav.min_separation_m = " +
                           std::to_string(fleet.min_separation_m));
  if (control.backhaul_margin_m >= fleet.comm_range_m)
    detail::fail_param("control.backhaul_margin_m", control.backhaul_margin_m,
                       "must be < uav.comm_range_m = " + std::to_string(fleet.comm_range_m));
  if (threads < 0 || threads > 256) detail::fail_param("run.threads", threads, "must be an integer in [0, 256]");
  // The approximate interference sum needs a received power that does not grow with distance: refused
  // here, when a scenario loads, not once its run has started (the table's constructor checks it).
  if (radio.interference_tolerance > 0.0) (void)ReceivedPowerTable(radio, fleet.altitude_m);
  if (!find_controller(control.mode))
    throw std::invalid_argument("control.mode = \"" + control.mode + "\": not a known controller (known: " +
                                known_controller_names() + ")");
  // Every controller's own keys, the selected one's and any other's (a sweep mixes modes).
  for (const auto& [name, values] : control.options) {
    const ControllerInfo* info = find_controller(name);
    if (!info)
      throw std::invalid_argument("control." + name + ": not a known controller (known: " + known_controller_names() + ")");
    for (const auto& [key, value] : values) {
      const ControllerKey* declared = find_key(*info, key);
      if (!declared) {
        std::string known;
        for (const ControllerKey& k : info->keys) known += (known.empty() ? "" : ", ") + k.name;
        throw std::invalid_argument("control." + name + "." + key + ": not a key of controller \"" + name +
                                    "\" (its keys: " + (known.empty() ? "none" : known) + ")");
      }
      (void)declared->checked(value, "control." + name + "." + key);
    }
  }
}

void apply_reading(Reading reading, SwarmParams& params) {
  ControlParams& c = params.control;
  QosParams& q = params.qos;
  ChannelSwitchParams& cs = params.channel_switching;
  const ControlParams paper_control;
  const QosParams paper_qos;
  const ChannelSwitchParams paper_switching;
  c.reading = reading;
  c.separation_barrier_mps2 = paper_control.separation_barrier_mps2;
  c.lattice_range_m = paper_control.lattice_range_m;
  q.attraction = paper_qos.attraction;
  q.repulsion = paper_qos.repulsion;
  q.repulsion_set = paper_qos.repulsion_set;
  q.over_capacity = paper_qos.over_capacity;
  q.user_terms = paper_qos.user_terms;
  q.user_gradient = paper_qos.user_gradient;
  q.attract_unserved = paper_qos.attract_unserved;
  q.velocity_damping_per_s = paper_qos.velocity_damping_per_s;
  q.seek_speed_mps = paper_qos.seek_speed_mps;
  cs.clock = paper_switching.clock;
  cs.reach_horizon_s = paper_switching.reach_horizon_s;
  cs.keep_regular_coverage = paper_switching.keep_regular_coverage;
  cs.release_idle_channels = paper_switching.release_idle_channels;
  params.fleet.overflow_to_next_uav = FleetParams{}.overflow_to_next_uav;
  c.anticipation_s = paper_control.anticipation_s;
  c.anticipation_predictor = paper_control.anticipation_predictor;
  c.hard_separation = paper_control.hard_separation;
  c.keep_backhaul = paper_control.keep_backhaul;
  c.backhaul_margin_m = paper_control.backhaul_margin_m;
  if (reading == Reading::paper) return;
  // robust: each departure's reason and measured effect is in docs/model.md ("The robust reading").
  // robust keeps the paper's repulsion weight, σ_ε, Algorithm 1's per-user clock and attracts only
  // connected users (attract_unserved measured no effect once seek and overflow are on).
  q.attraction = AttractionWeight::constant;
  q.repulsion_set = RepulsionSet::co_channel;
  q.over_capacity = OverCapacityReading::neighbour_text;
  q.user_terms = UserTermWeighting::mean;
  q.velocity_damping_per_s = 1.0;
  c.separation_barrier_mps2 = 5.0;
  c.lattice_range_m = 120.0;
  q.seek_speed_mps = 12.0;
  cs.release_idle_channels = true;
  cs.reach_horizon_s = 30.0;
  cs.keep_regular_coverage = true;
  params.fleet.overflow_to_next_uav = true;
  if (reading == Reading::proactive) {
    // proactive: robust, its user terms evaluated where each user will be (docs/model.md, "Anticipation").
    c.anticipation_s = 5.0;
    c.anticipation_predictor = AnticipationPredictor::plan;
  }
  if (reading == Reading::constrained) {
    // constrained: robust, holding d and the backhaul as hard constraints (docs/model.md, "The
    // constrained reading"). The filter wraps whatever controller the mode names.
    c.hard_separation = true;
    c.keep_backhaul = true;
  }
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

Swarm::Swarm(SwarmParams params, SwarmState initial) : Swarm(std::move(params), std::move(initial), nullptr) {}

Swarm::Swarm(SwarmParams params, SwarmState initial, std::unique_ptr<Controller> controller)
    : params_(validated(std::move(params))),
      state_(std::move(initial)),
      power_(params_.radio, params_.fleet.altitude_m),
      controller_(controller ? std::move(controller) : make_controller(params_, state_.size())) {
  state_.validate(params_.radio.channels);
}

ControlView Swarm::view() const {
  return {now_s_, users_time_s_, *users_, state_, association_, qos_, params_.fleet, params_.dynamics,
          params_.radio, params_.threads, &power_};
}

void Swarm::evaluate(const Users& users, double now_s, double users_time_s) {
  if (!std::isfinite(now_s) || !std::isfinite(users_time_s))
    throw std::invalid_argument("Swarm::evaluate: times must be finite");
  // A prediction, when there is one, is a column per user (API misuse otherwise: the caller fills it).
  if (users.predicted_positions_m.cols() != 0 && users.predicted_positions_m.cols() != users.positions_m.cols())
    throw std::invalid_argument("Swarm::evaluate: users.predicted_positions_m has " +
                                std::to_string(users.predicted_positions_m.cols()) + " columns for " +
                                std::to_string(users.size()) + " users (empty or one per user)");
  if (!users.predicted_positions_m.allFinite())
    throw std::invalid_argument("Swarm::evaluate: users.predicted_positions_m holds a non-finite position");
  last_times_ = {};
  auto start = Clock::now();
  associate(users, state_, params_.fleet, association_, params_.threads);
  last_times_.associate_s = seconds_since(start);

  start = Clock::now();
  compute_rates(users, state_, association_, params_.radio, power_, qos_, params_.threads, &approximate_);
  last_times_.rates_s = seconds_since(start);

  users_ = &users;
  now_s_ = now_s;
  users_time_s_ = users_time_s;
  start = Clock::now();
  last_switches_.clear();
  // Decided now from the QoS at t, applied in advance(): the state at t stays the one the rates were
  // computed from (outputs recorded between the two calls agree with themselves).
  controller_->choose_channels(view(), last_switches_);
  check_switches();
  last_times_.channel_switching_s = seconds_since(start);
}

// A controller is someone else's code: what it hands back is checked always, not only in debug builds.
void Swarm::check_switches() const {
  for (const ChannelSwitch& cs : last_switches_) {
    if (cs.uav < 0 || cs.uav >= state_.size())
      throw std::runtime_error("controller \"" + params_.control.mode + "\" asked to switch UAV " +
                               std::to_string(cs.uav) + ", which does not exist (UAVs 0-" +
                               std::to_string(state_.size() - 1) + ")");
    if (!state_.alive[static_cast<std::size_t>(cs.uav)])
      throw std::runtime_error("controller \"" + params_.control.mode + "\" asked to switch UAV " +
                               std::to_string(cs.uav) + ", which has failed");
    if (cs.to_channel < 0 || cs.to_channel >= params_.radio.channels)
      throw std::runtime_error("controller \"" + params_.control.mode + "\" asked to switch UAV " +
                               std::to_string(cs.uav) + " to channel " + std::to_string(cs.to_channel) +
                               ", outside [0, radio.channels = " + std::to_string(params_.radio.channels) + ")");
  }
}

void Swarm::advance(double dt_s) {
  if (users_ == nullptr) throw std::logic_error("Swarm::advance: call evaluate() first");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("Swarm::advance: dt_s must be > 0");
  auto start = Clock::now();
  // Every input from the state frozen at the last evaluate(); integration only after all are known.
  const int m = state_.size();
  terms_.reset(m);
  ControlView control_view = view();
  control_view.step_s = dt_s;
  controller_->control(control_view, terms_);
  if (terms_.total.rows() != 2 || terms_.total.cols() != m)
    throw std::runtime_error("controller \"" + params_.control.mode + "\" returned a control input of " +
                             std::to_string(terms_.total.rows()) + " x " + std::to_string(terms_.total.cols()) +
                             ", not 2 x " + std::to_string(m) + " (one column per UAV)");
  for (int i = 0; i < m; ++i) {
    if (!state_.alive[static_cast<std::size_t>(i)]) {
      terms_.total.col(i).setZero();
      continue;
    }
    if (!terms_.total.col(i).allFinite())
      throw std::runtime_error("controller \"" + params_.control.mode + "\" returned a non-finite control input for UAV " +
                               std::to_string(i) + " at t = " + std::to_string(now_s_) + " s");
  }
  last_times_.control_s = seconds_since(start);

  apply_switches(last_switches_, state_);

  start = Clock::now();
  integrate(terms_.total, dt_s, params_.dynamics, state_);
  last_times_.integrate_s = seconds_since(start);
  total_times_ += last_times_;
  users_ = nullptr;
}

void Swarm::fail(const std::vector<int>& uav_ids) {
  mark_failed(uav_ids, state_);
  // A failure invalidates the association of the last evaluate().
  users_ = nullptr;
}

}  // namespace uav
