#pragma once
/// @file types.h
/// Plain data shared by every stage of the swarm: user classes and the per-step user snapshot.
/// Frames: every position is in one Cartesian ground frame in metres (the co-simulation uses SUMO's
/// network coordinates); x east, y north, z up. Users stand at z = 0; UAVs fly at a fixed altitude.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace uav {

/// A user's quality-of-service class. Premium users may use any channel and weigh more in the controller.
enum class UserClass : std::uint8_t { regular = 0, premium = 1 };

/// Returns "regular" or "premium".
const char* to_string(UserClass user_class);

/// The ground users as the swarm sees them in one step: dense indices 0..n-1, no ids.
/// The co-simulation maps its own (SUMO) ids to these indices at its boundary.
struct Users {
  Eigen::Matrix2Xd positions_m;          ///< 2 x n horizontal positions [m], ground frame, z = 0.
  std::vector<UserClass> classes;        ///< n classes.
  std::vector<double> target_rate_mbps;  ///< n target rates [Mbps], > 0.
  /// n identities that stay with a user from step to step while indices shift as users come and go
  /// (what per-user memory, Algorithm 1's mean rate, is keyed on). Empty: the index is the identity.
  std::vector<std::uint64_t> ids;
  /// 2 x n positions [m] where each user is predicted to be `prediction_horizon_s` after it stood at
  /// positions_m (control.anticipation_s; the co-simulation fills it from the person source's plans or
  /// the users' velocities). Empty: no prediction (anticipation off, the paper).
  Eigen::Matrix2Xd predicted_positions_m;
  double prediction_horizon_s = 0.0;  ///< T of predicted_positions_m [s], ≥ 0; 0 when there is none.

  /// Number of users n.
  [[nodiscard]] int size() const { return static_cast<int>(positions_m.cols()); }
  /// Where a controller's user terms look: predicted_positions_m when there is a prediction, else
  /// positions_m. Association and rates always use positions_m (a user is served where it is).
  [[nodiscard]] const Eigen::Matrix2Xd& anticipated_positions_m() const {
    return predicted_positions_m.cols() == positions_m.cols() && positions_m.cols() > 0 ? predicted_positions_m
                                                                                         : positions_m;
  }
};

}  // namespace uav
