#pragma once
/// @file person_source.h
/// The co-simulation's only view of SUMO: an abstract source of walking persons.
///
/// Why an interface: libsumo (in-process) and libtraci (a socket to a running `sumo-gui`) expose the same
/// API, so the co-simulation talks to this interface and never to either library. The SUMO side is one
/// piece of code, `cosim/src/sumo/sumo_coupling.inc`, compiled twice: once by `libsumo_source.cpp` (the
/// only translation unit that includes libsumo) against namespace `libsumo`, once by `libtraci_source.cpp`
/// against namespace `libtraci`; each adds how SUMO is started and stopped, and libtraci_source.cpp the
/// live view that draws the swarm in sumo-gui (live_view.h).
/// Fixed users from a CSV file are one more source without SUMO (`static_source.h`);
/// `open_person_source` (cosim.h) opens the one a scenario names.
/// libsumo holds one simulation per process: `open_libsumo` refuses a second while one is open.
/// A source is used from one thread at a time (libsumo and libtraci are not thread safe).

#include "cosim/live_view.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {

/// Raised when SUMO refuses to load or step; `what()` carries SUMO's own error text.
class SumoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How to start SUMO.
struct SumoLaunch {
  std::filesystem::path config;         ///< The `.sumocfg` file (absolute, or relative to the working dir).
  double step_length_s = 0.1;           ///< SUMO step length [s], (0, 10].
  std::uint64_t seed = 42;              ///< SUMO's random seed (`--seed`), < 2^31.
  /// Further SUMO command-line arguments, passed verbatim after ours. They may turn SUMO's step and duration
  /// logs back on (`--no-step-log false`), but not repeat `--step-length` or `--seed`: SUMO refuses an
  /// option set twice.
  std::vector<std::string> extra_args;
};

/// A running SUMO simulation seen as walking persons.
class PersonSource {
 public:
  virtual ~PersonSource() = default;
  PersonSource() = default;
  PersonSource(const PersonSource&) = delete;
  PersonSource& operator=(const PersonSource&) = delete;

  /// Advances SUMO by one step of `step_length_s()`.
  virtual void step() = 0;
  /// SUMO's current simulated time [s].
  [[nodiscard]] virtual double time_s() const = 0;
  /// SUMO's step length [s].
  [[nodiscard]] virtual double step_length_s() const = 0;
  /// SUMO's lower bound on the persons and vehicles still to run (`getMinExpectedNumber`): 0 exactly when
  /// the scenario is over. Only a bound: SUMO 1.15 undercounts persons waiting to depart (3 walking and
  /// 3 due at t = 5 s give 4 at t = 1 s), so do not use it as a head count.
  [[nodiscard]] virtual int expected_remaining() const = 0;
  /// Ids of the persons now walking (departed, not arrived), in SUMO's order, and their positions
  /// [m] in SUMO's network frame (2 x n). Both outputs are overwritten.
  virtual void read_persons(std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) = 0;
  /// The vType id of a walking person.
  [[nodiscard]] virtual std::string type_of(const std::string& person_id) = 0;
  /// A `<param key=… value=…/>` of a vType, or nullopt when the type has no such param.
  [[nodiscard]] virtual std::optional<std::string> type_parameter(const std::string& type_id,
                                                                  const std::string& key) = 0;
  /// Where each person of `ids` (those read_persons() just gave, standing at `positions_m`) is predicted to
  /// be `horizon_s` [s] ahead, from what the source knows of their plans, into `predicted_m` (2 x n, the
  /// order of `ids`). Returns false and writes nothing when the source has no plans (fixed users), the
  /// default; the caller then predicts from velocities (velocity_predictor.h). The SUMO sources walk the
  /// rest of each person's current walk along its lanes' shapes at the person's present speed
  /// (walk_path.h): a person that arrives within T stays at its arrival position, and a person in a
  /// stage that is not a walk (waiting, riding) is predicted where it is. Called only when
  /// control.anticipation_s > 0: it costs a SUMO call per person and step, and reads each walk once.
  virtual bool predict_persons(double /*horizon_s*/, const std::vector<std::string>& /*ids*/,
                               const Eigen::Matrix2Xd& /*positions_m*/, Eigen::Matrix2Xd& /*predicted_m*/) {
    return false;
  }

  /// e.g. "SUMO 1.15.0".
  [[nodiscard]] virtual std::string version() const = 0;

  /// The live view that shows this source's persons (open_sumo_gui: sumo-gui draws the swarm over
  /// them), or nullptr, the default: a source only yields persons. The view lives as long as the source.
  [[nodiscard]] virtual LiveView* live_view() { return nullptr; }
};

/// libsumo's version, e.g. "SUMO v1_15_0+0000-…" or "SUMO 1.15.0"; no simulation needs to be open.
[[nodiscard]] std::string libsumo_version();

/// One line each on the SUMO warnings that loading libsumo printed and that are known to be harmless here
/// (SUMO 1.15's "ignore-accidents is deprecated"): such a warning is not passed on to stderr, and its note
/// is returned once by the next call, for the command line to print (or not, with --quiet). Every other
/// SUMO message reaches stderr as SUMO wrote it.
[[nodiscard]] std::vector<std::string> take_sumo_notes();

/// Loads `launch.config` in this process's libsumo. Throws SumoError (with SUMO's message) when SUMO
/// refuses the configuration, and std::logic_error when a libsumo simulation is already open here.
/// The simulation closes when the returned object is destroyed.
std::unique_ptr<PersonSource> open_libsumo(const SumoLaunch& launch);

/// Starts `gui.program` (sumo-gui) on `launch` (the same options open_libsumo gives libsumo, plus
/// `--start --quit-on-end`, a free `--remote-port`, a view settings file, `--delay`) and attaches to it
/// through libtraci: its live_view() draws the swarm (LiveView::show). Before that it loads `launch` once in this
/// process's libsumo, because sumo-gui answers a configuration it refuses with a dialog and waits: so a
/// refused configuration throws the same SumoError as open_libsumo.
/// Throws SumoError when there is no X display (DISPLAY unset, its X server silent for 2 s, or sumo-gui
/// cannot open it: the message says how to get one, `xvfb-run -a`), when sumo-gui cannot be started, exits or does not accept the
/// connection within `gui.startup_timeout_s`; std::invalid_argument for a bad `gui`; std::logic_error
/// while another libtraci connection is open here. Later, a sumo-gui that dies or whose window is
/// closed makes the next call throw SumoError saying so. sumo-gui quits when the object is destroyed.
std::unique_ptr<PersonSource> open_sumo_gui(const SumoLaunch& launch, const GuiOptions& gui);

/// What open_sumo_gui checks before it starts anything: `gui`'s values (a screenshot needs an image
/// extension and an existing folder or `gui.out_dir`, which the run creates) and the X display. Throws as open_sumo_gui does.
void check_sumo_gui(const GuiOptions& gui);

}  // namespace cosim
