// `uavcosim plot` (plot_command.h): runs the Python plotting script on a run's or a sweep's folder.

#include "cosim/plot_command.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

extern char** environ;

namespace cosim {
namespace {

// $UAVCOSIM_PYTHON, else Debian's /usr/bin/python3, the interpreter Debian's python3-matplotlib is installed
// for (a python3 earlier on the PATH, say pyenv's, may not see it), else python3 on the PATH.
std::string python_interpreter() {
  if (const char* python = std::getenv("UAVCOSIM_PYTHON"); python != nullptr && *python != '\0') return python;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

// interpreter, script, folder, then the options the script takes (uavcosim_plot.py --help).
std::vector<std::string> plot_arguments(const PlotCommand& command) {
  std::vector<std::string> args = {python_interpreter(), plot_script().string(), command.dir.string()};
  if (command.animate) args.emplace_back("--animate");
  if (!command.times_s.empty()) {
    std::string times;
    for (const double t : command.times_s) {
      if (!times.empty()) times += ',';
      times += fmt::format("{}", t);
    }
    args.emplace_back("--times");
    args.push_back(times);
  }
  for (const auto& [option, value] : {std::pair{"--x", &command.x_key}, std::pair{"--by", &command.by_key},
                                      std::pair{"--window", &command.window}}) {
    if (value->empty()) continue;
    args.emplace_back(option);
    args.push_back(*value);
  }
  if (!command.out_dir.empty()) {
    args.emplace_back("--out");
    args.push_back(command.out_dir.string());
  }
  return args;
}

}  // namespace

std::filesystem::path plot_script() {
  if (const char* path = std::getenv("UAVCOSIM_PLOT_SCRIPT"); path != nullptr && *path != '\0') return path;
  return UAVCOSIM_PLOT_SCRIPT_DEFAULT;
}

int plot_command(const PlotCommand& command) {
  const std::filesystem::path script = plot_script();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) {
    fmt::print(stderr, "uavcosim plot: error: the plotting script {} is not there (set UAVCOSIM_PLOT_SCRIPT to "
               "cosim/plot/uavcosim_plot.py of a uavcosim source tree)\n", script.string());
    return kPlotMissingDependency;
  }
  std::vector<std::string> args = plot_arguments(command);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The script inherits stdout and stderr: its messages are the command's.
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, args.front().c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    fmt::print(stderr, "uavcosim plot: error: cannot run {}: {} (install Debian's python3 and python3-matplotlib: "
               "scripts/setup.sh; or set UAVCOSIM_PYTHON)\n", args.front(), std::strerror(error));
    return kPlotMissingDependency;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      fmt::print(stderr, "uavcosim plot: error: waitpid: {}\n", std::strerror(errno));
      return 1;
    }
  }
  if (WIFSIGNALED(status)) {
    fmt::print(stderr, "uavcosim plot: error: {} was killed by signal {}\n", script.string(), WTERMSIG(status));
    return 128 + WTERMSIG(status);
  }
  return WEXITSTATUS(status);
}

}  // namespace cosim
