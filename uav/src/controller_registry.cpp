#include "uav/controller_registry.h"

#include "uav/controllers/channel_switching.h"
#include "uav/controllers/constrained.h"
#include "uav/controllers/flocking.h"
#include "uav/controllers/kmeans.h"
#include "uav/controllers/qos.h"
#include "uav/controllers/static.h"
#include "uav/swarm.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace uav {

const char* to_string(KeyType type) {
  switch (type) {
    case KeyType::real: return "real";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::text: return "text";
    case KeyType::path: return "path";
    case KeyType::table: return "table";
  }
  return "?";
}

namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(15);
  out << value;
  std::string s = out.str();
  // A real default reads as one in TOML ("10.0", not "10").
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string value_text(const OptionValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) return number_text(*d);
  return "\"" + std::get<std::string>(value) + "\"";
}

const char* type_words(KeyType type) {
  switch (type) {
    case KeyType::real: return "a number";
    case KeyType::integer: return "an integer";
    case KeyType::boolean: return "true or false";
    case KeyType::text: return "a string";
    case KeyType::path: return "a path (a string)";
    case KeyType::table: return "a table";
  }
  return "?";
}

}  // namespace

OptionValue ControllerKey::checked(const OptionValue& value, const std::string& qualified_name) const {
  auto fail = [&](const std::string& what) -> OptionValue {
    throw std::invalid_argument(qualified_name + " = " + value_text(value) + ": " + what);
  };
  switch (type) {
    case KeyType::real: {
      double v = 0.0;
      if (const double* d = std::get_if<double>(&value)) v = *d;
      else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) v = static_cast<double>(*i);
      else return fail(std::string("must be ") + type_words(type));
      if (!std::isfinite(v)) return fail("must be a finite number");
      if ((min_open ? !(v > min) : !(v >= min)) || !(v <= max))
        return fail("must be in " + std::string(min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) + "]");
      return v;
    }
    case KeyType::integer: {
      const std::int64_t* i = std::get_if<std::int64_t>(&value);
      if (!i) return fail(std::string("must be ") + type_words(type));
      const double v = static_cast<double>(*i);
      if (v < min || v > max)
        return fail("must be in [" + number_text(min) + ", " + number_text(max) + "]");
      return *i;
    }
    case KeyType::boolean:
      if (!std::holds_alternative<bool>(value)) return fail(std::string("must be ") + type_words(type));
      return value;
    case KeyType::text:
    case KeyType::path:
    case KeyType::table: {
      const std::string* s = std::get_if<std::string>(&value);
      if (!s) return fail(std::string("must be ") + type_words(type));
      if (!choices.empty() && std::find(choices.begin(), choices.end(), *s) == choices.end()) {
        std::string words;
        for (const std::string& c : choices) words += (words.empty() ? "\"" : ", \"") + c + "\"";
        return fail("must be one of " + words);
      }
      return value;
    }
  }
  return value;
}

std::string ControllerKey::default_text() const {
  if (type == KeyType::table) return "{}";
  return value_text(default_value);
}

const OptionValue& ControllerOptions::at(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end())
    throw std::logic_error("controller \"" + controller_ + "\" read key \"" + key + "\", which it does not declare");
  return it->second;
}

double ControllerOptions::real(const std::string& key) const {
  const OptionValue& v = at(key);
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw std::logic_error("controller \"" + controller_ + "\" read key \"" + key + "\" as a number, which it is not");
}

std::int64_t ControllerOptions::integer(const std::string& key) const {
  if (const std::int64_t* i = std::get_if<std::int64_t>(&at(key))) return *i;
  throw std::logic_error("controller \"" + controller_ + "\" read key \"" + key + "\" as an integer, which it is not");
}

bool ControllerOptions::boolean(const std::string& key) const {
  if (const bool* b = std::get_if<bool>(&at(key))) return *b;
  throw std::logic_error("controller \"" + controller_ + "\" read key \"" + key + "\" as a boolean, which it is not");
}

const std::string& ControllerOptions::text(const std::string& key) const {
  if (const std::string* s = std::get_if<std::string>(&at(key))) return *s;
  throw std::logic_error("controller \"" + controller_ + "\" read key \"" + key + "\" as text, which it is not");
}

namespace {

// Built-in keys are bound to a field of one of SwarmParams' sections.
template <class Section, class T>
ControllerKey bound_number(const char* name, const char* unit, const char* description, Section SwarmParams::*section,
                           T Section::*field) {
  ControllerKey k;
  k.name = name;
  k.type = std::is_integral_v<T> ? KeyType::integer : KeyType::real;
  k.unit = unit;
  k.description = description;
  k.set = [=](SwarmParams& p, const OptionValue& v) {
    if constexpr (std::is_integral_v<T>) (p.*section).*field = static_cast<T>(std::get<std::int64_t>(v));
    else (p.*section).*field = std::holds_alternative<double>(v) ? std::get<double>(v) : static_cast<double>(std::get<std::int64_t>(v));
  };
  k.get = [=](const SwarmParams& p) -> OptionValue {
    if constexpr (std::is_integral_v<T>) return static_cast<std::int64_t>((p.*section).*field);
    else return (p.*section).*field;
  };
  k.default_value = k.get(SwarmParams{});
  return k;
}

template <class Section>
ControllerKey bound_flag(const char* name, const char* description, Section SwarmParams::*section, bool Section::*field) {
  ControllerKey k;
  k.name = name;
  k.type = KeyType::boolean;
  k.description = description;
  k.set = [=](SwarmParams& p, const OptionValue& v) { (p.*section).*field = std::get<bool>(v); };
  k.get = [=](const SwarmParams& p) -> OptionValue { return (p.*section).*field; };
  k.default_value = k.get(SwarmParams{});
  return k;
}

// A word from a fixed set, parsed and printed by the library's own functions.
template <class Section, class E, class Parse, class Print>
ControllerKey bound_choice(const char* name, const char* description, std::vector<std::string> choices,
                           Section SwarmParams::*section, E Section::*field, Parse parse, Print print) {
  ControllerKey k;
  k.name = name;
  k.type = KeyType::text;
  k.description = description;
  k.choices = std::move(choices);
  k.set = [=](SwarmParams& p, const OptionValue& v) { (p.*section).*field = parse(std::get<std::string>(v)); };
  k.get = [=](const SwarmParams& p) -> OptionValue { return std::string(print((p.*section).*field)); };
  k.default_value = k.get(SwarmParams{});
  return k;
}

ControllerInfo qos_info() {
  ControllerInfo info;
  info.name = "qos";
  info.builtin = true;
  info.description =
      "The paper's controller: flocking lattice and consensus plus the QoS incentive (attraction to connected users, "
      "repulsion from users held back), Algorithm 1's channel switching; `reading` sets its model choices.";
  auto& k = info.keys;
  k.push_back(bound_number("c2_regular", "-",
                           "c2 of a connected regular user: the factor on α_0(C/(βρ))·φ(ρ − C) (attraction = \"qos\"), or the attraction in m/s² (\"constant\"), >= 0.",
                           &SwarmParams::qos, &QosParams::c2_regular));
  k.push_back(bound_number("c2_premium_factor", "-", "c2(premium) = factor × c2_regular, >= 0.", &SwarmParams::qos,
                           &QosParams::c2_premium_factor));
  k.push_back(bound_number("beta", "-",
                           "β of α_0(C/(βρ)) in the attraction: a user served at βρ or more no longer attracts, >= 1.",
                           &SwarmParams::qos, &QosParams::beta));
  k.push_back(bound_choice("attraction",
                           "Coefficient of a connected user's pull: \"qos\" (c2·α_0(C/(βρ))·φ(ρ − C), the paper) or \"constant\" (c2).",
                           {"qos", "constant"}, &SwarmParams::qos, &QosParams::attraction,
                           [](const std::string& t) { return parse_attraction_weight(t); },
                           [](AttractionWeight w) { return to_string(w); }));
  k.push_back(bound_choice("repulsion",
                           "Coefficient of a push from a user below target: \"deficit\" (c1·((ρ − C)/ρ)^+, the paper) or \"constant\" (c1).",
                           {"deficit", "constant"}, &SwarmParams::qos, &QosParams::repulsion,
                           [](const std::string& t) { return parse_repulsion_weight(t); },
                           [](RepulsionWeight w) { return to_string(w); }));
  k.push_back(bound_choice("repulsion_set",
                           "Who pushes a UAV: \"unconnected\" (every user below target within range not connected to it, the paper) or \"co_channel\" (only users served by another UAV on its channel).",
                           {"unconnected", "co_channel"}, &SwarmParams::qos, &QosParams::repulsion_set,
                           [](const std::string& t) { return parse_repulsion_set(t); },
                           [](RepulsionSet r) { return to_string(r); }));
  k.push_back(bound_choice("over_capacity_reading",
                           "Whose load the over-capacity ramp a·(1 − α_0(‖(|M| − N^max)^+‖_σ/‖N^max‖_σ)) reads: \"equation\" (the UAV's own |M_i|, as printed) or \"text\" (the neighbour's: approach a neighbour that is over capacity).",
                           {"equation", "text"}, &SwarmParams::qos, &QosParams::over_capacity,
                           [](const std::string& t) { return parse_over_capacity_reading(t); },
                           [](OverCapacityReading r) { return to_string(r); }));
  k.push_back(bound_choice("user_terms",
                           "\"sum\" (the paper's sums) or \"mean\" (divided by the number of users in them) over the users of h_i.",
                           {"sum", "mean"}, &SwarmParams::qos, &QosParams::user_terms,
                           [](const std::string& t) { return parse_user_term_weighting(t); },
                           [](UserTermWeighting w) { return to_string(w); }));
  k.push_back(bound_choice("user_gradient",
                           "s(z) of the user terms: \"sigma_epsilon\" (the σ-norm gradient, bounded by 1/sqrt(ε), the paper) or \"sigma1\" (z/sqrt(1+|z|²), bounded by 1).",
                           {"sigma_epsilon", "sigma1"}, &SwarmParams::qos, &QosParams::user_gradient,
                           [](const std::string& t) { return parse_user_gradient(t); },
                           [](UserGradient g) { return to_string(g); }));
  k.push_back(bound_flag("attract_unserved",
                         "Unserved users pull their nearest eligible UAV with spare capacity (our addition; the paper: false).",
                         &SwarmParams::qos, &QosParams::attract_unserved));
  k.push_back(bound_number("velocity_damping_per_s", "1/s", "Velocity damping k_d (our addition; the paper: 0), >= 0.",
                           &SwarmParams::qos, &QosParams::velocity_damping_per_s));
  k.push_back(bound_number("seek_speed_mps", "m/s",
                           "A UAV that serves nobody flies toward the nearest unserved user it could serve, at up to this speed (our addition; the paper: 0 = off), [0, 200].",
                           &SwarmParams::qos, &QosParams::seek_speed_mps));
  k.push_back(bound_number("seek_gain_per_s", "1/s", "How fast a seeking UAV takes up its seek velocity, (0, 100].",
                           &SwarmParams::qos, &QosParams::seek_gain_per_s));
  info.make = [](const ControllerSetup& s) -> std::unique_ptr<Controller> {
    return std::make_unique<ChannelSwitchingController>(std::make_unique<QosController>(s.params.control, s.params.qos),
                                                        s.params.channel_switching, s.uav_count);
  };
  return info;
}

ControllerInfo flocking_info() {
  ControllerInfo info;
  info.name = "flocking";
  info.builtin = true;
  info.description =
      "The paper's baseline: Olfati-Saber's flocking toward the users' centroid (γ-agent), no QoS term, no channel switching.";
  info.keys.push_back(bound_number("gamma_velocity_gain_per_s", "1/s",
                                   "Velocity gain of flocking's γ-navigation to the crowd, >= 0.", &SwarmParams::flocking,
                                   &FlockingParams::gamma_velocity_gain_per_s));
  info.keys.push_back(bound_number("gamma_position_gain_mps2", "m/s²",
                                   "Position gain c_γ of flocking's γ-navigation to the crowd's centroid (terminal approach speed c_γ/k_γ), >= 0.",
                                   &SwarmParams::flocking, &FlockingParams::gamma_position_gain_mps2));
  info.keys.push_back(bound_number("lattice_ratio", "-",
                                   "κ of flocking's α-lattice: its range is κ·min_separation_m unless control.lattice_range_m is set (Olfati-Saber's 1.2), (1, 1000].",
                                   &SwarmParams::flocking, &FlockingParams::lattice_ratio));
  info.make = [](const ControllerSetup& s) -> std::unique_ptr<Controller> {
    return std::make_unique<FlockingController>(s.params.control, s.params.flocking);
  };
  return info;
}

// Flocking + Algorithm 1: the composition the paper's h_i is to be measured against.
ControllerInfo flocking_switching_info() {
  ControllerInfo info;
  info.name = "flocking_switching";
  info.builtin = true;
  info.description =
      "The flocking baseline with Algorithm 1's channel switching: flocking's keys (gamma_*, lattice_ratio) and the switch_* keys apply; no QoS term in the motion.";
  info.make = [](const ControllerSetup& s) -> std::unique_ptr<Controller> {
    return std::make_unique<ChannelSwitchingController>(
        std::make_unique<FlockingController>(s.params.control, s.params.flocking), s.params.channel_switching, s.uav_count);
  };
  return info;
}

ControllerInfo static_info() {
  ControllerInfo info;
  info.name = "static";
  info.builtin = true;
  info.description = "The UAVs hold their initial positions and channels.";
  info.make = [](const ControllerSetup&) -> std::unique_ptr<Controller> { return std::make_unique<StaticController>(); };
  return info;
}

ControllerInfo kmeans_info() {
  ControllerInfo info;
  info.name = "kmeans";
  info.builtin = true;
  info.description =
      "The centralised reference: capacity-aware clusters of all users, minimum-travel assignment, private channels for premium-heavy clusters (docs/model.md).";
  info.keys.push_back(bound_number("replan_interval_s", "s",
                                   "Time between re-plans of the clusters, the UAVs' targets and channels (a failure re-plans at once), (0, 1e6].",
                                   &SwarmParams::kmeans, &KmeansParams::replan_interval_s));
  info.make = [](const ControllerSetup& s) -> std::unique_ptr<Controller> {
    return std::make_unique<KmeansController>(s.params.kmeans);
  };
  return info;
}

// P0's constraints (control.hard_separation, control.keep_backhaul) wrap whatever the mode made, so every
// mode, built-in or a user's, can hold them; off, the controller is returned as made.
std::unique_ptr<Controller> with_constraints(std::unique_ptr<Controller> controller, const SwarmParams& params) {
  const ControlParams& c = params.control;
  if (!c.hard_separation && !c.keep_backhaul) return controller;
  ConstraintParams constraints;
  constraints.hard_separation = c.hard_separation;
  constraints.keep_backhaul = c.keep_backhaul;
  constraints.min_separation_m = params.fleet.min_separation_m;
  constraints.comm_range_m = params.fleet.comm_range_m;
  constraints.backhaul_margin_m = c.backhaul_margin_m;
  return std::make_unique<ConstrainedController>(std::move(controller), constraints);
}

struct Registry {
  Registry() : builtin{qos_info(), flocking_info(), flocking_switching_info(), static_info(), kmeans_info()} {}
  std::mutex mutex;
  std::vector<ControllerInfo> builtin;
  std::vector<std::unique_ptr<ControllerInfo>> added;  // by name; pointers stay valid as more come
};

// Function-local: registrations from other translation units' static initialisers may come first.
Registry& registry() {
  static Registry r;
  return r;
}

bool valid_name(const std::string& name) {
  if (name.empty() || !(std::islower(static_cast<unsigned char>(name[0])))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

}  // namespace

bool register_controller(ControllerInfo info) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (!valid_name(info.name))
    throw std::logic_error("UAVCOSIM_REGISTER_CONTROLLER: \"" + info.name +
                           "\" is not a valid controller name (lower-case letters, digits and _, starting with a letter)");
  if (!info.make) throw std::logic_error("register_controller: controller \"" + info.name + "\" has no factory");
  auto taken = [&](const ControllerInfo& c) { return c.name == info.name; };
  if (std::any_of(r.builtin.begin(), r.builtin.end(), taken) ||
      std::any_of(r.added.begin(), r.added.end(), [&](const auto& c) { return taken(*c); }))
    throw std::logic_error("controller \"" + info.name + "\" is registered twice");
  for (ControllerKey& key : info.keys) key.default_value = key.checked(key.default_value, "control." + info.name + "." + key.name);
  info.builtin = false;
  r.added.push_back(std::make_unique<ControllerInfo>(std::move(info)));
  std::sort(r.added.begin(), r.added.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
  return true;
}

std::vector<const ControllerInfo*> registered_controllers() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<const ControllerInfo*> out;
  for (const ControllerInfo& c : r.builtin) out.push_back(&c);
  for (const auto& c : r.added) out.push_back(c.get());
  return out;
}

const ControllerInfo* find_controller(const std::string& name) {
  for (const ControllerInfo* c : registered_controllers())
    if (c->name == name) return c;
  return nullptr;
}

std::string known_controller_names() {
  std::string out;
  for (const ControllerInfo* c : registered_controllers()) out += (out.empty() ? "" : ", ") + c->name;
  return out;
}

const ControllerKey* find_key(const ControllerInfo& info, const std::string& key) {
  for (const ControllerKey& k : info.keys)
    if (k.name == key) return &k;
  return nullptr;
}

ControllerSetup setup_for(const ControllerInfo& info, const SwarmParams& params, int uav_count) {
  std::map<std::string, OptionValue> values;
  const auto given = params.control.options.find(info.name);
  for (const ControllerKey& k : info.keys) {
    if (k.get) {
      values[k.name] = k.get(params);
      continue;
    }
    values[k.name] = k.default_value;
    if (given != params.control.options.end())
      if (const auto it = given->second.find(k.name); it != given->second.end())
        values[k.name] = k.checked(it->second, "control." + info.name + "." + k.name);
  }
  return {params, uav_count, ControllerOptions(info.name, std::move(values))};
}

std::unique_ptr<Controller> make_controller(const SwarmParams& params, int uav_count) {
  const ControllerInfo* info = find_controller(params.control.mode);
  if (!info)
    throw std::invalid_argument("control.mode = \"" + params.control.mode + "\": not a known controller (known: " +
                                known_controller_names() + ")");
  std::unique_ptr<Controller> controller = info->make(setup_for(*info, params, uav_count));
  if (!controller) throw std::logic_error("controller \"" + info->name + "\": its factory made nothing");
  return with_constraints(std::move(controller), params);
}

}  // namespace uav
