// Sweep files and plans: reading and checking a sweep file, planning its runs with stable ids, and the
// plan's files in the sweep folder (sweep.h).

#include "cosim/sweep.h"

#include "cosim/scenario.h"
#include "sweep/sweep_files.h"
#include "toml_where.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace cosim {
namespace {

using nlohmann::json;
using detail::csv_field;
using detail::where_of;
using detail::write_atomically;

std::string quote_toml(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// A value as the TOML text `--set` takes, the same for the same value on every machine: integers in
// decimal, floats in their shortest round-trip form (always with a '.' or an exponent, so they stay floats).
std::string render_toml(const toml::node& node, const std::string& where, const std::string& key) {
  if (const auto* v = node.as_string()) return quote_toml(v->get());
  if (const auto* v = node.as_integer()) return std::to_string(v->get());
  if (const auto* v = node.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = node.as_floating_point()) {
    const double x = v->get();
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    std::string text = fmt::format("{}", x);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      if (i > 0) out += ", ";
      out += render_toml(*array->get(i), where, key);
    }
    return out + "]";
  }
  throw SweepError(where + ": " + key + ": a value must be a string, number, boolean or array (not a table)");
}

// Keys whose values are paths: relative ones are taken from the sweep file's folder.
bool is_path_key(const std::string& key) { return key == "users.file" || key == "sumo.config"; }

// A scenario key a sweep may set: `section.key` from scenario_keys(), `failures.<N>.<field>` (a field of
// the N-th [[failures]] event, checked by each point's load), or `crowd.<element>.<id>.<attribute>`
// (checked against the route files by each run).
void check_key(const std::string& key, const std::string& where) {
  if (key.rfind("failures.", 0) == 0) {
    if (is_failures_key(key)) return;
    throw SweepError(where + ": \"" + key + "\" is not a failures key: expected failures.<N>.<field>, field time_s, " +
                     "fraction or uav_ids (e.g. failures.0.time_s)");
  }
  if (key.rfind("crowd.", 0) == 0) {
    std::vector<std::string> parts;
    std::stringstream in(key.substr(6));
    for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
    // element . id . attribute; an id may hold dots itself (route_overrides.h).
    const bool well_formed = parts.size() >= 3 && std::none_of(parts.begin(), parts.end(), [](const std::string& p) {
                               return p.empty();
                             }) && key.back() != '.';
    if (!well_formed)
      throw SweepError(where + ": \"" + key + "\" is not a crowd key: expected crowd.<element>.<id>.<attribute>, e.g. " +
                       "crowd.personFlow.premium.number");
    return;
  }
  const auto [section, name] = split_scenario_key(key);
  for (const ScenarioKey& k : scenario_keys())
    if (k.section == section && k.key == name && section != "failures") return;
  throw SweepError(where + ": \"" + key + "\" is not a scenario key (`uavcosim keys` lists them; crowd keys are " +
                   "crowd.<element>.<id>.<attribute>)");
}

// A table's entries in the order the file writes them (toml++ iterates its tables in key order).
std::vector<std::pair<std::string, const toml::node*>> in_file_order(const toml::table& table) {
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (const auto& [key, node] : table) entries.emplace_back(std::string(key.str()), &node);
  std::stable_sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) {
    const auto& a = x.second->source().begin;
    const auto& b = y.second->source().begin;
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return entries;
}

std::string hex12(std::uint64_t h) { return fmt::format("{:012x}", h & 0xffffffffffffULL); }

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SweepError(file.string() + ": cannot read");
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

std::uint64_t seed_value(const std::string& toml_text, const std::string& key) {
  try {
    const toml::table t = detail::parse_toml_text("v = " + toml_text);
    if (const auto* v = t.get("v")->as_integer(); v && v->get() >= 0) return static_cast<std::uint64_t>(v->get());
  } catch (const toml::parse_error&) {
  }
  throw SweepError(key + " = " + toml_text + ": a seed must be a non-negative integer");
}

}  // namespace

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string display_value(const std::string& toml_text) {
  if (toml_text.size() >= 2 && toml_text.front() == '"') {
    try {
      const toml::table t = detail::parse_toml_text("v = " + toml_text);
      if (const auto* v = t.get("v")->as_string()) return v->get();
    } catch (const toml::parse_error&) {
    }
  }
  return toml_text;
}

std::filesystem::path run_dir(const std::filesystem::path& sweep_dir, const std::string& run_id) {
  return sweep_dir / "runs" / run_id;
}

SweepSpec load_sweep(const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::table root = detail::parse_toml_file<SweepError>(file, "sweep file");
  std::error_code ec;
  SweepSpec spec;
  spec.file = file;
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    const std::string w = where_of(file, node);
    if (key == "base") {
      const auto* v = node.as_string();
      if (!v || v->get().empty()) throw SweepError(w + ": base must be the scenario file to sweep (a string)");
      const std::filesystem::path base(v->get());
      spec.base = std::filesystem::absolute(base.is_relative() ? file.parent_path() / base : base).lexically_normal();
      if (!std::filesystem::is_regular_file(spec.base, ec))
        throw SweepError(w + ": base scenario " + spec.base.string() + " not found");
    } else if (key == "repetitions") {
      const auto* v = node.as_integer();
      if (!v || v->get() < 1 || v->get() > 10000) throw SweepError(w + ": repetitions must be an integer in [1, 10000]");
      spec.repetitions = static_cast<int>(v->get());
    } else if (key == "combine") {
      const auto* v = node.as_string();
      if (!v || (v->get() != "product" && v->get() != "zip"))
        throw SweepError(w + ": combine must be \"product\" (every combination) or \"zip\" (the i-th values together)");
      spec.combine = v->get() == "zip" ? SweepSpec::Combine::zip : SweepSpec::Combine::product;
    } else if (key == "set" || key == "axes") {
      const toml::table* table = node.as_table();
      if (!table) throw SweepError(w + ": [" + key + "] must be a table of \"section.key\" = value");
      // A dotted key left unquoted is a table to TOML: say how to write it.
      auto check_quoted = [](const std::string& candidate, const std::string& at) {
        try {
          check_key(candidate, at);
        } catch (const SweepError& e) {
          if (candidate.find('.') != std::string::npos) throw;
          throw SweepError(std::string(e.what()) + "; a dotted key must be quoted, \"uav.count\" = …");
        }
      };
      auto read_axis = [&](const std::string& scenario_key, const toml::node& value, const std::string& group) {
        const std::string at = where_of(file, value);
        check_quoted(scenario_key, at);
        const std::string label = group.empty() ? "[axes] \"" + scenario_key + "\"" : "[axes." + group + "] \"" + scenario_key + "\"";
        const toml::array* values = value.as_array();
        if (!values) throw SweepError(at + ": " + label + " must be an array of values");
        if (values->empty()) throw SweepError(at + ": " + label + " is empty: give it at least one value");
        SweepAxis axis{scenario_key, {}, group};
        for (const toml::node& v : *values) axis.values.push_back(render_toml(v, at, scenario_key));
        spec.axes.push_back(std::move(axis));
      };
      for (const auto& [entry, value_ptr] : in_file_order(*table)) {
        const toml::node& value = *value_ptr;
        const std::string at = where_of(file, value);
        if (key == "set") {
          if (value.is_table()) check_quoted(entry, at);
          check_key(entry, at);
          spec.set.push_back({entry, render_toml(value, at, entry)});
          continue;
        }
        const toml::table* group = value.as_table();
        if (!group) {
          read_axis(entry, value, "");
          continue;
        }
        // [axes.<group>]: axes that advance together.
        if (group->empty()) throw SweepError(at + ": [axes." + entry + "] is empty: give it at least one axis");
        const std::size_t first = spec.axes.size();
        for (const auto& [member_key, member] : in_file_order(*group)) {
          if (member->is_table())
            throw SweepError(where_of(file, *member) + ": [axes." + entry + "] \"" + member_key +
                             "\": groups do not nest (and a dotted key must be quoted)");
          read_axis(member_key, *member, entry);
        }
        for (std::size_t i = first + 1; i < spec.axes.size(); ++i)
          if (spec.axes[i].values.size() != spec.axes[first].values.size())
            throw SweepError(at + ": the axes of [axes." + entry + "] advance together and need one length, but \"" +
                             spec.axes[first].key + "\" has " + std::to_string(spec.axes[first].values.size()) +
                             " values and \"" + spec.axes[i].key + "\" has " + std::to_string(spec.axes[i].values.size()));
      }
    } else {
      throw SweepError(w + ": " + key + " is not a sweep key (known: base, repetitions, combine, [set], [axes])");
    }
  }
  if (spec.base.empty()) throw SweepError(name + ": base is missing (the scenario file to sweep, relative to this file)");
  std::set<std::string> keys;
  for (const SweepAxis& axis : spec.axes)
    if (!keys.insert(axis.key).second) throw SweepError(name + ": \"" + axis.key + "\" is in [axes] twice");
  // A point given twice would be the same run twice (a repeated value of an axis, or of a group's tuple).
  for (std::size_t i = 0; i < spec.axes.size();) {
    std::size_t end = i + 1;
    while (!spec.axes[i].group.empty() && end < spec.axes.size() && spec.axes[end].group == spec.axes[i].group) ++end;
    std::set<std::vector<std::string>> tuples;
    for (std::size_t v = 0; v < spec.axes[i].values.size(); ++v) {
      std::vector<std::string> tuple;
      for (std::size_t a = i; a < end; ++a) tuple.push_back(spec.axes[a].values[v]);
      if (!tuples.insert(tuple).second)
        throw SweepError(name + ": [axes] \"" + spec.axes[i].key + "\" lists " + spec.axes[i].values[v] + " twice" +
                         (end > i + 1 ? " (with the same values of its group)" : ""));
    }
    i = end;
  }
  for (const SweepAxis& axis : spec.axes)
    for (const KeyValue& kv : spec.set)
      if (kv.key == axis.key)
        throw SweepError(name + ": \"" + axis.key + "\" is both in [set] and in [axes]: keep one");
  if (spec.combine == SweepSpec::Combine::zip)
    for (const SweepAxis& axis : spec.axes)
      if (axis.values.size() != spec.axes.front().values.size())
        throw SweepError(name + ": combine = \"zip\" needs axes of one length, but \"" + spec.axes.front().key + "\" has " +
                         std::to_string(spec.axes.front().values.size()) + " values and \"" + axis.key + "\" has " +
                         std::to_string(axis.values.size()));
  return spec;
}

SweepPlan plan_sweep(const SweepSpec& spec) {
  // Paths in values are relative to the sweep file; the runs get them absolute.
  auto run_value = [&spec](const KeyValue& kv) {
    if (!is_path_key(kv.key)) return kv.value;
    const std::filesystem::path p(display_value(kv.value));
    return quote_toml(
        std::filesystem::absolute(p.is_relative() ? spec.file.parent_path() / p : p).lexically_normal().string());
  };
  std::vector<std::string> constant;
  for (const KeyValue& kv : spec.set) constant.push_back(kv.key + "=" + run_value(kv));
  const Scenario base = load_scenario(spec.base, constant);

  // The points: product (first axis outermost) or zip.
  std::vector<std::vector<KeyValue>> points;
  if (spec.axes.empty()) {
    points.emplace_back();
  } else if (spec.combine == SweepSpec::Combine::zip) {
    for (std::size_t i = 0; i < spec.axes.front().values.size(); ++i) {
      std::vector<KeyValue> p;
      for (const SweepAxis& a : spec.axes) p.push_back({a.key, a.values[i]});
      points.push_back(std::move(p));
    }
  } else {
    // One dimension per single axis or group (a group's axes are consecutive: one table of the file).
    points.emplace_back();
    for (std::size_t i = 0; i < spec.axes.size();) {
      std::size_t end = i + 1;
      while (!spec.axes[i].group.empty() && end < spec.axes.size() && spec.axes[end].group == spec.axes[i].group) ++end;
      std::vector<std::vector<KeyValue>> next;
      for (const auto& p : points)
        for (std::size_t v = 0; v < spec.axes[i].values.size(); ++v) {
          auto q = p;
          for (std::size_t a = i; a < end; ++a) q.push_back({spec.axes[a].key, spec.axes[a].values[v]});
          next.push_back(std::move(q));
        }
      points = std::move(next);
      i = end;
    }
  }

  // A point's id: the hash of everything that decides its runs but the seed offset, sorted by key so that
  // the order of the axes does not matter.
  const std::string base_hash = fmt::format("{:016x}", fnv1a64(read_bytes(spec.base)));
  SweepPlan plan;
  plan.sweep_file = std::filesystem::absolute(spec.file).lexically_normal();
  plan.base = spec.base;
  for (const SweepAxis& a : spec.axes) plan.axis_keys.push_back(a.key);
  std::set<std::string> ids;
  for (const auto& values : points) {
    std::vector<std::string> lines;
    for (const KeyValue& kv : spec.set) lines.push_back(kv.key + "=" + kv.value);
    for (const KeyValue& kv : values) lines.push_back(kv.key + "=" + kv.value);
    std::sort(lines.begin(), lines.end());
    std::string canonical = "uavcosim sweep point v1\nbase " + base_hash + "\n";
    for (const std::string& line : lines) canonical += line + "\n";
    const std::string point = hex12(fnv1a64(canonical));
    std::uint64_t sumo_seed = base.sumo.seed, initial_seed = base.initial.seed;
    bool threads_set = false, overlap_set = false;
    const auto note_execution_key = [&](const KeyValue& kv) {
      threads_set = threads_set || kv.key == "run.threads";
      overlap_set = overlap_set || kv.key == "run.overlap_sumo";
    };
    for (const KeyValue& kv : spec.set) note_execution_key(kv);
    for (const KeyValue& kv : values) {
      if (kv.key == "sumo.seed") sumo_seed = seed_value(kv.value, kv.key);
      if (kv.key == "uav.initial_seed") initial_seed = seed_value(kv.value, kv.key);
      note_execution_key(kv);
    }
    for (int r = 0; r < spec.repetitions; ++r) {
      PlannedRun run;
      run.point = point;
      run.repetition = r;
      run.id = point + "-r" + std::to_string(r);
      run.axis_values = values;
      run.sumo_seed = sumo_seed + static_cast<std::uint64_t>(r);
      run.initial_seed = initial_seed + static_cast<std::uint64_t>(r);
      if (run.sumo_seed >= (1ULL << 31))
        throw SweepError(spec.file.string() + ": repetition " + std::to_string(r) + " would need sumo.seed = " +
                         std::to_string(run.sumo_seed) + ", above SUMO's 2^31 - 1");
      run.overrides = constant;
      for (const KeyValue& kv : values) run.overrides.push_back(kv.key + "=" + run_value(kv));
      // The seeds last: they win over an axis or [set] value of the same key.
      run.overrides.push_back("sumo.seed=" + std::to_string(run.sumo_seed));
      run.overrides.push_back("uav.initial_seed=" + std::to_string(run.initial_seed));
      // One thread per run, the loop's sequential order: the runs themselves fill the cores (outputs do
      // not depend on either key). Overlapping SUMO with the swarm in every run of N on N cores made
      // the runs compete for the cores: 0.78 of N× one run's throughput, against 0.88–0.92 this way
      // (docs/performance.md, Sweeps).
      if (!threads_set) run.overrides.push_back("run.threads=1");
      if (!overlap_set) run.overrides.push_back("run.overlap_sumo=false");
      if (!ids.insert(run.id).second)
        throw SweepError(spec.file.string() + ": two points of the sweep are the same run (" + run.id + ")");
      plan.runs.push_back(std::move(run));
    }
  }
  return plan;
}

namespace {

json plan_to_json(const SweepPlan& plan) {
  json runs = json::array();
  for (const PlannedRun& r : plan.runs) {
    json values = json::array();
    for (const KeyValue& kv : r.axis_values) values.push_back({kv.key, kv.value});
    runs.push_back({{"id", r.id},
                    {"point", r.point},
                    {"repetition", r.repetition},
                    {"axis_values", values},
                    {"sumo_seed", r.sumo_seed},
                    {"initial_seed", r.initial_seed},
                    {"overrides", r.overrides}});
  }
  return {{"format", "uavcosim sweep plan v1"},
          {"sweep_file", plan.sweep_file.string()},
          {"base", plan.base.string()},
          {"axis_keys", plan.axis_keys},
          {"runs", runs}};
}

std::string plan_csv(const SweepPlan& plan) {
  std::string out = "id,point,repetition";
  for (const std::string& k : plan.axis_keys) out += fmt::format(",{}", csv_field(k));
  out += ",sumo.seed,uav.initial_seed\n";
  for (const PlannedRun& r : plan.runs) {
    out += fmt::format("{},{},{}", r.id, r.point, r.repetition);
    for (const KeyValue& kv : r.axis_values) out += fmt::format(",{}", csv_field(display_value(kv.value)));
    out += fmt::format(",{},{}\n", r.sumo_seed, r.initial_seed);
  }
  return out;
}

}  // namespace

SweepPlan read_plan(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "plan.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw SweepError(dir.string() + ": not a sweep folder (no plan.json; `uavcosim sweep SWEEP.toml --out " + dir.string() +
                     "` makes one)");
  try {
    const json j = json::parse(read_bytes(file));
    if (j.at("format") != "uavcosim sweep plan v1") throw SweepError(file.string() + ": unknown plan format");
    SweepPlan plan;
    plan.sweep_file = j.at("sweep_file").get<std::string>();
    plan.base = j.at("base").get<std::string>();
    plan.axis_keys = j.at("axis_keys").get<std::vector<std::string>>();
    for (const json& r : j.at("runs")) {
      PlannedRun run;
      run.id = r.at("id").get<std::string>();
      run.point = r.at("point").get<std::string>();
      run.repetition = r.at("repetition").get<int>();
      for (const json& kv : r.at("axis_values")) run.axis_values.push_back({kv.at(0).get<std::string>(), kv.at(1).get<std::string>()});
      run.sumo_seed = r.at("sumo_seed").get<std::uint64_t>();
      run.initial_seed = r.at("initial_seed").get<std::uint64_t>();
      run.overrides = r.at("overrides").get<std::vector<std::string>>();
      plan.runs.push_back(std::move(run));
    }
    return plan;
  } catch (const json::exception& e) {
    throw SweepError(file.string() + ": does not read as a sweep plan: " + e.what());
  }
}

std::size_t write_plan(const SweepPlan& plan, const std::filesystem::path& dir) {
  std::error_code ec;
  std::size_t added = plan.runs.size();
  if (std::filesystem::exists(dir / "plan.json", ec)) {
    const SweepPlan old = read_plan(dir);
    std::set<std::string> ids;
    for (const PlannedRun& r : plan.runs) ids.insert(r.id);
    std::vector<std::string> lost;
    for (const PlannedRun& r : old.runs)
      if (ids.count(r.id) == 0) lost.push_back(r.id);
    if (!lost.empty())
      throw SweepError(fmt::format(
          "{}: this folder holds a sweep planned from {} with {} runs that {} does not plan (e.g. {}): the sweep "
          "file, its base scenario or their parameters changed. Use a new --out folder, or restore the sweep; a "
          "sweep may only be extended (new axis values or repetitions) in place",
          dir.string(), old.sweep_file.string(), lost.size(), plan.sweep_file.string(), lost.front()));
    added -= old.runs.size();
  }
  std::filesystem::create_directories(dir / "runs", ec);
  if (ec) throw SweepError("cannot create " + (dir / "runs").string() + ": " + ec.message());
  write_atomically(dir / "plan.json", fmt::format("{}\n", plan_to_json(plan).dump(1)));
  write_atomically(dir / "plan.csv", plan_csv(plan));
  return added;
}

}  // namespace cosim
