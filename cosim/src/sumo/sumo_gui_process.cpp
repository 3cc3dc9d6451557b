/// @file sumo_gui_process.cpp
/// Starting, watching and stopping sumo-gui, and checking the X display first (sumo_gui_process.h).
/// No libtraci here: what sumo-gui is asked is libtraci_source.cpp's.

#include "sumo/sumo_gui_process.h"

#include "cosim/person_source.h"

#include <fmt/format.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

namespace cosim::detail {
namespace {

namespace fs = std::filesystem;

/// Connects to the X server of `display` (":N", ":N.S", "unix:N", "host:N") and waits up to `timeout_ms`
/// for an answer to a connection setup. Returns "" when something answered, else what went wrong
/// (nothing listens, or silence). A DISPLAY it cannot parse is left to sumo-gui ("").
std::string probe_x_display(const std::string& display, int timeout_ms) {
  const std::size_t colon = display.rfind(':');
  if (colon == std::string::npos) return {};
  const std::string host = display.substr(0, colon);
  const std::string rest = display.substr(colon + 1);
  char* end = nullptr;
  const long number = std::strtol(rest.c_str(), &end, 10);
  if (end == rest.c_str() || number < 0 || number > 65535 - 6000) return {};
  if (host.find('/') != std::string::npos) return {};  // e.g. a launchd socket path: leave it to sumo-gui

  int fd = -1;
  std::string where;
  if (host.empty() || host == "unix") {
    // Local displays listen on the abstract socket "@/tmp/.X11-unix/XN" and on the file of that name.
    const std::string path = fmt::format("/tmp/.X11-unix/X{}", number);
    where = path;
    for (const bool abstract : {true, false}) {
      fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
      if (fd < 0) return fmt::format("cannot create a socket: {}", std::strerror(errno));
      sockaddr_un address{};
      address.sun_family = AF_UNIX;
      const std::size_t offset = abstract ? 1 : 0;
      std::memcpy(address.sun_path + offset, path.data(), path.size());
      const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + offset + path.size());
      if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), length) == 0) break;
      ::close(fd);
      fd = -1;
    }
    if (fd < 0) return fmt::format("nothing listens on {}", where);
  } else {
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(6000 + number);
    where = host + ":" + port;
    if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || found == nullptr)
      return fmt::format("cannot resolve host '{}'", host);
    for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
      fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
      if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
        ::close(fd);
        fd = -1;
      }
    }
    ::freeaddrinfo(found);
    if (fd < 0) return fmt::format("nothing listens on {}", where);
  }
  // The X11 connection setup: little-endian, protocol 11.0, no authorization.
  const std::array<unsigned char, 12> setup{'l', 0, 11, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::string problem;
  if (::send(fd, setup.data(), setup.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(setup.size())) {
    problem = fmt::format("cannot write to {}: {}", where, std::strerror(errno));
  } else {
    // Any answer will do, even a closed connection: the server is alive, and sumo-gui's own attempt
    // (failing at once, with its message) tells the rest. Only silence is caught here.
    pollfd p{fd, POLLIN, 0};
    int ready = 0;
    do {
      ready = ::poll(&p, 1, timeout_ms);
    } while (ready < 0 && errno == EINTR);
    if (ready == 0) problem = fmt::format("the X server at {} did not answer within {} ms", where, timeout_ms);
  }
  ::close(fd);
  return problem;
}

}  // namespace

/// Fails at once, saying how to get a display, unless DISPLAY names an X server that answers.
void require_display() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw SumoError(fmt::format("--gui needs an X display for sumo-gui, and DISPLAY is not set. {}", kDisplayHint));
  const std::string problem = probe_x_display(display, 2000);
  if (!problem.empty())
    throw SumoError(fmt::format("--gui needs an X display for sumo-gui, and DISPLAY='{}' does not answer ({}). {}",
                                display, problem, kDisplayHint));
}

/// A TCP port nobody listens on now (the kernel's choice for port 0), for sumo-gui's --remote-port.
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw SumoError(fmt::format("cannot create a socket: {}", std::strerror(errno)));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    const std::string error = std::strerror(errno);
    ::close(fd);
    throw SumoError("cannot find a free TCP port for sumo-gui: " + error);
  }
  ::close(fd);
  return ntohs(address.sin_port);
}

/// The last `max_lines` lines of a text file ("" when it cannot be read).
std::string tail_of(const fs::path& file, int max_lines) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (lines.size() > static_cast<std::size_t>(max_lines)) lines.erase(lines.begin());
  }
  std::string text;
  for (const std::string& l : lines) {
    if (!text.empty()) text += '\n';
    text += l;
  }
  return text;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    return fmt::format("was killed by signal {}{}", sig, name != nullptr ? fmt::format(" (SIG{})", name) : std::string());
  }
  return fmt::format("ended (status {})", status);
}


GuiProcess::GuiProcess(const std::string& program, const std::vector<std::string>& args, const fs::path& log)
    : program_(program) {
  std::vector<std::string> argv_text{program};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw SumoError(fmt::format("cannot create {}: {}", log.string(), std::strerror(errno)));
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  int exec_pipe[2] = {-1, -1};  // the child writes errno here when exec fails; closes on exec
  if (null_fd < 0 || ::pipe2(exec_pipe, O_CLOEXEC) != 0) {
    const std::string error = std::strerror(errno);
    ::close(log_fd);
    if (null_fd >= 0) ::close(null_fd);
    throw SumoError("cannot start " + program + ": " + error);
  }
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) {
    // The child: only async-signal-safe calls until exec.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // sumo-gui goes when this process does (e.g. killed)
    if (::getppid() != parent) ::_exit(127);
    ::signal(SIGPIPE, SIG_DFL);  // ignored here (libtraci), restored for sumo-gui
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execvp(argv[0], argv.data());
    const int error = errno;
    (void)!::write(exec_pipe[1], &error, sizeof error);
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(log_fd);
  ::close(null_fd);
  ::close(exec_pipe[1]);
  if (pid_ < 0) {
    ::close(exec_pipe[0]);
    throw SumoError(fmt::format("cannot start {}: {}", program, std::strerror(fork_errno)));
  }
  int exec_errno = 0;
  ssize_t got = 0;
  do {
    got = ::read(exec_pipe[0], &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);
  ::close(exec_pipe[0]);
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    (void)wait_exit(1000);
    throw SumoError(fmt::format("cannot start {}: {} (sumo-gui comes with Debian's sumo package)", program,
                                std::strerror(exec_errno)));
  }
}

std::optional<int> GuiProcess::wait_exit(int wait_ms) {
  for (int waited = 0;; waited += 10) {
    if (status_) return status_;
    int status = 0;
    const pid_t got = ::waitpid(pid_, &status, WNOHANG);
    if (got == pid_) {
      status_ = status;
      return status_;
    }
    if (got < 0 && errno != EINTR) return std::nullopt;
    if (waited >= wait_ms) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void GuiProcess::stop() noexcept {
  if (pid_ <= 0) return;
  if (!wait_exit(5000)) {
    ::kill(pid_, SIGTERM);
    if (!wait_exit(2000)) {
      ::kill(pid_, SIGKILL);
      (void)wait_exit(2000);
    }
  }
  pid_ = -1;
}

}  // namespace cosim::detail
