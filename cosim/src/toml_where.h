#pragma once
// Reading TOML files for the scenario and sweep loaders (internal to cosim/src): where a value came from,
// for messages ("routes/parade/parade.toml:12:5"), and a file parsed with its errors named.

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

/// Parses a TOML file; a missing file or a syntax error is an `Error` naming the file (and line:column).
/// `kind` names the file in the message ("scenario file", "sweep file").
template <class Error>
toml::table parse_toml_file(const std::filesystem::path& file, const std::string& kind) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(name + ": " + kind + " not found (or not a regular file)");
  try {
    return toml::parse_file(name);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << name << ':' << e.source().begin.line << ':' << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw Error(msg.str());
  }
}

}  // namespace cosim::detail
