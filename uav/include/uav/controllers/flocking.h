#pragma once
/// @file controllers/flocking.h
/// The paper's baseline (`[control] mode = "flocking"`): Olfati-Saber's flocking with a γ-agent,
/// u_i = f_i + g_i + γ_i, the lattice and consensus of flocking_terms.h (no over-capacity ramp) and
/// navigation to the users' centroid moving at the crowd's velocity:
///   γ_i = −c_γ·σ1(q_i − q_c) − k_γ·(p_i − p_c)
/// with q_c the users' centroid and p_c its velocity, estimated from the centroid's motion between
/// crowd updates (the controller's own memory). No QoS term; `mode = "flocking_switching"` adds
/// Algorithm 1's channel switching (ChannelSwitchingController around this one).
///
/// The paper compares against a flocking that "can gather around the centroid of the three users and
/// maintain the minimum distance with each other": Olfati-Saber's α-lattice, whose interaction range is
/// r_α = κ·d with κ = 1.2, and whose γ-agent is weak beside the lattice. With the qos controller's
/// range (r_α = the communication range, 3 d here) every UAV pulls on every other, and with the γ gain
/// at the qos repulsion's c1 = 6 m/s² the acceleration limit saturates and erases the lattice's
/// repulsion: the baseline stacked its UAVs (minimum separation 0.004 m on a parade). So the baseline
/// has its own γ gain and lattice ratio (docs/model.md, "The flocking baseline").

#include "uav/control_params.h"
#include "uav/controller.h"

#include <Eigen/Core>

#include <optional>

namespace uav {

/// Flocking's own parameters (flat keys of [control]). Every field: unit, valid range.
struct FlockingParams {
  double gamma_velocity_gain_per_s = 1.0;  ///< k_γ, velocity gain of the γ-navigation [1/s], [0, 1e6].
  double gamma_position_gain_mps2 = 1.5;   ///< c_γ, position gain of the γ-navigation [m/s²], [0, 1e6]
                                           ///< (the terminal speed toward the centroid is c_γ/k_γ).
  double lattice_ratio = 1.2;              ///< κ: the lattice range r_α = κ·d when control.lattice_range_m is 0
                                           ///< [-], (1, 1e3]; Olfati-Saber's 1.2.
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
