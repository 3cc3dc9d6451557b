/// @file scenario.cpp
/// load_scenario: the file and its --set overrides read through the key table (scenario/scenario_keys.h,
/// scenario/overrides.h, scenario/crowd_keys.h), then the checks across keys; and Scenario::resolved().
/// Scenario::initial_state() is in scenario/initial_placement.cpp.

#include "cosim/scenario.h"

#include "uav/controller_registry.h"

#include "cosim/static_source.h"
#include "scenario/crowd_keys.h"
#include "scenario/overrides.h"
#include "scenario/scenario_keys.h"
#include "toml_where.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace cosim {
namespace {

using nlohmann::json;
using detail::Binding;
using detail::bindings;
using detail::crowd_leaves;
using detail::fail_at;
using detail::find_binding;
using detail::known_keys_of;
using detail::read_integer;
using detail::read_real;
using detail::where_of;

std::vector<uav::FailureEvent> read_failures(const toml::node& node, const std::filesystem::path& file) {
  const toml::array* array = node.as_array();
  if (!array) fail_at(where_of(file, node), "failures", "", "must be an array of tables: write [[failures]] entries");
  std::vector<uav::FailureEvent> events;
  for (const toml::node& entry : *array) {
    const toml::table* table = entry.as_table();
    const std::string w = where_of(file, entry);
    if (!table) fail_at(w, "failures", "", "entries must be tables with time_s and fraction or uav_ids");
    uav::FailureEvent event;
    bool has_time = false, has_fraction = false, has_ids = false;
    for (const auto& [key, value] : *table) {
      const std::string k(key.str());
      const std::string vw = where_of(file, value);
      if (k == "time_s") {
        event.time_s = read_real(value, vw, "failures", k);
        has_time = true;
      } else if (k == "fraction") {
        event.fraction = read_real(value, vw, "failures", k);
        has_fraction = true;
      } else if (k == "uav_ids") {
        const toml::array* ids = value.as_array();
        if (!ids) fail_at(vw, "failures", k, "must be an array of UAV indices");
        for (const toml::node& id : *ids) event.uav_ids.push_back(static_cast<int>(read_integer(id, vw, "failures", k)));
        has_ids = true;
        if (event.uav_ids.empty()) fail_at(vw, "failures", k, "must name at least one UAV");
      } else {
        fail_at(vw, "failures", k, "is not a known key (known: time_s, fraction, uav_ids)");
      }
    }
    if (!has_time) fail_at(w, "failures", "time_s", "is missing");
    if (has_fraction == has_ids) fail_at(w, "failures", "", "needs exactly one of fraction and uav_ids");
    events.push_back(std::move(event));
  }
  return events;
}

// lo < v <= hi checks on the cosim-level keys (the model's own keys are checked by uav::*::validate).
void check(bool ok, const std::string& file, const std::string& section, const std::string& key,
           const std::string& rule, const std::map<std::string, std::string>& where) {
  if (ok) return;
  const auto it = where.find(section + "." + key);
  throw ScenarioError((it != where.end() ? it->second : file) + ": [" + section + "] " + key + " " + rule);
}

}  // namespace

json Scenario::resolved() const {
  json out = json::object();
  for (const Binding& b : bindings()) {
    // [control.<name>] nests under control, as the file writes it: config.control.greedy.speed_mps.
    if (b.doc.section.starts_with("control."))
      out["control"][b.doc.section.substr(8)][b.doc.key] = b.write(*this);
    else
      out[b.doc.section][b.doc.key] = b.write(*this);
  }
  json events = json::array();
  for (const uav::FailureEvent& e : failures) {
    json event = {{"time_s", e.time_s}};
    if (e.uav_ids.empty()) {
      event["fraction"] = e.fraction;
    } else {
      event["uav_ids"] = e.uav_ids;
    }
    events.push_back(event);
  }
  out["failures"] = events;
  json crowd_section = json::object();
  for (const CrowdOverride& o : crowd) crowd_section[o.element][o.id][o.attribute] = o.value;
  out["crowd"] = crowd_section;
  return out;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string name = file.string();
  const toml::table root = detail::parse_toml_file<ScenarioError>(file, "scenario file");

  // The --set overrides, parsed up front: a `control.reading` among them must be known before any key.
  detail::Overrides set = detail::parse_overrides(overrides);

  Scenario s;
  s.file = file;
  // [control] reading first (the last --set of it wins over the file): it sets every model choice, which
  // the individual keys of the file and of --set then override, whatever their order.
  {
    const Binding* reading = find_binding("control", "reading");
    if (const toml::node* node = root["control"]["reading"].node()) reading->read(s, *node, where_of(file, *node));
    for (const detail::KeyOverride& o : set.keys)
      if (o.section == "control" && o.key == "reading") reading->read(s, *o.parsed.get("v"), o.where);
    uav::apply_reading(s.swarm.control.reading, s.swarm);
  }
  std::map<std::string, std::string> where;  // "section.key" -> "file:line:col"
  bool has_config = false;
  std::vector<CrowdOverride> file_crowd;
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (section == "failures") {
      s.failures = read_failures(section_node, file);
      continue;
    }
    const toml::table* table = section_node.as_table();
    if (section == "crowd") {
      if (!table) throw ScenarioError(where_of(file, section_node) + ": [crowd] must be a table of <element>.<id>.<attribute> = value");
      std::vector<std::string> path;
      crowd_leaves(*table, path, file, file_crowd);
      continue;
    }
    if (!table || known_keys_of(section).empty())
      throw ScenarioError(where_of(file, section_node) + ": [" + section +
                          "] is not a known section (known: users, sumo, run, uav, radio, qos, control, failures, crowd)");
    for (const auto& [key_name, value] : *table) {
      const std::string key(key_name.str());
      const std::string w = where_of(file, value);
      // [control.<name>]: the keys of a controller that keeps its own (controller_registry.h).
      if (section == "control" && value.is_table() && !known_keys_of("control." + key).empty()) {
        for (const auto& [inner_name, inner] : *value.as_table()) {
          const std::string inner_key(inner_name.str()), iw = where_of(file, inner);
          const Binding* inner_binding = find_binding("control." + key, inner_key);
          if (!inner_binding)
            fail_at(iw, "control." + key, inner_key, "is not a key of controller \"" + key + "\" (its keys: " +
                                                         known_keys_of("control." + key) + ")");
          inner_binding->read(s, inner, iw);
          where["control." + key + "." + inner_key] = iw;
        }
        continue;
      }
      const Binding* binding = find_binding(section, key);
      if (!binding) fail_at(w, section, key, "is not a known key (known: " + known_keys_of(section) + ")");
      binding->read(s, value, w);
      where[section + "." + key] = w;
      if (section == "sumo" && key == "config") has_config = true;
    }
  }
  for (const detail::KeyOverride& o : set.keys) {
    find_binding(o.section, o.key)->read(s, *o.parsed.get("v"), o.where);
    where[o.section + "." + o.key] = o.where;
    if (o.section == "sumo" && o.key == "config") has_config = true;
  }
  detail::apply_failure_overrides(s.failures, std::move(set.failures));
  // One per key, the file's first and then every --set in order, so the last --set wins.
  {
    std::map<std::tuple<std::string, std::string, std::string>, CrowdOverride> by_key;
    for (std::vector<CrowdOverride>* list : {&file_crowd, &set.crowd})
      for (CrowdOverride& o : *list) by_key[{o.element, o.id, o.attribute}] = std::move(o);
    for (auto& [k, o] : by_key) s.crowd.push_back(std::move(o));
  }

  // Cross-key checks, then the model's own validation with the file's names.
  // Absolute, so that the resolved configuration names the same file from any working directory.
  auto resolve_path = [&file](const std::filesystem::path& path) {
    return std::filesystem::absolute(path.is_relative() ? file.parent_path() / path : path).lexically_normal();
  };
  const bool static_users = s.users.kind == UserSource::Kind::static_file;
  const auto where_users_source = where.find("users.source");
  const std::string users_source_at = where_users_source != where.end() ? " (" + where_users_source->second + ")" : "";
  if (static_users) {
    if (has_config)
      throw ScenarioError(where.at("sumo.config") + ": [sumo] config names a SUMO configuration, but [users] source = \"static\"" +
                          users_source_at + " takes fixed users from [users] file and runs no SUMO: drop one of the two");
    if (!s.sumo.extra_args.empty())
      throw ScenarioError(where.at("sumo.extra_args") + ": [sumo] extra_args are SUMO options, but [users] source = \"static\"" +
                          users_source_at + " runs no SUMO: drop them");
    if (!s.crowd.empty())
      throw ScenarioError(s.crowd.front().where + ": " + s.crowd.front().key() +
                          " changes SUMO's route files, but [users] source = \"static\"" + users_source_at +
                          " takes fixed users from [users] file and runs no SUMO: drop the crowd keys or use source = \"sumo\"");
    if (where.count("users.file") == 0)
      throw ScenarioError(name + ": [users] file is missing (the CSV of fixed users that [users] source = \"static\" reads)");
    s.users.file = resolve_path(s.users.file);
  } else {
    if (const auto it = where.find("users.file"); it != where.end())
      throw ScenarioError(it->second + ": [users] file is read only with [users] source = \"static\" (here \"sumo\"" +
                          users_source_at + "): set source = \"static\" or drop the file");
    if (!has_config) throw ScenarioError(name + ": [sumo] config is missing (the .sumocfg to run)");
    s.sumo.config = resolve_path(s.sumo.config);
    if (const auto arg = sets_input_files(s.sumo.extra_args); arg && !s.crowd.empty())
      throw ScenarioError(where.at("sumo.extra_args") + ": [sumo] extra_args sets SUMO's input files (" + *arg + "), but " +
                          s.crowd.front().key() + " (" + s.crowd.front().where +
                          ") edits the files of [sumo] config: list the files in the .sumocfg instead");
  }
  check(s.sumo.step_length_s > 0.0 && s.sumo.step_length_s <= 10.0, name, "sumo", "step_length_s", "must be in (0, 10]", where);
  // SUMO keeps time in whole milliseconds, and so do static users (they share SUMO's clock).
  check(std::abs(s.sumo.step_length_s * 1000.0 - std::round(s.sumo.step_length_s * 1000.0)) < 1e-6, name, "sumo",
        "step_length_s", "must be a whole number of milliseconds (SUMO's time resolution)", where);
  check(s.sumo.seed < (1ULL << 31), name, "sumo", "seed", "must be in [0, 2^31)", where);
  check(std::isfinite(s.run.duration_s) && s.run.duration_s > 0.0 && s.run.duration_s <= 1e7, name, "run", "duration_s",
        "must be in (0, 1e7]", where);
  const double warmup_steps = s.run.warmup_s / s.sumo.step_length_s;
  check(std::isfinite(warmup_steps) && warmup_steps >= 0.0 && s.run.warmup_s <= 1e7 &&
            std::abs(warmup_steps - std::round(warmup_steps)) < 1e-6,
        name, "run", "warmup_s", "must be in [0, 1e7] and a whole number of SUMO steps", where);
  check(s.run.swarm_substeps >= 1 && s.run.swarm_substeps <= 1000, name, "run", "swarm_substeps", "must be in [1, 1000]", where);
  check(std::isfinite(s.run.converged_window_frac) && s.run.converged_window_frac > 0.0 && s.run.converged_window_frac <= 1.0,
        name, "run", "converged_window_frac", "must be in (0, 1]", where);
  const double every_steps = s.run.record_users_every_s / s.sumo.step_length_s;
  check(std::isfinite(every_steps) && every_steps >= 0.0 && std::abs(every_steps - std::round(every_steps)) < 1e-6, name,
        "run", "record_users_every_s", "must be 0 or a whole number of SUMO steps (sumo.step_length_s)", where);
  check(s.uav_count >= 1 && s.uav_count <= 100000, name, "uav", "count", "must be in [1, 100000]", where);
  check(s.qos.premium_target_mbps > 0.0 && std::isfinite(s.qos.premium_target_mbps), name, "qos", "premium_target_mbps",
        "must be > 0", where);
  check(s.qos.regular_target_mbps > 0.0 && std::isfinite(s.qos.regular_target_mbps), name, "qos", "regular_target_mbps",
        "must be > 0", where);
  const auto& box = s.initial.box_m;
  if (s.initial.kind != InitialPlacement::Kind::explicit_positions)
    check(std::all_of(box.begin(), box.end(), [](double v) { return std::isfinite(v); }) && box[0] <= box[2] && box[1] <= box[3],
          name, "uav", "initial_box_m", "must be finite with xmin <= xmax and ymin <= ymax", where);
  else
    check(static_cast<int>(s.initial.positions_m.size()) == s.uav_count, name, "uav", "initial_positions_m",
          "must have one [x, y] per UAV (uav.count = " + std::to_string(s.uav_count) + ")", where);
  try {
    s.swarm.validate();
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    const std::string key = message.substr(0, message.find(' '));
    const auto it = where.find(key);
    throw ScenarioError((it != where.end() ? it->second : name + " (default value)") + ": " + message);
  }
  if (!s.run.failures_enabled) s.failures.clear();
  uav::SwarmState probe = s.initial_state();
  try {
    probe.validate(s.swarm.radio.channels);
    uav::FailureSchedule schedule(s.failures, s.uav_count, s.sumo.seed);
    // Fire the whole schedule on a copy: a run whose failures leave no UAV has nothing to study.
    uav::mark_failed(schedule.fire_due(std::numeric_limits<double>::infinity(), probe), probe);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(name + ": " + e.what());
  }
  if (probe.alive_count() == 0)
    throw ScenarioError(name + ": [[failures]] fail all " + std::to_string(s.uav_count) +
                        " UAVs: nothing would be left to serve the crowd");
  if (static_users) {
    // Read and checked now, before a run writes anything; the source reads it again when it opens.
    try {
      (void)read_static_users(s.users.file);
    } catch (const StaticUsersError& e) {
      throw ScenarioError(std::string(e.what()) + " ([users] file at " + where.at("users.file") + ")");
    }
  }
  if (!s.crowd.empty()) {
    // Read and applied now, in memory, so that a key that does not apply stops a run before it writes
    // anything; the run applies them again when it writes the files (prepare_crowd_files).
    try {
      s.crowd_changes = plan_crowd_overrides(s.sumo.config, s.crowd);
    } catch (const CrowdOverrideError& e) {
      throw ScenarioError(e.what());
    }
  }
  // The selected controller's own checks beyond its keys' declarations (a Python module that must import
  // and define its class): refused now, before a run writes anything.
  if (const uav::ControllerInfo* info = uav::find_controller(s.swarm.control.mode); info && info->check) {
    try {
      info->check(uav::setup_for(*info, s.swarm, s.uav_count));
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(name + ": " + e.what());
    }
  }
  return s;
}

}  // namespace cosim
