#pragma once
// Where a TOML value came from, for messages: "routes/parade/parade.toml:12:5". Shared by the scenario and
// sweep loaders (internal to cosim/src).

#include <toml++/toml.h>

#include <filesystem>
#include <sstream>
#include <string>

namespace cosim::detail {

inline std::string where_of(const std::filesystem::path& file, const toml::node& node) {
  const auto& src = node.source();
  std::ostringstream out;
  out << file.string();
  if (src.begin.line > 0) out << ':' << src.begin.line << ':' << src.begin.column;
  return out.str();
}

}  // namespace cosim::detail
