#pragma once
/// @file controllers/qos.h
/// The paper's QoS controller (`[control] mode = "qos"`): u_i = f_i + g_i + h_i with the lattice and
/// consensus of flocking_terms.h and the QoS incentive, as printed:
///   h_i = Σ_{m∈A_i} c2(χ_m)·α_0(C_m/(β ρ_m))·φ(ρ_m − C_m)·σ_ε(q_m − q_i)  (attraction to connected users)
///       + Σ_{m∈R_i} c1·((ρ_m − C_m)/ρ_m)^+·σ_ε(q_i − q_m)                 (repulsion from users i does not serve)
/// with A_i the users connected to i, R_i the users below target within range of i and not connected to
/// it, rates C and targets ρ in Mbps. The attraction is strongest for a user far below target, zero at
/// C = ρ, slightly repulsive between ρ and βρ and zero beyond βρ: a UAV lets go of users it serves well.
/// Channels: Algorithm 1 (channels.h), composed in by the registration (channel_switching.h).
///
/// Every departure from that form is a named field of QosParams (or of the shared ControlParams), off in
/// the paper's reading (Reading::paper, the default of every field) and set by Reading::robust
/// (apply_reading in swarm.h); docs/model.md gives each one's formula, reason and measured effect:
///   attraction = constant            c2(χ_m) instead of c2·α_0·φ
///   repulsion = constant             c1 for any user below target instead of c1·deficit
///   repulsion_set = co_channel       R_i: only users served by another UAV on i's channel (those i's
///                                    interference holds back), not every unconnected user in range
///   over_capacity = neighbour_text   o(e_j): approach a neighbour j that is over capacity (the text)
///   user_terms = mean                h_i's user sums divided by |A_i| + |R_i|
///   user_gradient = sigma1           s(z) = σ1(z) = z/sqrt(1 + ‖z‖²) instead of σ_ε (bounded by 1)
///   attract_unserved                 A_i also holds unserved users whose nearest eligible UAV with spare
///                                    capacity is i
///   velocity_damping_per_s           −k_d·p_i added to h_i
///   seek_speed_mps                   a UAV that serves nobody flies toward the nearest unserved user it
///                                    could serve: h_i = k_seek·(v_des − p_i), |v_des| ≤ seek speed
/// and, shared with flocking: control.separation_barrier_mps2, control.lattice_range_m.

#include "uav/control_params.h"
#include "uav/controller.h"
#include "uav/flocking_terms.h"

#include <string_view>

namespace uav {

/// The direction-and-magnitude function s(z) of the user terms of h_i.
enum class UserGradient { sigma_epsilon, sigma1 };
UserGradient parse_user_gradient(std::string_view text);  ///< "sigma_epsilon" | "sigma1"
const char* to_string(UserGradient gradient);

/// How the user sums of h_i are weighted.
enum class UserTermWeighting { sum, mean };
UserTermWeighting parse_user_term_weighting(std::string_view text);  ///< "sum" | "mean"
const char* to_string(UserTermWeighting weighting);

/// The coefficient of a connected user's attraction.
enum class AttractionWeight { qos, constant };
AttractionWeight parse_attraction_weight(std::string_view text);  ///< "qos" | "constant"
const char* to_string(AttractionWeight weight);

/// The coefficient of an unconnected user's repulsion.
enum class RepulsionWeight { deficit, constant };
RepulsionWeight parse_repulsion_weight(std::string_view text);  ///< "deficit" | "constant"
const char* to_string(RepulsionWeight weight);

/// Which users below target push a UAV away.
enum class RepulsionSet { unconnected_in_range, co_channel };
RepulsionSet parse_repulsion_set(std::string_view text);  ///< "unconnected" | "co_channel"
const char* to_string(RepulsionSet set);

/// The QoS controller's own parameters (flat keys of [control]). Defaults: Table 1 and the paper's
/// printed equations. Every field: unit, valid range.
struct QosParams {
  double c2_regular = 4.0;         ///< Attraction gain c2 of a regular user [m/s²], ≥ 0.
  double c2_premium_factor = 1.5;  ///< c2(premium) = factor · c2(regular) [-], ≥ 0.
  double beta = 1.5;               ///< β of α_0(C/(βρ)): beyond βρ a user no longer attracts [-], ≥ 1.
  AttractionWeight attraction = AttractionWeight::qos;        ///< Coefficient of A_i's terms.
  RepulsionWeight repulsion = RepulsionWeight::deficit;       ///< Coefficient of R_i's terms.
  RepulsionSet repulsion_set = RepulsionSet::unconnected_in_range;  ///< Who is in R_i.
  OverCapacityReading over_capacity = OverCapacityReading::own_equation;  ///< Whose load o() reads.
  UserTermWeighting user_terms = UserTermWeighting::sum;      ///< Weights of h_i's user sums.
  UserGradient user_gradient = UserGradient::sigma_epsilon;   ///< s(z) of h_i's user terms.
  bool attract_unserved = false;   ///< Unserved users also pull their nearest eligible UAV with spare capacity.
  double velocity_damping_per_s = 0.0;  ///< k_d [1/s], ≥ 0; 0 = none (the paper).
  double seek_speed_mps = 0.0;    ///< Speed at which an idle UAV seeks unserved users [m/s], [0, 200];
                                  ///< 0 = off (the paper has no term for users out of range).
  double seek_gain_per_s = 1.0;   ///< k_seek, how fast an idle UAV takes up its seek velocity [1/s], (0, 100].

  /// Throws std::invalid_argument naming the field ("control.<field>").
  void validate() const;
};

/// The paper's attraction factor α_0(C/(βρ))·φ(ρ − C) of a connected user, which c2 multiplies [m/s²]:
/// φ(ρ) at C = 0, 0 at C = ρ, negative on (ρ, βρ), 0 from βρ on. Rate and target in Mbps.
[[nodiscard]] double attraction_factor(double rate_mbps, double target_mbps, double beta, const ControlParams& control);
/// The paper's repulsion weight ((ρ − C)/ρ)^+ of an unconnected user [-], in [0, 1].
[[nodiscard]] double repulsion_deficit(double rate_mbps, double target_mbps);

/// u = f + g + h of the paper (channels: wrap it with ChannelSwitchingController). Keeps no memory
/// between steps.
class QosController : public Controller {
 public:
  QosController(const ControlParams& control, const QosParams& qos) : control_(control), qos_(qos) {}
  void control(const ControlView& view, ControlTerms& out) override;

 private:
  void incentive(const ControlView& view, ControlTerms& out) const;
  ControlParams control_;
  QosParams qos_;
};

}  // namespace uav
