#pragma once
/// @file recorder.h
/// Writes a run's outputs (docs/outputs.md): timeseries.csv, uavs.csv, users.csv and summary.json.
///
/// Crash safety: CSVs are written as `<name>.partial` and renamed only when the run completes;
/// summary.json is removed when a run starts and written last, through a temporary file and a
/// rename, so a killed run never leaves a summary that says "complete". A failed run writes a
/// summary with "status": "failed" and the error.

#include "uav/metrics.h"
#include "uav/swarm.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace cosim {

/// What one timeseries row says about the swarm, besides the per-class QoS.
struct SwarmFigures {
  int uavs_alive = 0;
  double min_uav_separation_m = 0.0;  ///< +inf with fewer than two alive (written empty).
  bool backhaul_connected = false;
  /// uav::backhaul_span_feasible of the users at this step (summary.json only, not in timeseries.csv).
  bool backhaul_feasible = true;
};

/// Removes a summary.json an earlier run left in `out_dir` (if any): from the moment a run writes a
/// file there, that summary would claim the folder's outputs complete. Throws std::runtime_error naming
/// the file when it cannot.
void remove_stale_summary(const std::filesystem::path& out_dir);

class RunRecorder {
 public:
  /// Creates `out_dir` if needed, removes a stale summary.json, opens the .partial CSVs.
  /// Throws std::runtime_error naming the path when it cannot.
  explicit RunRecorder(std::filesystem::path out_dir);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  /// One timeseries row and the UAV rows of time `time_s`.
  void write_step(double time_s, const uav::QosMetrics& qos, const SwarmFigures& figures, const uav::SwarmState& state,
                  double altitude_m, const uav::Association& association);
  /// The user rows of time `time_s` (same positions as the step's rows).
  void write_users(double time_s, const uav::Users& users, const std::vector<std::string>& ids,
                   const uav::SwarmState& state, const uav::Association& association, const uav::UserQos& qos);

  /// Flushes and renames the CSVs, then writes `summary` (with "status": "complete") atomically.
  void complete(nlohmann::json summary);
  /// Writes a summary with "status": "failed" and `error`; the CSVs stay `.partial`.
  void fail(nlohmann::json summary, const std::string& error) noexcept;

  [[nodiscard]] const std::filesystem::path& out_dir() const { return out_dir_; }

 private:
  struct File {
    std::filesystem::path final_path;
    std::filesystem::path partial_path;
    std::FILE* handle = nullptr;
    std::string buffer;
  };
  void open(File& file, const std::string& name, const std::string& header);
  void flush(File& file, bool force);
  void close_all() noexcept;
  void write_summary(const nlohmann::json& summary);

  std::filesystem::path out_dir_;
  File timeseries_, uavs_, users_;
};

}  // namespace cosim
