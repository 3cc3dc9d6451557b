#pragma once
/// @file live_view.h
/// A live view of the co-simulation (`uavcosim run … --gui`: the swarm drawn in a running sumo-gui): what
/// it is asked to show, how it is started, and the interface the co-simulation loop draws through.
/// The view is not the source of persons: a PersonSource yields persons, and the one source that also
/// shows them (open_sumo_gui, person_source.h) hands out its LiveView (PersonSource::live_view); every
/// other source has none, and the loop then publishes no views.
/// Nothing here feeds back into the co-simulation: a run with a live view writes the same CSVs.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cosim {

/// The swarm at one recorded time, as a live view draws it (a copy: the view never reads the swarm).
struct SwarmView {
  double time_s = 0.0;               ///< SUMO time of the recorded step these positions belong to [s].
  double coverage_radius_m = 0.0;    ///< Horizontal reach of a UAV, sqrt(comm_range² − altitude²) [m]; 0: none.
  Eigen::Matrix2Xd uav_positions_m;  ///< 2 x m UAV positions [m], network frame.
  std::vector<int> channels;         ///< m channels.
  std::vector<std::uint8_t> alive;   ///< m flags: 1 alive, 0 failed.
  /// Served premium users, only when the view asked for them (ViewRequest::premium_links): the serving
  /// UAV of each and its position [m].
  std::vector<int> link_uavs;
  Eigen::Matrix2Xd link_users_m;
};

/// What a live view wants of the co-simulation's swarm side.
struct ViewRequest {
  bool swarm = false;          ///< Hand it a SwarmView after every recorded step (LiveView::show).
  bool premium_links = false;  ///< Fill SwarmView::link_uavs / link_users_m.
};

/// How to start a live view in sumo-gui (`--gui`, `--screenshot`, `--gui-delay`, `--gui-links`).
struct GuiOptions {
  /// Saved at the end, framed on the swarm and the crowd; empty: none. The format follows the extension
  /// (sumo-gui's: .png, .jpg, .gif, .bmp, …). Written under a `.partial` name and renamed when complete.
  std::filesystem::path screenshot;
  /// The run's output folder, which the run creates: a screenshot may go into it (or any existing folder)
  /// although it does not exist yet when the options are checked (`--screenshot out/live/view.png --out out/live`).
  std::filesystem::path out_dir;
  double delay_ms = 0.0;  ///< sumo-gui's `--delay`: wall milliseconds per simulated second, >= 0 (1000: real time).
  bool links = false;     ///< Draw a line from each served premium user to its UAV.
  /// The program started (found on PATH); the environment variable UAVCOSIM_SUMO_GUI overrides it
  /// (tests use a wrapper that kills sumo-gui mid-run).
  std::string program = "sumo-gui";
  double startup_timeout_s = 30.0;  ///< How long sumo-gui may take to accept the connection [s].
};

/// What a live view did, for summary.json's `gui` key.
struct ViewRecord {
  std::string program;          ///< e.g. "sumo-gui".
  double delay_ms = 0.0;
  bool links = false;
  std::string screenshot;       ///< The file asked for, "" for none.
  bool screenshot_written = false;
  std::string screenshot_error;  ///< Why it was not written, "" when it was (or none was asked for).
};

/// What the co-simulation loop draws through (cosim.h documents when each is called). The loop calls it
/// from the thread that calls SUMO, and only ever hands it copies of the swarm: a view cannot change a
/// run's outputs.
class LiveView {
 public:
  virtual ~LiveView() = default;
  LiveView() = default;
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  /// What the view wants of the swarm side.
  [[nodiscard]] virtual ViewRequest view_request() const = 0;
  /// Draws `view` (the swarm at a recorded time) over SUMO's persons; it appears with the next step.
  virtual void show(const SwarmView& view) = 0;
  /// Once, after the last step: draws `view` (the last recorded one) and saves the screenshot asked for.
  /// May step SUMO further (sumo-gui writes a screenshot after the next step): read the source's time_s()
  /// first. A screenshot that could not be written is reported by view_record(), not thrown.
  virtual void finish_view(const SwarmView& view) = 0;
  /// What the view did (summary.json `gui`).
  [[nodiscard]] virtual ViewRecord view_record() const = 0;
};

}  // namespace cosim
