#pragma once
/// @file controllers/flocking.h
/// The paper's baseline (`[control] mode = "flocking"`): Olfati-Saber's flocking with a γ-agent,
/// u_i = f_i + g_i + γ_i, the lattice and consensus of flocking_terms.h (no over-capacity ramp) and
/// navigation to the users' centroid moving at the crowd's velocity:
///   γ_i = −c1·σ1(q_i − q_c) − k_γ·(p_i − p_c)
/// with q_c the users' centroid and p_c its velocity, estimated from the centroid's motion between
/// crowd updates (the controller's own memory). No QoS term, no channel switching.

#include "uav/control_params.h"
#include "uav/controller.h"

#include <Eigen/Core>

#include <optional>

namespace uav {

/// Flocking's own parameters (flat keys of [control]). Every field: unit, valid range.
struct FlockingParams {
  double gamma_velocity_gain_per_s = 1.0;  ///< k_γ, velocity gain of the γ-navigation [1/s], [0, 1e6].
  /// Throws std::invalid_argument naming the field ("control.<field>").
  void validate() const;
};

class FlockingController : public Controller {
 public:
  FlockingController(const ControlParams& control, const FlockingParams& flocking)
      : control_(control), flocking_(flocking) {}
  void control(const ControlView& view, ControlTerms& out) override;
  /// The crowd velocity p_c of the last control() [m/s].
  [[nodiscard]] const Eigen::Vector2d& crowd_velocity_mps() const { return crowd_velocity_mps_; }

 private:
  void update_crowd_velocity(const ControlView& view);
  ControlParams control_;
  FlockingParams flocking_;
  std::optional<Eigen::Vector2d> last_centroid_m_;
  double last_centroid_time_s_ = 0.0;  // users_time_s of last_centroid_m_
  Eigen::Vector2d crowd_velocity_mps_ = Eigen::Vector2d::Zero();
};

}  // namespace uav
