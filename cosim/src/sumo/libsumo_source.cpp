/// @file libsumo_source.cpp
/// PersonSource over libsumo (SUMO inside this process). The only translation unit that includes libsumo.
/// What SUMO is asked during a run is sumo_coupling.inc, compiled here against namespace `libsumo` (and
/// in libtraci_source.cpp against `libtraci`); this file adds loading and closing libsumo.
///
/// Things libsumo 1.15 does that shape this file (see /work/shared/notes/libsumo-1.15-facts.md):
/// - A failed `Simulation::load` sometimes throws the diagnosis itself (a route file's unknown edge, the XML
///   parser's message with file and line) but sometimes only a placeholder ("Process Error" for a missing net
///   file, "Could not parse commandline options." for a bad option) while the diagnosis ("Error: File '…' is
///   not accessible (No such file or directory).") goes to stderr only. So stderr is captured during load,
///   replayed unchanged (warnings stay visible), and its "Error:" lines plus any non-placeholder exception
///   text become the SumoError message.
/// - A load that throws may still leave a half-built network loaded (unknown edge in a route file, malformed
///   route XML): any load exception is fatal and is followed by `close()`.
/// - libsumo holds one simulation per process: a process-wide flag refuses a second open.

#include "cosim/person_source.h"
#include "sumo/sumo_common.h"

#include <libsumo/libsumo.h>

namespace cosim {
namespace {
namespace sumo_api = ::libsumo;
}  // namespace
}  // namespace cosim
#include "sumo/sumo_coupling.inc"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string_view>
#include <system_error>
#include <utility>

namespace cosim {
namespace {

std::string without_error_lines(std::string_view text);

/// True while a LibsumoSource exists in this process (libsumo's simulation is a process-wide singleton).
std::atomic<bool> g_libsumo_open{false};

/// SUMO's warnings that are known to be harmless here, each with the note that replaces it. SUMO 1.15
/// deprecates ignore-accidents, yet it is still what skips the O(n²) person collision check (27× faster
/// at 5,000 walkers, docs/crowds.md), and its advice, collision.action none, runs the check anyway.
struct KnownWarning {
  std::string_view text;  ///< A part of SUMO's warning line.
  std::string_view note;  ///< Our one line instead.
};
constexpr KnownWarning kKnownWarnings[] = {
    {"The option 'ignore-accidents' is deprecated",
     "SUMO's --ignore-accidents is deprecated in 1.15 but still skips the O(n²) collision check; harmless here "
     "(docs/crowds.md)"},
};

/// The notes of the known warnings filtered since the last take_sumo_notes() (each once).
std::vector<std::string> g_sumo_notes;

/// `text` less SUMO's "Warning: " lines that kKnownWarnings lists, whose notes go to g_sumo_notes.
std::string without_known_warnings(std::string_view text) {
  std::string kept;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end == std::string_view::npos ? text.size() : end + 1);
    text.remove_prefix(line.size());
    const KnownWarning* known = nullptr;
    if (line.starts_with("Warning: "))
      for (const KnownWarning& k : kKnownWarnings)
        if (line.find(k.text) != std::string_view::npos) known = &k;
    if (known == nullptr) {
      kept += line;
    } else if (std::find(g_sumo_notes.begin(), g_sumo_notes.end(), known->note) == g_sumo_notes.end()) {
      g_sumo_notes.emplace_back(known->note);
    }
  }
  return kept;
}

/// Redirects this process's stderr (fd 2) into an anonymous temporary file until `finish()`, which restores
/// fd 2, writes the captured text to it (so no warning SUMO gave is lost, but for the known-harmless ones of
/// kKnownWarnings, whose notes take_sumo_notes() hands to the caller) and returns the text. When the
/// load failed, its "Error:" lines are left out of the replay: they travel in the SumoError instead, so a
/// user reads each error once.
/// Why fd-level and not `--error-log`: SUMO's option-parsing errors are printed before the error log is
/// opened, and an error log would stay open (and grow with warnings) for the whole run.
/// Text other threads write to stderr meanwhile is captured and replayed as well.
class StderrCapture {
 public:
  StderrCapture() {
    std::cerr.flush();
    std::fflush(stderr);
    file_ = std::tmpfile();
    if (file_ == nullptr) return;  // No capture: SUMO's text still reaches stderr, just not the message.
    saved_fd_ = ::dup(STDERR_FILENO);
    if (saved_fd_ < 0 || ::dup2(::fileno(file_), STDERR_FILENO) < 0) {
      if (saved_fd_ >= 0) ::close(saved_fd_);
      saved_fd_ = -1;
      std::fclose(file_);
      file_ = nullptr;
    }
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture() { (void)finish(); }

  std::string finish(bool keep_errors_for_the_exception = false) {
    std::string text;
    if (file_ == nullptr) return text;
    std::cerr.flush();
    std::fflush(stderr);
    ::dup2(saved_fd_, STDERR_FILENO);
    ::close(saved_fd_);
    saved_fd_ = -1;
    std::rewind(file_);
    char buffer[4096];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file_)) > 0) text.append(buffer, got);
    std::fclose(file_);
    file_ = nullptr;
    const std::string replay = without_known_warnings(keep_errors_for_the_exception ? without_error_lines(text) : text);
    if (!replay.empty()) {
      std::fwrite(replay.data(), 1, replay.size(), stderr);
      std::fflush(stderr);
    }
    return text;
  }

 private:
  std::FILE* file_ = nullptr;
  int saved_fd_ = -1;
};

/// The errors SUMO printed: each "Error: …" line (without the prefix) with its continuation lines (SUMO
/// indents those by one space, e.g. " In file 'x.rou.xml'" / " At line/column 8/3.").
std::string error_lines(std::string_view text) {
  constexpr std::string_view prefix = "Error: ";
  std::string errors;
  bool in_error = false;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.starts_with(prefix)) {
      line.remove_prefix(prefix.size());
      // "Quitting (on error)." only says that an error happened before.
      in_error = !line.starts_with("Quitting");
      if (!in_error) continue;
      if (!errors.empty()) errors += '\n';
      errors += line;
    } else if (in_error && line.starts_with(' ')) {
      errors += '\n';
      errors += line;
    } else {
      in_error = false;
    }
  }
  return errors;
}

/// `text` less what error_lines() takes from it (the "Error: …" lines and their continuation lines).
std::string without_error_lines(std::string_view text) {
  std::string kept;
  bool in_error = false;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end == std::string_view::npos ? text.size() : end + 1);
    text.remove_prefix(line.size());
    if (line.starts_with("Error: ")) {
      in_error = true;
    } else if (!(in_error && line.starts_with(' '))) {
      in_error = false;
      kept += line;
    }
  }
  return kept;
}

class LibsumoSource final : public SumoCoupling {
 public:
  /// Claims the process's libsumo; throws std::logic_error when another LibsumoSource holds it.
  LibsumoSource() : SumoCoupling(Reading::departed) {
    if (g_libsumo_open.exchange(true)) {
      throw std::logic_error(
          "open_libsumo: a libsumo simulation is already open in this process (libsumo allows one at a time)");
    }
  }
  ~LibsumoSource() override {
    close_quietly();
    g_libsumo_open.store(false);
  }
  LibsumoSource(const LibsumoSource&) = delete;
  LibsumoSource& operator=(const LibsumoSource&) = delete;

  /// Loads SUMO; on failure throws SumoError naming `config` with SUMO's error lines. The caller destroys
  /// `*this` then, which closes whatever SUMO half-loaded.
  void load(const std::filesystem::path& config, const std::vector<std::string>& args) {
    StderrCapture capture;
    std::string exception_text;
    try {
      libsumo::Simulation::load(args);
    } catch (const std::exception& e) {
      exception_text = e.what();
      if (exception_text.empty()) exception_text = "unknown error";
    }
    const std::string printed = capture.finish(/*keep_errors_for_the_exception=*/!exception_text.empty());
    if (exception_text.empty()) {
      loaded();
      return;
    }
    close_quietly();  // A throwing load may leave a network loaded (facts note): never run half a scenario.
    std::string errors = error_lines(printed);
    // The exception text sometimes is the diagnosis itself (e.g. a route parser message); keep it unless the
    // printed lines already say it or it is one of SUMO's generic placeholders.
    const bool generic = exception_text == "Process Error" ||
                         exception_text.starts_with("Could not parse commandline options");
    if (errors.find(exception_text) == std::string::npos && !(generic && !errors.empty())) {
      if (!errors.empty()) errors += '\n';
      errors += exception_text;
    }
    while (!errors.empty() && std::isspace(static_cast<unsigned char>(errors.back())) != 0) errors.pop_back();
    throw SumoError(fmt::format("SUMO could not load '{}':\n{}", config.string(), errors));
  }
};

}  // namespace

std::string libsumo_version() { return libsumo::Simulation::getVersion().second; }

std::vector<std::string> take_sumo_notes() { return std::exchange(g_sumo_notes, {}); }

std::unique_ptr<PersonSource> open_libsumo(const SumoLaunch& launch) {
  detail::check_launch(launch);
  const std::vector<std::string> args = detail::sumo_arguments(launch);
  auto source = std::make_unique<LibsumoSource>();  // Throws logic_error while another is open.
  source->load(launch.config, args);                // On throw, ~LibsumoSource closes SUMO.
  return source;
}

}  // namespace cosim
