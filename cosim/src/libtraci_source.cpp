/// @file libtraci_source.cpp
/// A live view: PersonSource over libtraci, attached to a sumo-gui process this file starts. What SUMO is
/// asked during a run is sumo_coupling.inc, compiled here against namespace `libtraci` (and in
/// libsumo_source.cpp against `libsumo`); this file adds starting, watching and stopping sumo-gui.
///
/// Things sumo-gui and libtraci 1.15 do that shape this file (/work/shared/notes/libsumo-1.15-facts.md,
/// and checked here under Xvfb):
/// - libsumo's own GUI mode is experimental in 1.15 (cannot start twice, exits the process without a
///   display), so sumo-gui runs as its own process with `--remote-port` and libtraci attaches to it.
/// - Without `--start` sumo-gui waits for a click; without `--quit-on-end` its window stays after close().
/// - A missing or dying server kills a libtraci client with SIGPIPE (exit 141) unless SIGPIPE is
///   ignored; libtraci's own retries print to stdout and wait 1 s each. So SIGPIPE is ignored and the
///   connection is retried here, 0 retries per init(), checking all the while that sumo-gui still runs.
/// - With no display sumo-gui exits at once ("FXApp::openDisplay: unable to open display"). DISPLAY is
///   checked, and its X server asked for a greeting, before anything starts.
/// - sumo-gui answers a configuration it cannot load with a dialog and waits, silently (nothing on
///   stdout, stderr or its error log): so the configuration is first loaded once in libsumo, which
///   gives the same error messages as a run without --gui.

#include "cosim/person_source.h"
#include "sumo_common.h"

#include <libsumo/libtraci.h>

namespace cosim {
namespace {
namespace sumo_api = ::libtraci;
}  // namespace
}  // namespace cosim
#include "sumo_coupling.inc"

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

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cosim {
namespace {

namespace fs = std::filesystem;

/// True while a TraciSource exists in this process (it uses libtraci's one default connection).
std::atomic<bool> g_traci_open{false};

constexpr const char* kDisplayHint =
    "On a machine without a display, run under a virtual one: xvfb-run -a uavcosim run … --gui "
    "(Debian package xvfb)";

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

/// The view settings sumo-gui loads (`-g`): a white background; UAV markers a constant size on screen
/// whatever the zoom, labelled with their id; persons a constant size too.
std::string view_settings(double delay_ms) {
  std::string xml = "<viewsettings>\n";
  xml += "    <scheme name=\"uavcosim\">\n";
  xml += "        <background backgroundColor=\"white\" showGrid=\"0\"/>\n";
  xml += "        <persons person_minSize=\"1.00\" person_exaggeration=\"1.00\" person_constantSize=\"1\"/>\n";
  xml += "        <pois poi_minSize=\"0.00\" poi_exaggeration=\"1.20\" poi_constantSize=\"1\" poiDetail=\"24\"";
  xml += " poiName_show=\"1\" poiName_size=\"40.00\" poiName_color=\"0,0,0\" poiName_bgColor=\"0,0,0,0\"";
  xml += " poiName_constantSize=\"1\" poiType_show=\"0\"/>\n";
  xml += "        <polys poly_minSize=\"0.00\" poly_exaggeration=\"1.00\" poly_constantSize=\"0\"";
  xml += " polyName_show=\"0\" polyType_show=\"0\"/>\n";
  xml += "    </scheme>\n";
  xml += fmt::format("    <delay value=\"{}\"/>\n", delay_ms);
  xml += "</viewsettings>\n";
  return xml;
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

/// sumo-gui, started by this process, its stdout and stderr in a log file.
class GuiProcess {
 public:
  GuiProcess(const std::string& program, const std::vector<std::string>& args, const fs::path& log) : program_(program) {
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
  GuiProcess(const GuiProcess&) = delete;
  GuiProcess& operator=(const GuiProcess&) = delete;
  ~GuiProcess() { stop(); }

  [[nodiscard]] pid_t pid() const { return pid_; }

  /// The exit status once it has ended (reaping it), else nullopt; waits up to `wait_ms` for it to end.
  std::optional<int> wait_exit(int wait_ms) {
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

  /// Waits for it to quit (it does once the connection closes: --quit-on-end), then terminates it.
  void stop() noexcept {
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

 private:
  std::string program_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

class TraciSource final : public SumoCoupling {
 public:
  TraciSource() : SumoCoupling(Reading::subscriptions) {
    if (g_traci_open.exchange(true)) {
      throw std::logic_error("open_sumo_gui: a sumo-gui connection is already open in this process");
    }
  }
  ~TraciSource() override {
    if (connected_) close_quietly();
    process_.reset();  // waits for sumo-gui to quit
    std::error_code ec;
    if (!folder_.empty()) fs::remove_all(folder_, ec);
    g_traci_open.store(false);
  }
  TraciSource(const TraciSource&) = delete;
  TraciSource& operator=(const TraciSource&) = delete;

  void start(const SumoLaunch& launch, const GuiOptions& gui) {
    enable_view(gui);
    // A folder of our own for the view settings and sumo-gui's output, removed with this object.
    std::string pattern = (fs::temp_directory_path() / "uavcosim-gui-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw SumoError(fmt::format("cannot create a folder in {}: {}", fs::temp_directory_path().string(), std::strerror(errno)));
    folder_ = pattern;
    log_ = folder_ / "sumo-gui.log";

    std::vector<std::string> args = detail::sumo_arguments(launch);
    const int port = free_port();
    args.insert(args.end(), {"--start", "--quit-on-end", "--remote-port", std::to_string(port), "--delay",
                             fmt::format("{}", gui.delay_ms)});
    if (!detail::sets_option(launch.extra_args, "window-size")) args.insert(args.end(), {"--window-size", "1280,900"});
    // A view settings file of the user's (extra_args) wins over ours.
    const bool own_settings = detail::sets_option(launch.extra_args, "gui-settings-file") ||
                              std::find(launch.extra_args.begin(), launch.extra_args.end(), "-g") != launch.extra_args.end();
    if (!own_settings) {
      const fs::path settings = folder_ / "view.xml";
      std::ofstream(settings) << view_settings(gui.delay_ms);
      args.insert(args.end(), {"-g", settings.string()});
    }
    process_ = std::make_unique<GuiProcess>(gui.program, args, log_);
    connect(port, gui);
    loaded();
  }

 protected:
  [[nodiscard]] std::string failure_context() const override {
    if (!process_) return {};
    // The socket closes a moment before the process can be reaped: give it half a second.
    const std::optional<int> status = process_->wait_exit(500);
    if (!status) return {};  // SUMO's own message says it all
    std::string text = fmt::format("; {} (pid {}) {}{}", program(), process_->pid(), describe_status(*status),
                                   WIFEXITED(*status) && WEXITSTATUS(*status) == 0 ? " (was its window closed?)" : "");
    const std::string output = tail_of(log_, 5);
    if (!output.empty()) text += fmt::format(", its last output:\n{}", output);
    return text;
  }

 private:
  [[nodiscard]] const std::string& program() const { return program_; }

  void connect(int port, const GuiOptions& gui) {
    program_ = gui.program;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(gui.startup_timeout_s);
    for (;;) {
      if (const std::optional<int> status = process_->wait_exit(0)) {
        const std::string output = tail_of(log_, 8);
        const bool display = output.find("display") != std::string::npos;
        throw SumoError(fmt::format("{} {} before it accepted the connection{}{}{}", gui.program, describe_status(*status),
                                    output.empty() ? "" : ":\n", output,
                                    display ? fmt::format("\n{}", kDisplayHint) : std::string()));
      }
      try {
        // 0 retries: libtraci's own retries print to stdout and sleep a second each.
        sumo_api::Simulation::init(port, 0, "localhost");
        connected_ = true;
        return;
      } catch (const std::exception&) {  // not listening yet
      }
      if (std::chrono::steady_clock::now() > deadline) {
        process_->stop();
        throw SumoError(fmt::format("{} did not accept a connection on port {} within {:g} s", gui.program, port,
                                    gui.startup_timeout_s));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  fs::path folder_, log_;
  std::unique_ptr<GuiProcess> process_;
  std::string program_;
  bool connected_ = false;
};

}  // namespace

void check_sumo_gui(const GuiOptions& gui) {
  // Negated so that NaN fails too.
  if (!(gui.delay_ms >= 0.0 && gui.delay_ms <= 1e7))
    throw std::invalid_argument(fmt::format("the GUI delay must be in [0, 1e7] ms, got {}", gui.delay_ms));
  if (!(gui.startup_timeout_s > 0.0)) throw std::invalid_argument("the GUI startup timeout must be > 0 s");
  if (!gui.screenshot.empty()) {
    if (gui.screenshot.filename().empty() || !gui.screenshot.has_extension())
      throw std::invalid_argument(
          fmt::format("--screenshot {}: give a file name with an image extension (.png)", gui.screenshot.string()));
    const fs::path folder = fs::absolute(gui.screenshot).parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
      throw std::invalid_argument(
          fmt::format("--screenshot {}: the folder {} does not exist", gui.screenshot.string(), folder.string()));
  }
  require_display();
}

std::unique_ptr<PersonSource> open_sumo_gui(const SumoLaunch& launch, const GuiOptions& gui) {
  check_sumo_gui(gui);
  detail::check_launch(launch);

  // Ignored for the rest of the process: libtraci writes to a socket sumo-gui may have closed.
  std::signal(SIGPIPE, SIG_IGN);
  // sumo-gui answers a refused configuration with a dialog and waits: have libsumo refuse it first.
  (void)open_libsumo(launch);

  GuiOptions options = gui;
  if (const char* program = std::getenv("UAVCOSIM_SUMO_GUI"); program != nullptr && *program != '\0') options.program = program;
  auto source = std::make_unique<TraciSource>();
  source->start(launch, options);
  return source;
}

}  // namespace cosim
