// Crowd keys of a scenario: their names and values (crowd_keys.h).

#include "scenario/crowd_keys.h"

#include "cosim/scenario.h"
#include "toml_where.h"

#include <fmt/format.h>

#include <cmath>

namespace cosim::detail {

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

}  // namespace cosim::detail
