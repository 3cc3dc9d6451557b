#pragma once
/// @file sumo_gui_process.h
/// The sumo-gui process of a live view (internal to cosim/src), without libtraci: checking the X display
/// before anything starts, a free port for `--remote-port`, starting sumo-gui with its output in a log
/// file, watching and stopping it, and saying how it ended. libtraci_source.cpp connects to it.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim::detail {

/// How to get a display, appended to the messages of a missing one.
inline constexpr const char* kDisplayHint =
    "On a machine without a display, run under a virtual one: xvfb-run -a uavcosim run … --gui "
    "(Debian package xvfb)";

/// Fails at once, saying how to get a display, unless DISPLAY names an X server that answers.
void require_display();

/// A TCP port nobody listens on now (the kernel's choice for port 0), for sumo-gui's --remote-port.
int free_port();

/// The last `max_lines` lines of a text file ("" when it cannot be read).
std::string tail_of(const std::filesystem::path& file, int max_lines);

/// How a process with wait status `status` ended ("exited with code 1", "was killed by signal 9 (SIGKILL)").
std::string describe_status(int status);

/// sumo-gui, started by this process, its stdout and stderr in a log file.
class GuiProcess {
 public:
  /// Starts `program` with `args`; throws SumoError when it cannot be started (e.g. not on the PATH).
  GuiProcess(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& log);
  GuiProcess(const GuiProcess&) = delete;
  GuiProcess& operator=(const GuiProcess&) = delete;
  ~GuiProcess() { stop(); }

  [[nodiscard]] pid_t pid() const { return pid_; }

  /// The exit status once it has ended (reaping it), else nullopt; waits up to `wait_ms` for it to end.
  std::optional<int> wait_exit(int wait_ms);

  /// Waits for it to quit (it does once the connection closes: --quit-on-end), then terminates it.
  void stop() noexcept;

 private:
  std::string program_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace cosim::detail
