#pragma once
// Reading TOML files for the scenario and sweep loaders (internal to cosim/src): where a value came from,
// for messages ("routes/parade/parade.toml:12:5"), and a file parsed with its errors named.

#include <toml++/toml.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

namespace cosim::detail {

inline std::string where_of(const std::filesystem::path& file, const toml::node& node) {
  const auto& src = node.source();
  std::ostringstream out;
  out << file.string();
  if (src.begin.line > 0) out << ':' << src.begin.line << ':' << src.begin.column;
  return out.str();
}

/// The first character of `text` that TOML 1.0 allows only inside a string or a comment, a non-ASCII one,
/// found outside both: "LINE:COLUMN: …", or "" when there is none. toml++ 3.3.0 (Debian 12) reaches
/// TOML_UNREACHABLE (undefined behaviour: a crash, or worse in a release build) on a bare character in
/// U+FB26-U+FEFE where a key belongs (found by fuzzing, docs/testing.md), so every TOML text is scanned
/// before toml++ sees it. Outside strings and comments TOML 1.0 has ASCII only (bare keys, numbers, dates,
/// punctuation), so refusing every non-ASCII byte there refuses nothing valid. A leading UTF-8 byte
/// order mark is allowed, as toml++ skips it.
inline std::string toml_non_ascii_outside_strings(std::string_view text) {
  enum class In { code, comment, basic, literal, multi_basic, multi_literal } in = In::code;
  std::size_t line = 1, line_start = 0, i = 0;
  if (text.starts_with("\xEF\xBB\xBF")) i = 3;
  const auto at = [&](std::size_t k, std::string_view what) { return text.substr(k, what.size()) == what; };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
      if (in == In::comment || in == In::basic || in == In::literal) in = In::code;  // these end at the line's end
      ++i;
      continue;
    }
    switch (in) {
      case In::code:
        if (static_cast<unsigned char>(c) >= 0x80) {
          // The column in characters (UTF-8 lead bytes), as toml++ counts them.
          std::size_t column = 1;
          for (std::size_t k = line_start; k < i; ++k) column += (static_cast<unsigned char>(text[k]) & 0xC0) != 0x80 ? 1 : 0;
          std::uint32_t code = static_cast<unsigned char>(c);
          const std::size_t length = code >= 0xF0 ? 4 : code >= 0xE0 ? 3 : code >= 0xC0 ? 2 : 1;
          code &= length == 4 ? 0x07 : length == 3 ? 0x0F : length == 2 ? 0x1F : 0xFF;
          for (std::size_t k = 1; k < length && i + k < text.size(); ++k) code = (code << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
          char hex[16];
          std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(code));
          return std::to_string(line) + ":" + std::to_string(column) + ": the character " + hex +
                 " outside a string or comment (TOML allows only ASCII there: quote a key or value that has it)";
        }
        if (c == '#') {
          in = In::comment;
        } else if (at(i, "\"\"\"")) {
          in = In::multi_basic;
          i += 2;
        } else if (at(i, "\'\'\'")) {
          in = In::multi_literal;
          i += 2;
        } else if (c == '"') {
          in = In::basic;
        } else if (c == '\'') {
          in = In::literal;
        }
        break;
      case In::comment:
        break;
      case In::basic:
      case In::multi_basic:
        if (c == '\\') {
          ++i;  // the escaped character (a newline after it is counted when multi-line strings end a line so)
          if (i < text.size() && text[i] == '\n') continue;
        } else if (in == In::basic && c == '"') {
          in = In::code;
        } else if (in == In::multi_basic && at(i, "\"\"\"")) {
          // Up to two more quotes belong to the string ("""a""""" is a"").
          i += 3;
          for (int extra = 0; extra < 2 && i < text.size() && text[i] == '"'; ++extra) ++i;
          in = In::code;
          continue;
        }
        break;
      case In::literal:
        if (c == '\'') in = In::code;
        break;
      case In::multi_literal:
        if (at(i, "\'\'\'")) {
          i += 3;
          for (int extra = 0; extra < 2 && i < text.size() && text[i] == '\''; ++extra) ++i;
          in = In::code;
          continue;
        }
        break;
    }
    ++i;
  }
  return {};
}

/// toml::parse of `text`, with the scan above first: its finding is a toml::parse_error like toml++'s own.
inline toml::table parse_toml_text(std::string_view text, std::string_view source_path = {}) {
  if (const std::string problem = toml_non_ascii_outside_strings(text); !problem.empty()) {
    const std::size_t colon = problem.find(':'), second = problem.find(':', colon + 1);
    const toml::source_position position{static_cast<toml::source_index>(std::stoul(problem.substr(0, colon))),
                                         static_cast<toml::source_index>(std::stoul(problem.substr(colon + 1, second - colon - 1)))};
    throw toml::parse_error(problem.substr(second + 2).c_str(), position,
                            source_path.empty() ? toml::source_path_ptr{} : std::make_shared<const std::string>(source_path));
  }
  return toml::parse(text, source_path);
}

/// Parses a TOML file; a missing file or a syntax error is an `Error` naming the file (and line:column).
/// `kind` names the file in the message ("scenario file", "sweep file").
template <class Error>
toml::table parse_toml_file(const std::filesystem::path& file, const std::string& kind) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(name + ": " + kind + " not found (or not a regular file)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(name + ": cannot read the " + kind);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parse_toml_text(text.str(), name);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << name << ':' << e.source().begin.line << ':' << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw Error(msg.str());
  }
}

}  // namespace cosim::detail
