#pragma once
/// @file flocking_terms.h
/// Olfati-Saber's flocking primitives and the two UAV–UAV terms built from them, shared by every
/// controller that keeps an α-lattice (qos, flocking; a user's controller may use them too):
///
///   ‖z‖_σ = (sqrt(1 + ε‖z‖²) − 1)/ε,  ∇‖z‖_σ = σ_ε(z) = z / sqrt(1 + ε‖z‖²)
///   α_h(z) = 1 on [0, h), ½[1 + cos(π(z − h)/(1 − h))] on [h, 1], 0 beyond  (bump; α_0 has no plateau)
///   φ(z) = ½[(a + b)·σ1(z + c) + (a − b)], σ1(z) = z/sqrt(1 + z²), c = |a − b|/sqrt(4ab)
///   Φ(z) = α_h(z/‖r‖_σ)·φ(z − ‖d‖_σ)
///   o(e) = a·(1 − α_0(‖e‖_σ/‖N^max‖_σ)),  e = (|M| − N^max)^+          (over-capacity ramp)
///   f_i = Σ_{j∈N_i} [Φ(‖q_j − q_i‖_σ) + o(e_i)]·σ_ε(q_j − q_i)            (e_j with the text's reading)
///   g_i = Σ_{j∈N_i} α_h(‖q_j − q_i‖_σ/‖r‖_σ)·(p_j − p_i)                   (velocity consensus)
/// with N_i the alive UAVs within the lattice range r (the communication range unless
/// control.lattice_range_m sets it apart). With control.separation_barrier_mps2 = k_s > 0 (our
/// departure), f_i also holds −k_s Σ_{‖q_j − q_i‖ < d}(d/‖q_j − q_i‖ − 1)·(unit vector to j).

#include "uav/control_params.h"
#include "uav/controller.h"

#include <Eigen/Core>

#include <string_view>

namespace uav {

/// Whose load switches the over-capacity ramp on.
enum class OverCapacityReading { own_equation, neighbour_text };
OverCapacityReading parse_over_capacity_reading(std::string_view text);  ///< "equation" | "text"
const char* to_string(OverCapacityReading reading);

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

/// Whether and how f_i holds the over-capacity ramp.
struct LatticeOptions {
  bool over_capacity = false;  ///< Add o(e) (qos); flocking has none.
  OverCapacityReading over_capacity_reading = OverCapacityReading::own_equation;
  double range_m = 0.0;  ///< The lattice range r [m] when > 0, over control.lattice_range_m and the
                         ///< communication range (flocking's κ·d); 0 = from those.
};

/// Writes f_i into out.lattice and g_i into out.consensus for every alive UAV of `view`.
void lattice_and_consensus(const ControlView& view, const ControlParams& control, const LatticeOptions& options,
                           ControlTerms& out);

}  // namespace uav
