#pragma once
// What the fuzz targets share: the input written to a file (the parsers read files), in a scratch folder
// of this process that also links the shipped files the seeds name, so that fuzzed scenarios reach the
// SUMO configuration, route files and users files behind them and not only "file not found".

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>

namespace cosim::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("uavcosim-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    const std::filesystem::path source = UAVCOSIM_SOURCE_DIR;
    // The seeds' neighbours (their .sumocfg, route, users and base scenario files); the fuzzed file's
    // own name (fuzz.toml, …) is none of theirs.
    for (const char* folder : {"routes/parade", "routes/paper", "tests/fixtures/crowd", "tests/fixtures/static", "tests/fixtures/walk"}) {
      std::error_code ec;
      for (const auto& entry : std::filesystem::directory_iterator(source / folder, ec)) {
        const auto name = entry.path().filename();
        std::filesystem::create_symlink(entry.path(), d / name, ec);
      }
    }
    return d;
  }();
  return dir;
}

/// The input as the file `name` in the scratch folder.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const char* name) {
  const auto path = scratch() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace cosim::fuzz
