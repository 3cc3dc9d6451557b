#pragma once
/// @file velocity_predictor.h
/// The predictor every person source has (control.anticipation_predictor = "velocity", and the fallback
/// of "plan" for sources without plans: fixed users from a CSV file): each user's recent velocity,
/// extrapolated in a straight line T ahead.
///
/// The velocity is the users' displacement between crowd updates, smoothed over `smoothing_s` (an
/// exponential average with weight 1 − exp(−Δt/τ) on each new difference), because SUMO's striping model
/// moves a walker sideways from step to step while it dodges others: a raw difference over one 0.1 s
/// step would swing the prediction by metres at T = 10 s. A user seen for the first time has velocity 0
/// (it is predicted to stay); users are followed by their stable ids (uav::Users::ids).

#include "uav/types.h"

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>

namespace cosim {

class VelocityPredictor {
 public:
  /// `smoothing_s`: τ of the velocity's exponential average [s], > 0. Throws std::invalid_argument.
  explicit VelocityPredictor(double smoothing_s = 1.0);

  /// Takes the users' positions at `time_s` [s] (later than the last update's; an update at the same
  /// time changes nothing) and writes where each is predicted `horizon_s` [s] ahead into `predicted_m`
  /// (2 x n, resized). Users absent from this update are forgotten.
  void update(const uav::Users& users, double time_s, double horizon_s, Eigen::Matrix2Xd& predicted_m);

  /// The smoothed velocity of the user with stable id `id` [m/s] (zero when unknown).
  [[nodiscard]] Eigen::Vector2d velocity_mps(std::uint64_t id) const;

 private:
  struct Track {
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
    double time_s = 0.0;
    long seen = 0;
  };
  double smoothing_s_;
  long update_ = 0;
  std::unordered_map<std::uint64_t, Track> tracks_;
};

}  // namespace cosim
