#pragma once
// Initial placement of the UAVs (internal to cosim/src): the words of `[uav] initial`, for the key table
// (scenario_keys.cpp). Scenario::initial_state() (scenario.h) places the UAVs; both are in
// initial_placement.cpp.

#include "cosim/scenario.h"

#include <string>

namespace cosim::detail {

// "random", "grid" or "explicit".
const char* placement_name(InitialPlacement::Kind kind);
// The kind `text` names; std::invalid_argument naming the three words otherwise.
InitialPlacement::Kind parse_placement(const std::string& text);

}  // namespace cosim::detail
