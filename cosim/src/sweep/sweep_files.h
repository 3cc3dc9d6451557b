#pragma once
// The file helpers of the sweep's writers (plan and collect; internal to cosim/src): a CSV field, and a
// file written through a temporary and a rename, so that a reader sees the old file or the new one.

#include "cosim/sweep.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace cosim::detail {

inline std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

inline void write_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw SweepError("cannot write " + temporary.string());
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw SweepError("cannot rename " + temporary.string() + " to " + file.string() + ": " + ec.message());
}

}  // namespace cosim::detail
