#include "cosim/scenario.h"

#include "cosim/static_source.h"
#include "toml_where.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include "uav/controller_registry.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

namespace cosim {
namespace {

using nlohmann::json;
using detail::where_of;

[[noreturn]] void fail_at(const std::string& where, const std::string& section, const std::string& key,
                          const std::string& what) {
  throw ScenarioError(where + ": [" + section + "] " + key + " " + what);
}

double read_real(const toml::node& node, const std::string& where, const std::string& section, const std::string& key) {
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_integer()) return static_cast<double>(v->get());
  fail_at(where, section, key, "must be a number");
}

std::int64_t read_integer(const toml::node& node, const std::string& where, const std::string& section,
                          const std::string& key) {
  if (auto v = node.as_integer()) return v->get();
  fail_at(where, section, key, "must be an integer");
}

std::string read_text(const toml::node& node, const std::string& where, const std::string& section,
                      const std::string& key) {
  if (auto v = node.as_string()) return v->get();
  fail_at(where, section, key, "must be a string");
}

bool read_bool(const toml::node& node, const std::string& where, const std::string& section, const std::string& key) {
  if (auto v = node.as_boolean()) return v->get();
  fail_at(where, section, key, "must be true or false");
}

std::vector<double> read_reals(const toml::node& node, const std::string& where, const std::string& section,
                               const std::string& key) {
  const toml::array* array = node.as_array();
  if (!array) fail_at(where, section, key, "must be an array of numbers");
  std::vector<double> values;
  for (const toml::node& element : *array) values.push_back(read_real(element, where, section, key));
  return values;
}

// One key: how to read it into a Scenario and how to write it back for the resolved configuration.
struct Binding {
  ScenarioKey doc;
  std::function<void(Scenario&, const toml::node&, const std::string& where)> read;
  std::function<json(const Scenario&)> write;
};

template <class Field>
Binding real(const char* section, const char* key, const char* unit, const char* description, Field field) {
  return {{section, key, unit, "", description},
          [=](Scenario& s, const toml::node& n, const std::string& w) { field(s) = read_real(n, w, section, key); },
          [=](const Scenario& s) { return json(field(const_cast<Scenario&>(s))); }};
}

template <class Field>
Binding integer(const char* section, const char* key, const char* unit, const char* description, Field field) {
  return {{section, key, unit, "", description},
          [=](Scenario& s, const toml::node& n, const std::string& w) {
            const std::int64_t v = read_integer(n, w, section, key);
            using T = std::remove_reference_t<decltype(field(s))>;
            if (v < 0 && std::is_unsigned_v<T>) fail_at(w, section, key, "must be >= 0");
            if (v > static_cast<std::int64_t>(std::numeric_limits<int>::max()) && !std::is_same_v<T, std::uint64_t>)
              fail_at(w, section, key, "is too large");
            field(s) = static_cast<T>(v);
          },
          [=](const Scenario& s) { return json(field(const_cast<Scenario&>(s))); }};
}

template <class Field>
Binding flag(const char* section, const char* key, const char* description, Field field) {
  return {{section, key, "-", "", description},
          [=](Scenario& s, const toml::node& n, const std::string& w) { field(s) = read_bool(n, w, section, key); },
          [=](const Scenario& s) { return json(field(const_cast<Scenario&>(s))); }};
}

// A string key with a fixed set of words, parsed by the library's own parser.
template <class Field, class Parse, class Print>
Binding choice(const char* section, const char* key, const char* description, Field field, Parse parse, Print print) {
  return {{section, key, "-", "", description},
          [=](Scenario& s, const toml::node& n, const std::string& w) {
            const std::string text = read_text(n, w, section, key);
            try {
              field(s) = parse(text);
            } catch (const std::invalid_argument& e) {
              throw ScenarioError(w + ": " + e.what());
            }
          },
          [=](const Scenario& s) { return json(print(field(const_cast<Scenario&>(s)))); }};
}

const char* placement_name(InitialPlacement::Kind kind) {
  switch (kind) {
    case InitialPlacement::Kind::random: return "random";
    case InitialPlacement::Kind::grid: return "grid";
    case InitialPlacement::Kind::explicit_positions: return "explicit";
  }
  return "?";
}

InitialPlacement::Kind parse_placement(const std::string& text) {
  if (text == "random") return InitialPlacement::Kind::random;
  if (text == "grid") return InitialPlacement::Kind::grid;
  if (text == "explicit") return InitialPlacement::Kind::explicit_positions;
  throw std::invalid_argument("[uav] initial = \"" + text + "\": must be \"random\", \"grid\" or \"explicit\"");
}

const char* user_source_name(UserSource::Kind kind) {
  switch (kind) {
    case UserSource::Kind::sumo: return "sumo";
    case UserSource::Kind::static_file: return "static";
  }
  return "?";
}

UserSource::Kind parse_user_source(const std::string& text) {
  if (text == "sumo") return UserSource::Kind::sumo;
  if (text == "static") return UserSource::Kind::static_file;
  throw std::invalid_argument("[users] source = \"" + text +
                              "\": must be \"sumo\" (the persons of [sumo] config) or \"static\" (the fixed users of [users] file)");
}

// A controller's key: a built-in one's, flat in [control] and bound to its field of the swarm's
// parameters; any other's, under [control.<name>] and kept in ControlParams::options. The value is read
// by the key's declared type and checked against its range and choices.
uav::OptionValue option_value(const toml::node& n, const uav::ControllerKey& key, const Scenario& s,
                              const std::string& w, const std::string& section) {
  switch (key.type) {
    case uav::KeyType::real: return read_real(n, w, section, key.name);
    case uav::KeyType::integer: return read_integer(n, w, section, key.name);
    case uav::KeyType::boolean: return read_bool(n, w, section, key.name);
    case uav::KeyType::text: return read_text(n, w, section, key.name);
    case uav::KeyType::path: {
      // Relative to the scenario file's folder, as every path of a scenario.
      const std::filesystem::path path = read_text(n, w, section, key.name);
      return std::filesystem::absolute(path.is_relative() ? s.file.parent_path() / path : path).lexically_normal().string();
    }
    case uav::KeyType::table: {
      const toml::table* table = n.as_table();
      if (!table) fail_at(w, section, key.name, "must be a table");
      std::ostringstream text;
      text << toml::json_formatter{*table};
      return text.str();
    }
  }
  fail_at(w, section, key.name, "has a type this version cannot read");
}

json option_json(const uav::OptionValue& v, uav::KeyType type) {
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (type == uav::KeyType::table) return json::parse(std::get<std::string>(v));
  return std::get<std::string>(v);
}

Binding controller_binding(const uav::ControllerInfo& info, const uav::ControllerKey& key) {
  const std::string section = info.builtin ? "control" : "control." + info.name;
  const std::string qualified = section + "." + key.name;
  ScenarioKey doc{section, key.name, key.unit, "", key.description, info.name};
  const std::string name = info.name;
  const uav::ControllerKey* k = &key;  // the registry's, which outlives every binding
  return {doc,
          [=](Scenario& s, const toml::node& n, const std::string& w) {
            try {
              const uav::OptionValue v = k->checked(option_value(n, *k, s, w, section), qualified);
              if (k->set) k->set(s.swarm, v);
              else s.swarm.control.options[name][k->name] = v;
            } catch (const std::invalid_argument& e) {
              throw ScenarioError(w + ": " + e.what());
            }
          },
          [=](const Scenario& s) {
            if (k->get) return option_json(k->get(s.swarm), k->type);
            const auto c = s.swarm.control.options.find(name);
            if (c != s.swarm.control.options.end())
              if (const auto it = c->second.find(k->name); it != c->second.end()) return option_json(it->second, k->type);
            return option_json(k->default_value, k->type);
          }};
}

const std::vector<Binding>& bindings() {
  static const std::vector<Binding> all = [] {
    std::vector<Binding> b;
    // [users]
    b.push_back(choice("users", "source",
                       "Where the users come from: \"sumo\" (the persons SUMO walks, [sumo] config) or \"static\" (fixed users read from [users] file; no SUMO runs, no [sumo] config).",
                       [](Scenario& s) -> UserSource::Kind& { return s.users.kind; }, parse_user_source, user_source_name));
    b.push_back({{"users", "file", "path", "",
                  "The CSV of fixed users (person_id, class, x_m, y_m, optional target_mbps; docs/crowds.md), relative to the scenario file. Required with source = \"static\", refused otherwise."},
                 [](Scenario& s, const toml::node& n, const std::string& w) { s.users.file = read_text(n, w, "users", "file"); },
                 [](const Scenario& s) { return json(s.users.file.string()); }});
    // [sumo]
    b.push_back({{"sumo", "config", "path", "", "The SUMO configuration (.sumocfg), relative to the scenario file. Required with [users] source = \"sumo\", refused with \"static\"."},
                 [](Scenario& s, const toml::node& n, const std::string& w) {
                   s.sumo.config = read_text(n, w, "sumo", "config");
                 },
                 [](const Scenario& s) { return json(s.sumo.config.string()); }});
    b.push_back(real("sumo", "step_length_s", "s", "SUMO step length (also the step of static users), (0, 10].",
                     [](Scenario& s) -> double& { return s.sumo.step_length_s; }));
    b.push_back(integer("sumo", "seed", "-", "SUMO's --seed and the seed of failure choices, [0, 2^31).",
                        [](Scenario& s) -> std::uint64_t& { return s.sumo.seed; }));
    b.push_back({{"sumo", "extra_args", "-", "", "Further SUMO command-line arguments, passed verbatim (array of strings); refused with [users] source = \"static\"."},
                 [](Scenario& s, const toml::node& n, const std::string& w) {
                   const toml::array* array = n.as_array();
                   if (!array) fail_at(w, "sumo", "extra_args", "must be an array of strings");
                   s.sumo.extra_args.clear();
                   for (const toml::node& e : *array) s.sumo.extra_args.push_back(read_text(e, w, "sumo", "extra_args"));
                 },
                 [](const Scenario& s) { return json(s.sumo.extra_args); }});
    // [run]
    b.push_back(real("run", "warmup_s", "s",
                     "SUMO runs alone this long before the swarm starts, so a city fills with walkers; no outputs. [0, 1e7].",
                     [](Scenario& s) -> double& { return s.run.warmup_s; }));
    b.push_back(real("run", "duration_s", "s", "Simulated time of the co-simulation, counted from the swarm's start (SUMO's begin + warmup_s), (0, 1e7].",
                     [](Scenario& s) -> double& { return s.run.duration_s; }));
    b.push_back(real("run", "record_users_every_s", "s",
                     "Period of users.csv rows, a whole number of SUMO steps; 0 writes no user rows.",
                     [](Scenario& s) -> double& { return s.run.record_users_every_s; }));
    b.push_back(integer("run", "swarm_substeps", "-", "Swarm steps per SUMO step, [1, 1000].",
                        [](Scenario& s) -> int& { return s.run.swarm_substeps; }));
    b.push_back(real("run", "converged_window_frac", "-",
                     "The last fraction of the run averaged as `converged` in summary.json (the values after formation, as the paper reports them), (0, 1].",
                     [](Scenario& s) -> double& { return s.run.converged_window_frac; }));
    b.push_back(flag("run", "failures", "Apply the [[failures]] events (false: none fire, e.g. a sweep with and without failures).",
                     [](Scenario& s) -> bool& { return s.run.failures_enabled; }));
    b.push_back(integer("run", "threads", "-",
                        "Worker threads of the swarm's user loops, [0, 256], 0 = one per core; outputs do not depend on it.",
                        [](Scenario& s) -> int& { return s.swarm.threads; }));
    // [uav]
    b.push_back(integer("uav", "count", "-", "Number of UAVs m, [1, 100000].", [](Scenario& s) -> int& { return s.uav_count; }));
    b.push_back(real("uav", "altitude_m", "m", "Flight altitude H, (0, 10000].",
                     [](Scenario& s) -> double& { return s.swarm.fleet.altitude_m; }));
    b.push_back(real("uav", "min_separation_m", "m", "Desired UAV separation d of the lattice, (0, comm_range_m).",
                     [](Scenario& s) -> double& { return s.swarm.fleet.min_separation_m; }));
    b.push_back(real("uav", "comm_range_m", "m", "Communication range r (UAV–UAV and UAV–user, 3-D), (altitude_m, 1e5].",
                     [](Scenario& s) -> double& { return s.swarm.fleet.comm_range_m; }));
    b.push_back(integer("uav", "capacity", "users", "Users one UAV serves at most, N^max, [1, 1e6].",
                        [](Scenario& s) -> int& { return s.swarm.fleet.capacity; }));
    b.push_back(flag("uav", "overflow_to_next_uav",
                     "A user its full nearest UAV leaves out connects to the nearest other eligible UAV in range with room (our departure; the paper: false, the user stays unserved). Set by [control] reading.",
                     [](Scenario& s) -> bool& { return s.swarm.fleet.overflow_to_next_uav; }));
    b.push_back(real("uav", "max_speed_mps", "m/s", "Horizontal speed limit, (0, 200].",
                     [](Scenario& s) -> double& { return s.swarm.dynamics.max_speed_mps; }));
    b.push_back(real("uav", "max_accel_mps2", "m/s²", "Horizontal acceleration limit, (0, 100].",
                     [](Scenario& s) -> double& { return s.swarm.dynamics.max_accel_mps2; }));
    b.push_back(choice("uav", "initial", "Initial placement: \"random\" (uniform in initial_box_m), \"grid\" (fills the box row by row) or \"explicit\" (initial_positions_m).",
                       [](Scenario& s) -> InitialPlacement::Kind& { return s.initial.kind; }, parse_placement, placement_name));
    b.push_back({{"uav", "initial_box_m", "m", "", "[xmin, ymin, xmax, ymax] of random and grid placement, network frame."},
                 [](Scenario& s, const toml::node& n, const std::string& w) {
                   const std::vector<double> v = read_reals(n, w, "uav", "initial_box_m");
                   if (v.size() != 4) fail_at(w, "uav", "initial_box_m", "must have 4 numbers [xmin, ymin, xmax, ymax]");
                   std::copy(v.begin(), v.end(), s.initial.box_m.begin());
                 },
                 [](const Scenario& s) { return json(s.initial.box_m); }});
    b.push_back(integer("uav", "initial_seed", "-", "Seed of random placement, >= 0.",
                        [](Scenario& s) -> std::uint64_t& { return s.initial.seed; }));
    b.push_back({{"uav", "initial_positions_m", "m", "", "[[x, y], ...], one per UAV, for explicit placement."},
                 [](Scenario& s, const toml::node& n, const std::string& w) {
                   const toml::array* array = n.as_array();
                   if (!array) fail_at(w, "uav", "initial_positions_m", "must be an array of [x, y] pairs");
                   s.initial.positions_m.clear();
                   for (const toml::node& e : *array) {
                     const std::vector<double> xy = read_reals(e, w, "uav", "initial_positions_m");
                     if (xy.size() != 2) fail_at(w, "uav", "initial_positions_m", "entries must be [x, y] pairs");
                     s.initial.positions_m.push_back({xy[0], xy[1]});
                   }
                 },
                 [](const Scenario& s) { return json(s.initial.positions_m); }});
    // [radio]
    b.push_back(real("radio", "carrier_hz", "Hz", "Carrier frequency f_c, (0, 1e12].",
                     [](Scenario& s) -> double& { return s.swarm.radio.carrier_hz; }));
    b.push_back(real("radio", "tx_power_dbm", "dBm", "UAV transmit power P_t, [-30, 60].",
                     [](Scenario& s) -> double& { return s.swarm.radio.tx_power_dbm; }));
    b.push_back(real("radio", "bandwidth_hz", "Hz", "Channel bandwidth B, (0, 1e10].",
                     [](Scenario& s) -> double& { return s.swarm.radio.bandwidth_hz; }));
    b.push_back(real("radio", "noise_dbm", "dBm", "Noise power σ², [-200, 0].",
                     [](Scenario& s) -> double& { return s.swarm.radio.noise_dbm; }));
    b.push_back(real("radio", "pathloss_exponent", "-", "Path-loss exponent δ, [1, 6] (the paper gives none; 2 = free space).",
                     [](Scenario& s) -> double& { return s.swarm.radio.pathloss_exponent; }));
    b.push_back(real("radio", "eta_los_db", "dB", "Mean excess loss in line of sight η_LoS, [0, 100].",
                     [](Scenario& s) -> double& { return s.swarm.radio.eta_los_db; }));
    b.push_back(real("radio", "eta_nlos_db", "dB", "Mean excess loss without line of sight η_NLoS, [0, 100].",
                     [](Scenario& s) -> double& { return s.swarm.radio.eta_nlos_db; }));
    b.push_back(real("radio", "env_a", "-", "Al-Hourani environment constant a, (0, 100].",
                     [](Scenario& s) -> double& { return s.swarm.radio.env_a; }));
    b.push_back(real("radio", "env_b", "1/deg", "Al-Hourani environment constant b, (0, 10].",
                     [](Scenario& s) -> double& { return s.swarm.radio.env_b; }));
    b.push_back(integer("radio", "channels", "-", "Orthogonal channels K (0 is the default channel), [1, 1024].",
                        [](Scenario& s) -> int& { return s.swarm.radio.channels; }));
    // [qos]
    b.push_back(real("qos", "premium_target_mbps", "Mbps", "Target of premium users without a qos.target_mbps vType param (or target_mbps in a users file), > 0.",
                     [](Scenario& s) -> double& { return s.qos.premium_target_mbps; }));
    b.push_back(real("qos", "regular_target_mbps", "Mbps", "Target of regular users without a qos.target_mbps vType param (or target_mbps in a users file), > 0.",
                     [](Scenario& s) -> double& { return s.qos.regular_target_mbps; }));
    // [control]
    b.push_back({{"control", "mode", "-", "",
                  "The controller that flies the swarm, by its registered name: \"qos\" (the paper), \"flocking\" (Olfati-Saber toward the users' centroid, no QoS term, no channel switching), \"static\", \"kmeans\" (the centralised reference, docs/model.md), or a user's (docs/controllers.md). Each controller's own keys follow."},
                 [](Scenario& s, const toml::node& n, const std::string& w) { s.swarm.control.mode = read_text(n, w, "control", "mode"); },
                 [](const Scenario& s) { return json(s.swarm.control.mode); }});
    b.push_back(choice("control", "reading",
                       "\"paper\" (every choice below as the paper prints it) or \"robust\" (the project's recommended departures, docs/model.md). Read first: the individual choice keys below override it.",
                       [](Scenario& s) -> uav::Reading& { return s.swarm.control.reading; },
                       [](const std::string& t) { return uav::parse_reading(t); },
                       [](uav::Reading r) { return uav::to_string(r); }));
    b.push_back(real("control", "epsilon", "1/m", "σ-norm ε, (0, 1].", [](Scenario& s) -> double& { return s.swarm.control.epsilon; }));
    b.push_back(real("control", "a", "m/s²", "φ gain a (attraction) and gain of the over-capacity ramp, > 0, a <= b.", [](Scenario& s) -> double& { return s.swarm.control.a; }));
    b.push_back(real("control", "b", "m/s²", "φ gain b (repulsion), >= a.", [](Scenario& s) -> double& { return s.swarm.control.b; }));
    b.push_back(real("control", "bump_h", "-", "Bump function plateau h of Φ and the velocity consensus, (0, 1).", [](Scenario& s) -> double& { return s.swarm.control.bump_h; }));
    b.push_back(real("control", "c1", "m/s²", "Repulsion gain of users below target that a UAV does not serve (qos); γ position gain (flocking), >= 0.",
                     [](Scenario& s) -> double& { return s.swarm.control.c1; }));
    b.push_back(real("control", "separation_barrier_mps2", "m/s²",
                     "k_s of the separation barrier below min_separation_m (our addition; the paper: 0), >= 0.",
                     [](Scenario& s) -> double& { return s.swarm.control.separation_barrier_mps2; }));
    b.push_back(real("control", "lattice_range_m", "m",
                     "Interaction range of the lattice and velocity consensus, 0 or > min_separation_m; 0 = uav.comm_range_m (the paper). Olfati-Saber's lattices use about 1.2 × d.",
                     [](Scenario& s) -> double& { return s.swarm.control.lattice_range_m; }));
    b.push_back(real("control", "switch_interval_s", "s", "τ of Algorithm 1: the window of each premium user's mean rate (per_user), or the time without improvement before a switch (per_uav), (0, 1e6].",
                     [](Scenario& s) -> double& { return s.swarm.channel_switching.switch_interval_s; }));
    b.push_back(choice("control", "switch_clock",
                       "\"per_user\" (switch when a premium user below target has C_m <= its mean rate μ_m over the last τ, the paper) or \"per_uav\" (a clock per UAV on its premium users' mean rate).",
                       [](Scenario& s) -> uav::SwitchClock& { return s.swarm.channel_switching.clock; },
                       [](const std::string& t) { return uav::parse_switch_clock(t); },
                       [](uav::SwitchClock c) { return uav::to_string(c); }));
    b.push_back(real("control", "switch_improvement_tolerance", "-", "per_uav: relative rise of a UAV's premium mean rate that counts as improving, [0, 1].",
                     [](Scenario& s) -> double& { return s.swarm.channel_switching.improvement_tolerance; }));
    b.push_back(flag("control", "release_idle_channels",
                     "A UAV on a private channel that has served no premium user for switch_interval_s returns to channel 0 (our option; the paper keeps it there: false).",
                     [](Scenario& s) -> bool& { return s.swarm.channel_switching.release_idle_channels; }));
    // Each registered controller's own keys, as it declares them (controller_registry.h).
    for (const uav::ControllerInfo* info : uav::registered_controllers())
      for (const uav::ControllerKey& key : info->keys) b.push_back(controller_binding(*info, key));
    return b;
  }();
  return all;
}

const Binding* find_binding(const std::string& section, const std::string& key) {
  for (const Binding& b : bindings())
    if (b.doc.section == section && b.doc.key == key) return &b;
  return nullptr;
}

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

// `--set failures.<N>.<field>=value`: a field of the N-th [[failures]] event of the file (from 0), or of
// a new event when N is the number of events before it.
struct FailureOverride {
  std::size_t index = 0;
  std::string field, where;
  toml::table parsed;  // { v = value }
};

FailureOverride parse_failure_override(const std::string& key, const std::string& value, const std::string& where) {
  if (!is_failures_key("failures." + key))
    throw ScenarioError(where + ": expected failures.<N>.<field>=value, N the event's index in the file (from 0), field " +
                        "time_s, fraction or uav_ids (e.g. failures.0.time_s=150)");
  const auto dot = key.find('.');
  FailureOverride o{static_cast<std::size_t>(std::stoul(key.substr(0, dot))), key.substr(dot + 1), where, {}};
  try {
    o.parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    throw ScenarioError(where + ": [failures] " + o.field + " must be a number" +
                        (o.field == "uav_ids" ? std::string(" array, e.g. [0, 3]") : std::string()));
  }
  return o;
}

// Applies the overrides in index order: a field of an existing event replaces it (fraction and uav_ids
// replace each other); the next index after the last event starts a new one, which must get time_s and
// exactly one of fraction and uav_ids.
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

std::string known_keys_of(const std::string& section) {
  std::string keys;
  for (const Binding& b : bindings())
    if (b.doc.section == section) keys += (keys.empty() ? "" : ", ") + b.doc.key;
  return keys;
}

// A crowd key's value as the XML attribute text: integers in decimal, floats in their shortest
// round-trip form (0.8 -> "0.8", 300.0 -> "300"), booleans as true/false, strings as they are.
std::string crowd_value_text(const toml::node& node, const std::string& where, const std::string& key) {
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto v = node.as_floating_point()) {
    if (std::isnan(v->get())) throw ScenarioError(where + ": " + key + " must be a number, not nan");
    return fmt::format("{}", v->get());
  }
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = node.as_string()) return v->get();
  throw ScenarioError(where + ": " + key + " must be an integer, a float, a boolean or a string (the attribute's text)");
}

// "crowd.<element>.<id>.<attribute>" from its dot-separated parts after "crowd": the element is the
// first, the attribute the last, the id what lies between (SUMO tags and attribute names have no dots,
// ids may).
CrowdOverride crowd_key(const std::vector<std::string>& parts, const std::string& where) {
  std::string dotted;
  for (const std::string& p : parts) dotted += (dotted.empty() ? "" : ".") + p;
  CrowdOverride o;
  o.where = where;
  if (parts.size() >= 3) {
    o.element = parts.front();
    o.attribute = parts.back();
    for (std::size_t i = 1; i + 1 < parts.size(); ++i) o.id += (i > 1 ? "." : "") + parts[i];
  }
  if (o.element.empty() || o.id.empty() || o.attribute.empty())
    throw ScenarioError(where + ": crowd." + dotted +
                        " is not a crowd key: write crowd.<element>.<id>.<attribute> (e.g. crowd.personFlow.premium.number), "
                        "all three parts non-empty");
  return o;
}

// The leaves of a [crowd] table as (dotted parts, value), e.g. personFlow.premium.number = 300.
void crowd_leaves(const toml::table& table, std::vector<std::string>& path, const std::filesystem::path& file,
                  std::vector<CrowdOverride>& out) {
  for (const auto& [name, node] : table) {
    path.emplace_back(name.str());
    if (const toml::table* inner = node.as_table()) {
      crowd_leaves(*inner, path, file, out);
    } else {
      const std::string w = where_of(file, node);
      CrowdOverride o = crowd_key(path, w);
      o.value = crowd_value_text(node, w, o.key());
      out.push_back(std::move(o));
    }
    path.pop_back();
  }
}

// lo < v <= hi checks on the cosim-level keys (the model's own keys are checked by uav::*::validate).
void check(bool ok, const std::string& file, const std::string& section, const std::string& key,
           const std::string& rule, const std::map<std::string, std::string>& where) {
  if (ok) return;
  const auto it = where.find(section + "." + key);
  throw ScenarioError((it != where.end() ? it->second : file) + ": [" + section + "] " + key + " " + rule);
}

}  // namespace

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

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> keys = [] {
    std::vector<ScenarioKey> out;
    Scenario defaults;
    for (const Binding& b : bindings()) {
      ScenarioKey k = b.doc;
      if (b.doc.section == "sumo" && b.doc.key == "config") {
        k.default_value = "(required with source = \"sumo\")";
      } else if (b.doc.section == "users" && b.doc.key == "file") {
        k.default_value = "(required with source = \"static\")";
      } else {
        k.default_value = b.write(defaults).dump();
      }
      out.push_back(k);
    }
    out.push_back({"crowd", "<element>.<id>.<attribute>", "-", "(none)",
                   "A pattern, not a fixed key: sets that attribute of the element with that tag and `id` in the route-files and additional-files of [sumo] config, e.g. `personFlow.premium.number = 300`, or `--set crowd.personFlow.premium.number=300`. The value (integer, float, boolean or string) becomes the attribute's text; an attribute the element lacks is added; an element or id in none of the files is an error (docs/crowds.md)."});
    out.push_back({"failures", "time_s", "s", "(required)", "When the event fires, from the swarm's start, >= 0."});
    out.push_back({"failures", "fraction", "-", "-",
                   "Fraction of the fleet that fails, [0, 1]: lround(fraction × count) alive UAVs, chosen with [sumo] seed."});
    out.push_back({"failures", "uav_ids", "-", "-", "UAV indices that fail, in [0, count) (instead of fraction)."});
    out.push_back({"failures", "<N>.<field>", "-", "(none)",
                   "A pattern for --set and sweeps, not a file key: `--set failures.0.time_s=150` sets time_s, fraction or uav_ids of the N-th [[failures]] event of the file (from 0; fraction and uav_ids replace each other). N = the number of events adds one, which needs time_s and fraction or uav_ids, e.g. `--set failures.0.time_s=150 --set failures.0.fraction=0.3` on a scenario without failures."});
    return out;
  }();
  return keys;
}

uav::SwarmState Scenario::initial_state() const {
  Eigen::Matrix2Xd p(2, uav_count);
  const auto& [xmin, ymin, xmax, ymax] = initial.box_m;
  switch (initial.kind) {
    case InitialPlacement::Kind::random: {
      std::mt19937_64 rng(initial.seed);
      // Own uniform draw: std::uniform_real_distribution differs between standard libraries.
      auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
      for (int i = 0; i < uav_count; ++i) {
        const double x = xmin + (xmax - xmin) * unit();
        const double y = ymin + (ymax - ymin) * unit();
        p.col(i) = Eigen::Vector2d(x, y);
      }
      break;
    }
    case InitialPlacement::Kind::grid: {
      const double width = xmax - xmin, height = ymax - ymin;
      int columns = static_cast<int>(std::ceil(std::sqrt(uav_count * width / std::max(height, 1e-9))));
      columns = std::clamp(columns, 1, uav_count);
      const int rows = (uav_count + columns - 1) / columns;
      for (int i = 0; i < uav_count; ++i)
        p.col(i) = Eigen::Vector2d(xmin + width * ((i % columns) + 0.5) / columns, ymin + height * ((i / columns) + 0.5) / rows);
      break;
    }
    case InitialPlacement::Kind::explicit_positions:
      for (int i = 0; i < uav_count; ++i)
        p.col(i) = Eigen::Vector2d(initial.positions_m[static_cast<std::size_t>(i)][0],
                                   initial.positions_m[static_cast<std::size_t>(i)][1]);
      break;
  }
  return uav::SwarmState::at_rest(p);
}

json Scenario::resolved() const {
  json out = json::object();
  for (const Binding& b : bindings()) out[b.doc.section][b.doc.key] = b.write(*this);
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
  struct Override {
    std::string section, key, where;
    toml::table parsed;  // { v = value }
  };
  std::vector<Override> parsed_overrides;
  std::vector<CrowdOverride> crowd_overrides;  // from --set, in their order
  std::vector<FailureOverride> failure_overrides;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const auto dot = o.find('.');
    Override parsed{"", "", "--set " + o, {}};
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw ScenarioError(parsed.where + (o.starts_with("crowd.") ? ": expected crowd.<element>.<id>.<attribute>=value"
                                                                  : ": expected section.key=value"));
    parsed.section = o.substr(0, dot);
    parsed.key = o.substr(dot + 1, eq - dot - 1);
    const std::string value = o.substr(eq + 1);
    if (parsed.section == "crowd") {
      try {
        parsed.parsed = toml::parse("v = " + value);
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
      crowd_overrides.push_back(std::move(c));
      continue;
    }
    if (parsed.section == "failures") {
      failure_overrides.push_back(parse_failure_override(parsed.key, value, parsed.where));
      continue;
    }
    // control.<name>.<key>: a key of a controller that keeps its keys in [control.<name>].
    if (parsed.section == "control" && parsed.key.find('.') != std::string::npos) {
      const auto last = parsed.key.rfind('.');
      parsed.section = "control." + parsed.key.substr(0, last);
      parsed.key = parsed.key.substr(last + 1);
    }
    if (!find_binding(parsed.section, parsed.key))
      throw ScenarioError(parsed.where + ": [" + parsed.section + "] " + parsed.key + " is not a known key" +
                          (known_keys_of(parsed.section).empty() ? std::string(" (no such section)")
                                                                 : " (known: " + known_keys_of(parsed.section) + ")"));
    try {
      parsed.parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      parsed.parsed = toml::table{{"v", value}};  // a bare word: the string itself
    }
    parsed_overrides.push_back(std::move(parsed));
  }

  Scenario s;
  s.file = file;
  // [control] reading first (the last --set of it wins over the file): it sets every model choice, which
  // the individual keys of the file and of --set then override, whatever their order.
  {
    const Binding* reading = find_binding("control", "reading");
    if (const toml::node* node = root["control"]["reading"].node()) reading->read(s, *node, where_of(file, *node));
    for (const Override& o : parsed_overrides)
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
  for (const Override& o : parsed_overrides) {
    find_binding(o.section, o.key)->read(s, *o.parsed.get("v"), o.where);
    where[o.section + "." + o.key] = o.where;
    if (o.section == "sumo" && o.key == "config") has_config = true;
  }
  apply_failure_overrides(s.failures, std::move(failure_overrides));
  // One per key, the file's first and then every --set in order, so the last --set wins.
  {
    std::map<std::tuple<std::string, std::string, std::string>, CrowdOverride> by_key;
    for (std::vector<CrowdOverride>* list : {&file_crowd, &crowd_overrides})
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
