#pragma once
// Crowd keys as a scenario spells them (internal to cosim/src): `[crowd] <element>.<id>.<attribute> = value`
// in the file and `--set crowd.<element>.<id>.<attribute>=value`, read into CrowdOverride (route_overrides.h,
// which applies them to SUMO's files). Both spellings go through crowd_key and crowd_value_text, so they
// give the same keys, values and messages.

#include "cosim/route_overrides.h"

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cosim::detail {

// A crowd key's value as the XML attribute text: integers in decimal, floats in their shortest
// round-trip form (0.8 -> "0.8", 300.0 -> "300"), booleans as true/false, strings as they are.
std::string crowd_value_text(const toml::node& node, const std::string& where, const std::string& key);

// "crowd.<element>.<id>.<attribute>" from its dot-separated parts after "crowd": the element is the
// first, the attribute the last, the id what lies between (SUMO tags and attribute names have no dots,
// ids may).
CrowdOverride crowd_key(const std::vector<std::string>& parts, const std::string& where);

// The leaves of a [crowd] table as (dotted parts, value), e.g. personFlow.premium.number = 300.
void crowd_leaves(const toml::table& table, std::vector<std::string>& path, const std::filesystem::path& file,
                  std::vector<CrowdOverride>& out);

}  // namespace cosim::detail
