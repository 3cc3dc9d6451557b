#pragma once
/// @file sumo_common.h
/// What libsumo_source.cpp and libtraci_source.cpp share that calls neither library: checking a
/// SumoLaunch and turning it into SUMO's command line (so sumo-gui gets exactly the options libsumo gets).
/// Private to cosim/src.

#include "cosim/person_source.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cosim::detail {

/// Throws std::invalid_argument for a step length outside (0, 10] s or not a whole number of SUMO's
/// milliseconds, or a seed >= 2^31; SumoError when `launch.config` does not exist or is no regular file.
void check_launch(const SumoLaunch& launch);

/// Whether `args` sets SUMO option `name` ("--name value" or "--name=value").
[[nodiscard]] bool sets_option(const std::vector<std::string>& args, std::string_view name);

/// SUMO's command line for `launch`, without the program name: `-c CONFIG --step-length S --seed N`,
/// `--no-step-log true --duration-log.disable true` unless the extra arguments set those, then the extra
/// arguments.
[[nodiscard]] std::vector<std::string> sumo_arguments(const SumoLaunch& launch);

/// Whether `path` holds a whole image file: for PNG, one that ends with its IEND chunk; for any other
/// format, a non-empty file.
[[nodiscard]] bool image_file_complete(const std::filesystem::path& path);

}  // namespace cosim::detail
