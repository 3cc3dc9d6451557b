#pragma once
// The --set overrides of a scenario (internal to cosim/src): "section.key=value" strings parsed before the
// file is read (a `control.reading` among them must be known before any key), sorted into table keys,
// crowd keys and [[failures]] fields; and the failures.<N>.<field> overrides applied to the file's events.
// is_failures_key (scenario.h) is their key shape, shared with the sweep planner.

#include "cosim/route_overrides.h"
#include "uav/failures.h"

#include <toml++/toml.h>

#include <cstddef>
#include <string>
#include <vector>

namespace cosim::detail {

// `--set section.key=value` of a key of the table (scenario_keys.h).
struct KeyOverride {
  std::string section, key, where;
  toml::table parsed;  // { v = value }
};

// `--set failures.<N>.<field>=value`: a field of the N-th [[failures]] event of the file (from 0), or of
// a new event when N is the number of events before it.
struct FailureOverride {
  std::size_t index = 0;
  std::string field, where;
  toml::table parsed;  // { v = value }
};

// The --set strings of one load, each kind in the order given.
struct Overrides {
  std::vector<KeyOverride> keys;
  std::vector<CrowdOverride> crowd;
  std::vector<FailureOverride> failures;
};

// Parses "section.key=value" strings (value in TOML syntax; a bare word is a string), checking that the
// key exists, without a Scenario: ScenarioError "--set STRING: …" for a malformed string or an unknown key.
Overrides parse_overrides(const std::vector<std::string>& overrides);

// Applies the overrides in index order: a field of an existing event replaces it (fraction and uav_ids
// replace each other); the next index after the last event starts a new one, which must get time_s and
// exactly one of fraction and uav_ids.
void apply_failure_overrides(std::vector<uav::FailureEvent>& events, std::vector<FailureOverride> overrides);

}  // namespace cosim::detail
