// The --set overrides of a scenario and the failures.<N>.<field> ones (overrides.h).

#include "scenario/overrides.h"

#include "cosim/scenario.h"
#include "scenario/crowd_keys.h"
#include "scenario/scenario_keys.h"
#include "toml_where.h"

#include <algorithm>
#include <string>
#include <tuple>

namespace cosim {
namespace detail {
namespace {

FailureOverride parse_failure_override(const std::string& key, const std::string& value, const std::string& where) {
  if (!is_failures_key("failures." + key))
    throw ScenarioError(where + ": expected failures.<N>.<field>=value, N the event's index in the file (from 0), field " +
                        "time_s, fraction or uav_ids (e.g. failures.0.time_s=150)");
  const auto dot = key.find('.');
  FailureOverride o{static_cast<std::size_t>(std::stoul(key.substr(0, dot))), key.substr(dot + 1), where, {}};
  try {
    o.parsed = detail::parse_toml_text("v = " + value);
  } catch (const toml::parse_error&) {
    throw ScenarioError(where + ": [failures] " + o.field + " must be a number" +
                        (o.field == "uav_ids" ? std::string(" array, e.g. [0, 3]") : std::string()));
  }
  return o;
}

}  // namespace

Overrides parse_overrides(const std::vector<std::string>& overrides) {
  Overrides out;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const auto dot = o.find('.');
    KeyOverride parsed{"", "", "--set " + o, {}};
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw ScenarioError(parsed.where + (o.starts_with("crowd.") ? ": expected crowd.<element>.<id>.<attribute>=value"
                                                                  : ": expected section.key=value"));
    parsed.section = o.substr(0, dot);
    parsed.key = o.substr(dot + 1, eq - dot - 1);
    const std::string value = o.substr(eq + 1);
    if (parsed.section == "crowd") {
      try {
        parsed.parsed = detail::parse_toml_text("v = " + value);
      } catch (const toml::parse_error&) {
        parsed.parsed = toml::table{{"v", value}};
      }
      std::vector<std::string> parts;
      const std::size_t first = parsed.key.find('.'), last = parsed.key.rfind('.');
      if (first != std::string::npos && last != first)
        parts = {parsed.key.substr(0, first), parsed.key.substr(first + 1, last - first - 1), parsed.key.substr(last + 1)};
      else
        parts = {parsed.key};
      CrowdOverride c = crowd_key(parts, parsed.where);
      c.value = crowd_value_text(*parsed.parsed.get("v"), parsed.where, c.key());
      out.crowd.push_back(std::move(c));
      continue;
    }
    if (parsed.section == "failures") {
      out.failures.push_back(parse_failure_override(parsed.key, value, parsed.where));
      continue;
    }
    std::tie(parsed.section, parsed.key) = split_scenario_key(parsed.section + "." + parsed.key);
    if (!find_binding(parsed.section, parsed.key))
      throw ScenarioError(parsed.where + ": [" + parsed.section + "] " + parsed.key + " is not a known key" +
                          (known_keys_of(parsed.section).empty() ? std::string(" (no such section)")
                                                                 : " (known: " + known_keys_of(parsed.section) + ")"));
    try {
      parsed.parsed = detail::parse_toml_text("v = " + value);
    } catch (const toml::parse_error&) {
      parsed.parsed = toml::table{{"v", value}};  // a bare word: the string itself
    }
    out.keys.push_back(std::move(parsed));
  }
  return out;
}

void apply_failure_overrides(std::vector<uav::FailureEvent>& events, std::vector<FailureOverride> overrides) {
  std::stable_sort(overrides.begin(), overrides.end(),
                   [](const FailureOverride& a, const FailureOverride& b) { return a.index < b.index; });
  for (std::size_t i = 0; i < overrides.size();) {
    const std::size_t index = overrides[i].index;
    if (index > events.size())
      throw ScenarioError(overrides[i].where + ": the scenario has " + std::to_string(events.size()) +
                          " [[failures]] event(s) here; a new one is failures." + std::to_string(events.size()));
    const bool added = index == events.size();
    if (added) events.emplace_back();
    uav::FailureEvent& event = events[index];
    bool has_time = !added, has_fraction = !added && event.uav_ids.empty(), has_ids = !added && !event.uav_ids.empty();
    const std::string first_where = overrides[i].where;
    for (; i < overrides.size() && overrides[i].index == index; ++i) {
      const FailureOverride& o = overrides[i];
      const toml::node& v = *o.parsed.get("v");
      if (o.field == "time_s") {
        event.time_s = read_real(v, o.where, "failures", o.field);
        has_time = true;
      } else if (o.field == "fraction") {
        event.fraction = read_real(v, o.where, "failures", o.field);
        event.uav_ids.clear();
        has_fraction = true;
        has_ids = false;
      } else {
        const toml::array* ids = v.as_array();
        if (!ids || ids->empty()) fail_at(o.where, "failures", o.field, "must be a non-empty array of UAV indices");
        event.uav_ids.clear();
        for (const toml::node& id : *ids)
          event.uav_ids.push_back(static_cast<int>(read_integer(id, o.where, "failures", o.field)));
        event.fraction = 0.0;
        has_ids = true;
        has_fraction = false;
      }
    }
    if (!has_time) fail_at(first_where, "failures", "time_s", "is missing for the new event failures." + std::to_string(index));
    if (has_fraction == has_ids)
      fail_at(first_where, "failures", "", "failures." + std::to_string(index) + " needs exactly one of fraction and uav_ids");
  }
}

}  // namespace detail

std::pair<std::string, std::string> split_scenario_key(const std::string& dotted) {
  const auto dot = dotted.find('.');
  if (dot == std::string::npos) return {"", dotted};
  std::string section = dotted.substr(0, dot), key = dotted.substr(dot + 1);
  // control.<name>.<key>: a key of a controller that keeps its keys in [control.<name>].
  if (section == "control" && key.find('.') != std::string::npos) {
    const auto last = key.rfind('.');
    section = "control." + key.substr(0, last);
    key = key.substr(last + 1);
  }
  return {section, key};
}

bool is_failures_key(const std::string& key) {
  if (key.rfind("failures.", 0) != 0) return false;
  const std::string rest = key.substr(9);
  const auto dot = rest.find('.');
  if (dot == std::string::npos) return false;
  const std::string index = rest.substr(0, dot), field = rest.substr(dot + 1);
  return !index.empty() && index.size() <= 6 &&
         std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
         (field == "time_s" || field == "fraction" || field == "uav_ids");
}

}  // namespace cosim
