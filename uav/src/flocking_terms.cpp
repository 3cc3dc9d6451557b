#include "uav/flocking_terms.h"

#include "uav/spatial_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace uav {

OverCapacityReading parse_over_capacity_reading(std::string_view text) {
  if (text == "equation") return OverCapacityReading::own_equation;
  if (text == "text") return OverCapacityReading::neighbour_text;
  throw std::invalid_argument("control.over_capacity_reading = \"" + std::string(text) +
                              "\": must be \"equation\" (the printed |M_i|) or \"text\" (approach an over-capacity neighbour)");
}

const char* to_string(OverCapacityReading reading) {
  return reading == OverCapacityReading::neighbour_text ? "text" : "equation";
}

double sigma_norm(const Eigen::Vector2d& z, double epsilon) {
  return (std::sqrt(1.0 + epsilon * z.squaredNorm()) - 1.0) / epsilon;
}

double sigma_norm(double value, double epsilon) {
  return (std::sqrt(1.0 + epsilon * value * value) - 1.0) / epsilon;
}

Eigen::Vector2d sigma_gradient(const Eigen::Vector2d& z, double epsilon) {
  return z / std::sqrt(1.0 + epsilon * z.squaredNorm());
}

double bump(double z, double h) {
  if (z < 0.0) return 0.0;
  if (z < h) return 1.0;
  if (z <= 1.0) return 0.5 * (1.0 + std::cos(std::numbers::pi * (z - h) / (1.0 - h)));
  return 0.0;
}

double phi(double z, double a, double b) {
  const double c = std::abs(a - b) / std::sqrt(4.0 * a * b);
  const double shifted = z + c;
  return 0.5 * ((a + b) * shifted / std::sqrt(1.0 + shifted * shifted) + (a - b));
}

double phi_alpha(double z_sigma, double d_sigma, double r_sigma, const ControlParams& control) {
  return bump(z_sigma / r_sigma, control.bump_h) * phi(z_sigma - d_sigma, control.a, control.b);
}

double over_capacity_ramp(int candidates, int capacity, const ControlParams& control) {
  const int excess = std::max(candidates - capacity, 0);
  if (excess == 0) return 0.0;
  const double ratio = sigma_norm(static_cast<double>(excess), control.epsilon) /
                       sigma_norm(static_cast<double>(capacity), control.epsilon);
  return control.a * (1.0 - bump(ratio, 0.0));
}

void lattice_and_consensus(const ControlView& view, const ControlParams& control, const LatticeOptions& options,
                           ControlTerms& out) {
  const SwarmState& s = view.state;
  const FleetParams& fleet = view.fleet;
  const int m = s.size();
  const double eps = control.epsilon;
  // The lattice's interaction range: the communication range r as in the paper, unless set apart.
  const double lattice_range_m = options.range_m > 0.0            ? options.range_m
                                 : control.lattice_range_m > 0.0 ? control.lattice_range_m
                                                                 : fleet.comm_range_m;
  const double r_sigma = sigma_norm(lattice_range_m, eps);
  const double d_sigma = sigma_norm(fleet.min_separation_m, eps);
  const double range_sq = lattice_range_m * lattice_range_m;
  // o(e) per UAV, from its own |M| (the equation) or read off the neighbour (the text).
  std::vector<double> ramp(static_cast<std::size_t>(m), 0.0);
  if (options.over_capacity)
    for (int i = 0; i < m; ++i)
      ramp[static_cast<std::size_t>(i)] =
          over_capacity_ramp(view.association.candidates[static_cast<std::size_t>(i)], fleet.capacity, control);
  const bool own_load = options.over_capacity_reading == OverCapacityReading::own_equation;
  // N_i from a spatial grid of the alive UAVs (spatial_grid.h). Each pair is evaluated once, by its
  // lower-index UAV i, for both: its terms are odd in z = q_j − q_i (q_i − q_j = −(q_j − q_i) exactly,
  // so ‖z‖_σ, ρ_h and φ are the same bits both ways and n_ji = −n_ij), and so the square roots, divisions
  // and the bump's cosine are paid once per pair. The order of each UAV's sums is a scan of every UAV's:
  // the UAVs take their turn in increasing index, so j receives the terms of its lower neighbours (from
  // their turns, in increasing index) before its own turn adds those of its higher ones, in increasing
  // index: the same bits as evaluating every ordered pair. The higher neighbours of i are marked from the
  // grid's cells, then read off in index order (sorting each UAV's few hundred candidates cost more than
  // the terms themselves; the marks span at most m flags per UAV).
  SpatialGrid grid;
  build_uav_grid(grid, s, std::max(lattice_range_m, 1.0), [](int) { return true; });
  Eigen::Matrix2Xd f = Eigen::Matrix2Xd::Zero(2, m);
  Eigen::Matrix2Xd g = Eigen::Matrix2Xd::Zero(2, m);
  std::vector<std::uint8_t> near(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < m; ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    int highest = -1;
    grid.for_each_near(s.positions_m(0, i), s.positions_m(1, i), lattice_range_m, [&](int slot) {
      const int j = grid.ids()[static_cast<std::size_t>(slot)];
      if (j <= i) return;
      near[static_cast<std::size_t>(j)] = 1;
      highest = std::max(highest, j);
    });
    for (int j = i + 1; j <= highest; ++j) {
      if (!near[static_cast<std::size_t>(j)]) continue;
      near[static_cast<std::size_t>(j)] = 0;
      const Eigen::Vector2d z = s.positions_m.col(j) - s.positions_m.col(i);
      if (z.squaredNorm() >= range_sq) continue;  // N_i: neighbours within r
      const double z_sigma = sigma_norm(z, eps);
      const Eigen::Vector2d n_ij = sigma_gradient(z, eps);
      const Eigen::Vector2d n_ji = -n_ij;
      // ρ_h(‖z‖_σ / r_α), for φ_α (phi_alpha's own product) and for the consensus weight a_ij.
      const double a_ij = bump(z_sigma / r_sigma, control.bump_h);
      const double phi_ij = a_ij * phi(z_sigma - d_sigma, control.a, control.b);
      f.col(i) += (phi_ij + ramp[static_cast<std::size_t>(own_load ? i : j)]) * n_ij;
      f.col(j) += (phi_ij + ramp[static_cast<std::size_t>(own_load ? j : i)]) * n_ji;
      const double distance = std::sqrt(z.squaredNorm());
      if (control.separation_barrier_mps2 > 0.0 && distance < fleet.min_separation_m) {
        // Exactly coincident UAVs have no direction between them: split them along x by index, which
        // keeps the pair's forces equal and opposite.
        const bool apart = distance > 1e-9;
        const Eigen::Vector2d unit_ij = apart ? Eigen::Vector2d(z / distance) : Eigen::Vector2d(1.0, 0.0);
        const Eigen::Vector2d unit_ji = apart ? Eigen::Vector2d(-unit_ij) : Eigen::Vector2d(-1.0, 0.0);
        const double excess = fleet.min_separation_m / std::max(distance, 1e-3) - 1.0;
        f.col(i) -= control.separation_barrier_mps2 * excess * unit_ij;
        f.col(j) -= control.separation_barrier_mps2 * excess * unit_ji;
      }
      g.col(i) += a_ij * (s.velocities_mps.col(j) - s.velocities_mps.col(i));
      g.col(j) += a_ij * (s.velocities_mps.col(i) - s.velocities_mps.col(j));
    }
  }
  for (int i = 0; i < m; ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    out.lattice.col(i) = f.col(i);
    out.consensus.col(i) = g.col(i);
  }
}

}  // namespace uav
