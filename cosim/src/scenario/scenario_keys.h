#pragma once
// The key table of scenario files (internal to cosim/src): every [section] key with how it is read into a
// Scenario, how it is written back (Scenario::resolved, the defaults of scenario_keys()) and its
// documentation. One table, so that a key cannot be read without also being documented and resolved.
// The loader (scenario.cpp) and the --set parser (overrides.cpp) look keys up here; [[failures]] and
// [crowd] are no table keys (their shapes are read by scenario.cpp, overrides.cpp and crowd_keys.cpp).

#include "cosim/scenario.h"

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace cosim::detail {

// Throws ScenarioError "WHERE: [SECTION] KEY WHAT", the form of every per-key message.
[[noreturn]] void fail_at(const std::string& where, const std::string& section, const std::string& key,
                          const std::string& what);

// A number (an integer reads as a real too); else fail_at "must be a number".
double read_real(const toml::node& node, const std::string& where, const std::string& section, const std::string& key);
// An integer; else fail_at "must be an integer".
std::int64_t read_integer(const toml::node& node, const std::string& where, const std::string& section,
                          const std::string& key);

// One key: how to read it into a Scenario and how to write it back for the resolved configuration.
struct Binding {
  ScenarioKey doc;
  std::function<void(Scenario&, const toml::node&, const std::string& where)> read;
  std::function<nlohmann::json(const Scenario&)> write;
};

// Every key, in documentation order.
const std::vector<Binding>& bindings();
// The key `section`.`key`, or nullptr when there is none.
const Binding* find_binding(const std::string& section, const std::string& key);
// The keys of `section`, comma separated, for messages; "" for a section with none (no such section).
std::string known_keys_of(const std::string& section);

}  // namespace cosim::detail
