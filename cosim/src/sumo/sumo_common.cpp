#include "sumo/sumo_common.h"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace cosim::detail {

void check_launch(const SumoLaunch& launch) {
  // Negated so that NaN fails too.
  if (!(launch.step_length_s > 0.0 && launch.step_length_s <= 10.0)) {
    throw std::invalid_argument(
        fmt::format("SumoLaunch.step_length_s must be in (0, 10] s, got {}", launch.step_length_s));
  }
  // SUMO keeps time as integer milliseconds: any other step would silently be rounded.
  const double step_ms = launch.step_length_s * 1000.0;
  if (std::abs(step_ms - std::round(step_ms)) > 1e-6) {
    throw std::invalid_argument(fmt::format(
        "SumoLaunch.step_length_s must be a multiple of SUMO's 1 ms time resolution, got {}",
        launch.step_length_s));
  }
  // SUMO reads --seed as a signed 32-bit int.
  if (launch.seed >= (std::uint64_t{1} << 31)) {
    throw std::invalid_argument(fmt::format("SumoLaunch.seed must be < 2^31, got {}", launch.seed));
  }
  // SUMO's own message for this ("Could not access configuration") does not say why; say it here.
  std::error_code ec;
  const auto status = std::filesystem::status(launch.config, ec);
  if (!std::filesystem::exists(status)) {
    throw SumoError(fmt::format("SUMO configuration '{}' does not exist (absolute: '{}')", launch.config.string(),
                                std::filesystem::absolute(launch.config, ec).string()));
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw SumoError(fmt::format("SUMO configuration '{}' is not a regular file", launch.config.string()));
  }
}

bool sets_option(const std::vector<std::string>& args, std::string_view name) {
  for (const std::string& arg : args) {
    const std::string_view text = arg;
    if (text.starts_with("--") && text.substr(2).starts_with(name)) {
      const std::string_view rest = text.substr(2 + name.size());
      if (rest.empty() || rest.front() == '=') return true;
    }
  }
  return false;
}

std::vector<std::string> sumo_arguments(const SumoLaunch& launch) {
  std::vector<std::string> args{
      "-c", launch.config.string(),
      "--step-length", fmt::format("{}", launch.step_length_s),  // Shortest text that round-trips.
      "--seed", fmt::format("{}", launch.seed),
  };
  // Quiet on stdout when all is well (warnings and errors still go to stderr), unless the user asks
  // otherwise: SUMO refuses an option given twice on the command line.
  for (const char* quiet : {"no-step-log", "duration-log.disable"}) {
    if (!sets_option(launch.extra_args, quiet)) {
      args.push_back(std::string("--") + quiet);
      args.emplace_back("true");
    }
  }
  // Last; a clash with --step-length or --seed gets SUMO's clear "A value for the option 'seed' was already set".
  args.insert(args.end(), launch.extra_args.begin(), launch.extra_args.end());
  return args;
}

bool image_file_complete(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size == 0) return false;
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png") return true;
  // A PNG ends with the 12 bytes of its IEND chunk: length 0, "IEND", CRC ae 42 60 82.
  constexpr std::array<unsigned char, 12> iend{0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  if (size < iend.size()) return false;
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(size - iend.size()));
  std::array<char, 12> tail{};
  if (!in.read(tail.data(), static_cast<std::streamsize>(tail.size()))) return false;
  for (std::size_t i = 0; i < iend.size(); ++i)
    if (static_cast<unsigned char>(tail[i]) != iend[i]) return false;
  return true;
}

}  // namespace cosim::detail
