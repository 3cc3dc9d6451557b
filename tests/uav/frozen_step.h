#pragma once
// A frozen step for controller tests: users, UAV state, association and rates set by hand, and the
// control input the registered controller `params.control.mode` computes from them.

#include "uav/controller.h"
#include "uav/controller_registry.h"
#include "uav/swarm.h"

#include <memory>
#include <vector>

namespace uav::testing {

struct Frozen {
  Users users;
  SwarmState state;
  Association association;
  UserQos qos;
};

// The control input of the controller `params.control.mode` names, made by its registered factory as the
// swarm makes it, for the frozen state `f`.
inline ControlTerms controls_of(const Frozen& f, const SwarmParams& params = {}) {
  const std::unique_ptr<Controller> controller = make_controller(params, f.state.size());
  const ControlView view{0.0, 0.0, f.users, f.state, f.association, f.qos, params.fleet, params.dynamics, params.radio, 1};
  ControlTerms terms;
  terms.reset(f.state.size());
  std::vector<ChannelSwitch> switches;
  controller->choose_channels(view, switches);
  controller->control(view, terms);
  return terms;
}

inline Frozen no_users(SwarmState state) {
  Frozen f;
  f.state = std::move(state);
  f.association.candidates.assign(static_cast<std::size_t>(f.state.size()), 0);
  f.association.served.assign(static_cast<std::size_t>(f.state.size()), 0);
  return f;
}

}  // namespace uav::testing
