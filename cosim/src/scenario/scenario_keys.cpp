// The key table of scenario files (scenario_keys.h) and scenario_keys(), which documents it.

#include "scenario/scenario_keys.h"

#include "scenario/initial_placement.h"

#include "uav/controller_registry.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace cosim::detail {

using nlohmann::json;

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

namespace {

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
}  // namespace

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
    b.push_back(flag("run", "overlap_sumo",
                     "SUMO takes its next step on one thread while the swarm takes this one on a second; false: the loop's sequential order on one thread (a sweep's runs, which fill the cores themselves). Outputs do not depend on it.",
                     [](Scenario& s) -> bool& { return s.run.overlap_sumo; }));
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
    b.push_back(real("radio", "interference_tolerance", "-",
                     "Relative error ε allowed in each user's interference sum, [0, 0.2]; 0 (the default) is the "
                     "exact sum (the paper). Above 0, an approximation, off by default: far UAVs share one "
                     "estimate per cell of users, and every interference is within ε, every rate within "
                     "ε/(1 − ε), of the exact sum's (docs/model.md, Approximate interference).",
                     [](Scenario& s) -> double& { return s.swarm.radio.interference_tolerance; }));
    // [qos]
    b.push_back(real("qos", "premium_target_mbps", "Mbps", "Target of premium users without a qos.target_mbps vType param (or target_mbps in a users file), > 0.",
                     [](Scenario& s) -> double& { return s.qos.premium_target_mbps; }));
    b.push_back(real("qos", "regular_target_mbps", "Mbps", "Target of regular users without a qos.target_mbps vType param (or target_mbps in a users file), > 0.",
                     [](Scenario& s) -> double& { return s.qos.regular_target_mbps; }));
    // [control]
    b.push_back({{"control", "mode", "-", "",
                  "The controller that flies the swarm, by its registered name: \"qos\" (the paper), \"flocking\" (Olfati-Saber toward the users' centroid, no QoS term, no channel switching), \"flocking_switching\" (the same with Algorithm 1's channel switching), \"static\", \"kmeans\" (the centralised reference, docs/model.md), or a user's (docs/controllers.md). Each controller's own keys follow."},
                 [](Scenario& s, const toml::node& n, const std::string& w) { s.swarm.control.mode = read_text(n, w, "control", "mode"); },
                 [](const Scenario& s) { return json(s.swarm.control.mode); }});
    b.push_back(choice("control", "reading",
                       "\"paper\" (every choice below as the paper prints it), \"robust\" (the project's recommended departures, docs/model.md), \"proactive\" (robust with anticipation_s set: the user terms look ahead along each person's SUMO plan) or \"constrained\" (robust holding the minimum separation and the backhaul as hard constraints). Read first: the individual choice keys below override it.",
                       [](Scenario& s) -> uav::Reading& { return s.swarm.control.reading; },
                       [](const std::string& t) { return uav::parse_reading(t); },
                       [](uav::Reading r) { return uav::to_string(r); }));
    b.push_back(real("control", "epsilon", "1/m²", "σ-norm ε (‖z‖_σ = (sqrt(1 + ε‖z‖²) − 1)/ε, so ε·‖z‖² is a number), (0, 1].", [](Scenario& s) -> double& { return s.swarm.control.epsilon; }));
    b.push_back(real("control", "a", "m/s²", "φ gain a (attraction) and gain of the over-capacity ramp, > 0, a <= b.", [](Scenario& s) -> double& { return s.swarm.control.a; }));
    b.push_back(real("control", "b", "m/s²", "φ gain b (repulsion), >= a.", [](Scenario& s) -> double& { return s.swarm.control.b; }));
    b.push_back(real("control", "bump_h", "-", "Bump function plateau h of Φ and the velocity consensus, (0, 1).", [](Scenario& s) -> double& { return s.swarm.control.bump_h; }));
    b.push_back(real("control", "c1", "m/s²", "Repulsion gain of users below target that a UAV does not serve (qos; flocking's γ has its own gamma_position_gain_mps2), >= 0.",
                     [](Scenario& s) -> double& { return s.swarm.control.c1; }));
    b.push_back(real("control", "separation_barrier_mps2", "m/s²",
                     "k_s of the separation barrier below min_separation_m (our addition; the paper: 0), >= 0.",
                     [](Scenario& s) -> double& { return s.swarm.control.separation_barrier_mps2; }));
    b.push_back(flag("control", "hard_separation",
                     "Hold min_separation_m as a hard constraint: every mode's input passes a safety filter that keeps each alive pair at least d apart after every step, with braking room (our addition, docs/model.md \"The constrained reading\"; the paper: false).",
                     [](Scenario& s) -> bool& { return s.swarm.control.hard_separation; }));
    b.push_back(flag("control", "keep_backhaul",
                     "Hold the backhaul: the filter keeps a spanning tree of the alive UAVs with links <= comm_range_m - backhaul_margin_m, and draws parts cut apart back together; at the end of the chain a UAV cannot follow its users further (our addition; the paper: false).",
                     [](Scenario& s) -> bool& { return s.swarm.control.keep_backhaul; }));
    b.push_back(real("control", "backhaul_margin_m", "m",
                     "keep_backhaul holds tree links <= comm_range_m - this, [0, 1e5] and < comm_range_m.",
                     [](Scenario& s) -> double& { return s.swarm.control.backhaul_margin_m; }));
    b.push_back(real("control", "lattice_range_m", "m",
                     "Interaction range of the lattice and velocity consensus, 0 or > min_separation_m; 0 = uav.comm_range_m (the paper). Olfati-Saber's lattices use about 1.2 × d.",
                     [](Scenario& s) -> double& { return s.swarm.control.lattice_range_m; }));
    b.push_back(real("control", "anticipation_s", "s",
                     "T: every controller's user terms look where each user is predicted to be T ahead (association and rates stay at the present); valid with every mode; 0 = off (the paper), [0, 120].",
                     [](Scenario& s) -> double& { return s.swarm.control.anticipation_s; }));
    b.push_back(choice("control", "anticipation_predictor",
                       "How T ahead is predicted: \"plan\" (the source's plan: the rest of each person's SUMO walk along the lane shapes at its speed; fixed users fall back to velocity) or \"velocity\" (each person's recent velocity, extrapolated). SUMO's plans are read only when anticipation_s > 0.",
                       [](Scenario& s) -> uav::AnticipationPredictor& { return s.swarm.control.anticipation_predictor; },
                       [](const std::string& t) { return uav::parse_anticipation_predictor(t); },
                       [](uav::AnticipationPredictor p) { return uav::to_string(p); }));
    b.push_back(real("control", "switch_interval_s", "s", "τ of Algorithm 1: the window of each premium user's mean rate (per_user), or the time without improvement before a switch (per_uav), (0, 1e6].",
                     [](Scenario& s) -> double& { return s.swarm.channel_switching.switch_interval_s; }));
    b.push_back(choice("control", "switch_clock",
                       "\"per_user\" (switch when a premium user below target has C_m <= its mean rate μ_m over the last τ, the paper) or \"per_uav\" (a clock per UAV on its premium users' mean rate).",
                       [](Scenario& s) -> uav::SwitchClock& { return s.swarm.channel_switching.clock; },
                       [](const std::string& t) { return uav::parse_switch_clock(t); },
                       [](uav::SwitchClock c) { return uav::to_string(c); }));
    b.push_back(real("control", "switch_reach_horizon_s", "s",
                     "per_user: a premium user below target also counts as stalled when C_m + H·(C_m − μ_m)/(t − t̄_m) < its target, H this horizon (our departure, docs/model.md; the paper: 0 = off), [0, 1e6].",
                     [](Scenario& s) -> double& { return s.swarm.channel_switching.reach_horizon_s; }));
    b.push_back(real("control", "switch_improvement_tolerance", "-", "per_uav: relative rise of a UAV's premium mean rate that counts as improving, [0, 1].",
                     [](Scenario& s) -> double& { return s.swarm.channel_switching.improvement_tolerance; }));
    b.push_back(flag("control", "switch_keeps_regular_coverage",
                     "Hold a switch that would leave a regular user the UAV serves with no other channel-0 UAV within range (our guard; the paper: false).",
                     [](Scenario& s) -> bool& { return s.swarm.channel_switching.keep_regular_coverage; }));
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

std::string known_keys_of(const std::string& section) {
  std::string keys;
  for (const Binding& b : bindings())
    if (b.doc.section == section) keys += (keys.empty() ? "" : ", ") + b.doc.key;
  return keys;
}

}  // namespace cosim::detail

namespace cosim {

using detail::Binding;
using detail::bindings;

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

}  // namespace cosim
