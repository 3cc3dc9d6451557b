#pragma once
// Shared helpers of the co-simulation tests: paths, running the uavcosim binary, reading outputs.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace cosim::testing {

/// UAVCOSIM_REQUIRE_ALL=1 (CI sets it, .ci/run): a test that cannot run here is a failure, not a skip, so
/// that a machine missing a tool cannot pass the suite with parts of it unseen.
inline bool require_all() {
  const char* value = std::getenv("UAVCOSIM_REQUIRE_ALL");
  return value != nullptr && std::string(value) == "1";
}

/// Skips the current test with `reason` (a std::string), or fails it with the same reason under
/// UAVCOSIM_REQUIRE_ALL=1. Returns from the test body either way.
#define UAVCOSIM_SKIP_OR_FAIL(reason)                                                               \
  do {                                                                                              \
    const std::string uavcosim_skip_reason_ = (reason);                                             \
    if (::cosim::testing::require_all()) GTEST_FAIL() << "UAVCOSIM_REQUIRE_ALL=1 and this test cannot run: " << uavcosim_skip_reason_; \
    GTEST_SKIP() << uavcosim_skip_reason_;                                                          \
  } while (false)

inline std::filesystem::path source_dir() { return UAVCOSIM_SOURCE_DIR; }
inline std::filesystem::path fixture(const std::string& relative) { return source_dir() / "tests/fixtures" / relative; }

/// This test process's scratch folder, removed when the process ends (set UAVCOSIM_KEEP_TEST_OUTPUT
/// to keep it for inspection).
inline const std::filesystem::path& scratch_root() {
  struct Root {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("uavcosim-test-" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      if (std::getenv("UAVCOSIM_KEEP_TEST_OUTPUT") == nullptr) std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

/// A fresh empty folder in the scratch folder, unique per test.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = scratch_root() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout, and stderr unless asked not to
};

/// Runs a shell command; `output` has whatever it prints to stdout (redirect stderr into it yourself).
inline CommandResult run_command(const std::string& command) {
  CommandResult result;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

/// The uavcosim binary, quoted for the shell.
inline std::string uavcosim_command() { return std::string("'") + UAVCOSIM_BINARY + "'"; }

/// Runs the uavcosim binary with `args` (already shell-quoted where needed); `output` has its stdout and,
/// unless `stderr_too` is false, its stderr.
inline CommandResult run_uavcosim(const std::string& args, bool stderr_too = true) {
  return run_command(uavcosim_command() + " " + args + (stderr_too ? " 2>&1" : " 2>/dev/null"));
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(read_text(path)); }

/// A CSV as rows of fields (header first).
inline std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream cells(line);
    while (std::getline(cells, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

/// True when `dir` holds a summary.json that says the run completed.
inline bool has_complete_summary(const std::filesystem::path& dir) {
  const auto path = dir / "summary.json";
  if (!std::filesystem::exists(path)) return false;
  try {
    return read_json(path).value("status", "") == "complete";
  } catch (...) {
    return false;
  }
}

/// Writes `text` to `dir/name` and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace cosim::testing
