#pragma once
/// @file build_id.h
/// Which build of uavcosim produced a run: summary.json's `build_id` (docs/outputs.md). A sweep reuses a
/// run only when its build_id is the running binary's (docs/sweeps.md), so that one sweep.csv never
/// mixes results of two models.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace cosim {

/// The SHA-256 of `data` (FIPS 180-4), as 64 lowercase hex digits.
[[nodiscard]] std::string sha256_hex(std::string_view data);

/// The SHA-256 of the file `path`, as 64 lowercase hex digits. Throws std::runtime_error when it does not read.
[[nodiscard]] std::string sha256_file_hex(const std::filesystem::path& path);

/// This process's build: {"version": the CMake project version, "commit": git HEAD when it was built
/// ("unknown" outside a git checkout), "modified": whether tracked files differed from HEAD then,
/// "binary_sha256": the SHA-256 of the running executable (/proc/self/exe)}. Computed once per process
/// (the hash reads the executable, ~10 ms). Throws std::runtime_error when the executable does not read.
[[nodiscard]] const nlohmann::json& current_build_id();

/// Whether `recorded` (a summary.json's `build_id`; null when missing) is exactly current_build_id().
/// Missing or malformed is another build.
[[nodiscard]] bool is_current_build(const nlohmann::json& recorded);

/// One line for messages: `0.1.0, commit 2c90f04… (modified), binary sha256 1a2b3c4d…`; what of it is
/// there for a missing or malformed build_id ("no build_id (an older uavcosim)").
[[nodiscard]] std::string build_id_text(const nlohmann::json& build_id);

}  // namespace cosim
