#pragma once
/// @file controller.h
/// The control input u_i = f_i + g_i + h_i of every UAV, computed from one frozen state.
///
/// Olfati-Saber flocking primitives (ε, a, b, h = 0.2) and the paper's QoS incentive, as printed:
///   ‖z‖_σ = (sqrt(1 + ε‖z‖²) − 1)/ε,  ∇‖z‖_σ = σ_ε(z) = z / sqrt(1 + ε‖z‖²)
///   α_h(z) = 1 on [0, h), ½[1 + cos(π(z − h)/(1 − h))] on [h, 1], 0 beyond  (bump; α_0 has no plateau)
///   φ(z) = ½[(a + b)·σ1(z + c) + (a − b)], σ1(z) = z/sqrt(1 + z²), c = |a − b|/sqrt(4ab)
///   Φ(z) = α_h(z/‖r‖_σ)·φ(z − ‖d‖_σ)
///   o(e) = a·(1 − α_0(‖e‖_σ/‖N^max‖_σ)),  e = (|M| − N^max)^+          (over-capacity ramp)
///   f_i = Σ_{j∈N_i} [Φ(‖q_j − q_i‖_σ) + o(e_i)]·σ_ε(q_j − q_i)            (e_j with the text's reading)
///   g_i = Σ_{j∈N_i} α_h(‖q_j − q_i‖_σ/‖r‖_σ)·(p_j − p_i)                   (velocity consensus)
///   h_i = Σ_{m∈A_i} c2(χ_m)·α_0(C_m/(β ρ_m))·φ(ρ_m − C_m)·σ_ε(q_m − q_i)  (attraction to connected users)
///       + Σ_{m∈R_i} c1·((ρ_m − C_m)/ρ_m)^+·σ_ε(q_i − q_m)                 (repulsion from users i does not serve)
/// with A_i the users connected to i, R_i the users below target within range of i and not connected to
/// it, rates C and targets ρ in Mbps. The attraction is strongest for a user far below target, zero at
/// C = ρ, slightly repulsive between ρ and βρ and zero beyond βρ: a UAV lets go of users it serves well.
///
/// Every departure from that form is a named field below, off in the paper's reading (Reading::paper,
/// the default of every field) and set by Reading::robust (apply_reading in swarm.h); docs/model.md gives
/// each one's reason and measured effect:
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
///   separation_barrier_mps2          −k_s Σ_{‖q_j − q_i‖ < d}(d/‖q_j − q_i‖ − 1)·(unit vector to j)
///   lattice_range_m                  the lattice's range apart from the communication range
///   seek_speed_mps                   a UAV that serves nobody flies toward the nearest unserved user it
///                                    could serve: h_i = k_seek·(v_des − p_i), |v_des| ≤ seek speed
/// `flocking` mode: f (no over-capacity) + g + γ-navigation to the users' centroid. `static`: u = 0.
/// `kmeans` mode (the centralised reference of placement.h): each UAV flies to its planned target,
/// u_i = k·(v_des − p_i) with v_des toward the target at min(v_max, sqrt(a_max·d), d/1 s); no f, g, h.

#include "uav/association.h"
#include "uav/dynamics.h"
#include "uav/rates.h"
#include "uav/state.h"
#include "uav/types.h"

#include <Eigen/Core>

#include <string_view>

namespace uav {

/// How the swarm moves.
enum class ControlMode { qos, flocking, static_, kmeans };
/// Parses "qos" | "flocking" | "static" | "kmeans"; throws std::invalid_argument otherwise.
ControlMode parse_control_mode(std::string_view text);
const char* to_string(ControlMode mode);

/// A named set of the model's choices: the paper as printed, or the project's recommended departures.
enum class Reading { paper, robust };
Reading parse_reading(std::string_view text);  ///< "paper" | "robust"
const char* to_string(Reading reading);

/// Whose load switches the over-capacity ramp on.
enum class OverCapacityReading { own_equation, neighbour_text };
OverCapacityReading parse_over_capacity_reading(std::string_view text);  ///< "equation" | "text"
const char* to_string(OverCapacityReading reading);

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

/// Controller parameters. Defaults: Table 1 and the paper's printed equations (Reading::paper).
/// Every field: unit, valid range.
struct ControlParams {
  ControlMode mode = ControlMode::qos;  ///< qos (the paper) | flocking (its baseline) | static | kmeans
                                        ///< (the centralised reference, placement.h).
  Reading reading = Reading::paper;     ///< The preset the fields below started from (recorded; see
                                        ///< apply_reading in swarm.h). Changing it alone changes nothing.
  double epsilon = 0.1;            ///< ε of the σ-norm [1/m], (0, 1].
  double a = 5.0;                  ///< a of φ, also the over-capacity ramp's gain [m/s²], > 0, a ≤ b.
  double b = 5.0;                  ///< b of φ [m/s²], ≥ a.
  double bump_h = 0.2;             ///< h of the bump α_h of Φ and g_i [-], (0, 1).
  double c1 = 6.0;                 ///< Repulsion gain of R_i (qos) / γ position gain (flocking) [m/s²], ≥ 0.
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
  double velocity_damping_per_s = 0.0;   ///< k_d of qos mode [1/s], ≥ 0; 0 = none (the paper).
  double gamma_velocity_gain_per_s = 1.0;  ///< Velocity gain of flocking mode's γ-navigation [1/s], ≥ 0.
  double separation_barrier_mps2 = 0.0;  ///< k_s [m/s²], ≥ 0; 0 = none (the paper's lattice alone).
  double lattice_range_m = 0.0;          ///< r of N_i, α_h and g_i [m], [0, 1e5]; 0 = the communication
                                         ///< range (the paper). Olfati-Saber's lattices use ≈ 1.2·d.
  double seek_speed_mps = 0.0;    ///< Speed at which an idle UAV seeks unserved users [m/s], [0, 200];
                                  ///< 0 = off (the paper has no term for users out of range).
  double seek_gain_per_s = 1.0;   ///< k_seek, how fast an idle UAV takes up its seek velocity [1/s], (0, 100].
  double replan_interval_s = 10.0;  ///< kmeans mode: time between re-plans [s], (0, 1e6]; a failure
                                    ///< re-plans at once.

  /// Throws std::invalid_argument naming the field ("control.<field>").
  void validate() const;
};

/// σ-norm ‖z‖_σ [m-like].
[[nodiscard]] double sigma_norm(const Eigen::Vector2d& z, double epsilon);
/// σ-norm of a scalar (a distance, or a count of users in the over-capacity ramp).
[[nodiscard]] double sigma_norm(double value, double epsilon);
/// σ_ε(z) = ∇‖z‖_σ = z / sqrt(1 + ε‖z‖²).
[[nodiscard]] Eigen::Vector2d sigma_gradient(const Eigen::Vector2d& z, double epsilon);
/// Bump α_h(z); h = 0 gives α_0(z) = ½[1 + cos(πz)] on [0, 1].
[[nodiscard]] double bump(double z, double h);
/// φ(z) of Olfati-Saber with a, b.
[[nodiscard]] double phi(double z, double a, double b);
/// Φ(z) = α_h(z/‖r‖_σ)·φ(z − ‖d‖_σ), z a σ-norm.
[[nodiscard]] double phi_alpha(double z_sigma, double d_sigma, double r_sigma, const ControlParams& control);
/// The over-capacity ramp o(e) = a·(1 − α_0(‖e‖_σ/‖N^max‖_σ)) for `candidates` = |M| [m/s²]:
/// 0 within capacity, rising smoothly to a at N^max excess users and staying there.
[[nodiscard]] double over_capacity_ramp(int candidates, int capacity, const ControlParams& control);
/// The paper's attraction factor α_0(C/(βρ))·φ(ρ − C) of a connected user, which c2 multiplies [m/s²]:
/// φ(ρ) at C = 0, 0 at C = ρ, negative on (ρ, βρ), 0 from βρ on. Rate and target in Mbps.
[[nodiscard]] double attraction_factor(double rate_mbps, double target_mbps, const ControlParams& control);
/// The paper's repulsion weight ((ρ − C)/ρ)^+ of an unconnected user [-], in [0, 1].
[[nodiscard]] double repulsion_deficit(double rate_mbps, double target_mbps);

/// Inputs of one control evaluation: everything frozen at the same instant.
struct ControlInputs {
  const Users& users;
  const SwarmState& state;
  const Association& association;
  const UserQos& qos;
  Eigen::Vector2d crowd_velocity_mps = Eigen::Vector2d::Zero();  ///< γ reference velocity (flocking).
  const Eigen::Matrix2Xd* targets_m = nullptr;  ///< kmeans: 2 x m planned targets [m]; null: hold still.
  DynamicsParams dynamics{};                    ///< kmeans: the limits its flight plans with.
};

/// The three terms per UAV, kept apart for tests and diagnostics (2 x m each, [m/s²]).
struct ControlTerms {
  Eigen::Matrix2Xd lattice;     ///< f_i
  Eigen::Matrix2Xd consensus;   ///< g_i
  Eigen::Matrix2Xd incentive;   ///< h_i (qos; the seek term for idle UAVs) or the γ-navigation term (flocking)
  Eigen::Matrix2Xd total;       ///< u_i = f_i + g_i + h_i; 0 for failed UAVs
  std::vector<std::uint8_t> seeking;  ///< m flags: 1 where h_i is the seek term this step
};

/// Computes every UAV's control input from the frozen inputs.
/// `threads`: worker threads (0: one per core); the result does not depend on it.
void compute_controls(const ControlInputs& in, const FleetParams& fleet, const ControlParams& control,
                      ControlTerms& out, int threads = 1);

}  // namespace uav
