#include "uav/flocking_terms.h"

#include "uav/spatial_grid.h"

#include <algorithm>
#include <cmath>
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
  // N_i from a spatial grid of the alive UAVs (spatial_grid.h): the candidates in the cells around q_i,
  // sorted by index so that f_i and g_i sum their terms in the same order as a scan of every UAV.
  SpatialGrid grid;
  build_uav_grid(grid, s, std::max(lattice_range_m, 1.0), [](int) { return true; });
  std::vector<int> near;
  for (int i = 0; i < m; ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    near.clear();
    grid.for_each_near(s.positions_m(0, i), s.positions_m(1, i), lattice_range_m,
                       [&](int slot) { near.push_back(grid.ids()[static_cast<std::size_t>(slot)]); });
    std::sort(near.begin(), near.end());
    for (int j : near) {
      if (j == i) continue;
      const Eigen::Vector2d z = s.positions_m.col(j) - s.positions_m.col(i);
      if (z.squaredNorm() >= range_sq) continue;  // N_i: neighbours within r
      const double z_sigma = sigma_norm(z, eps);
      const Eigen::Vector2d n_ij = sigma_gradient(z, eps);
      // ρ_h(‖z‖_σ / r_α), once for φ_α's weight (phi_alpha's own product) and for g's a_ij: its cosine
      // was a tenth of the paper reading's step at 300 UAVs.
      const double a_ij = bump(z_sigma / r_sigma, control.bump_h);
      double weight = a_ij * phi(z_sigma - d_sigma, control.a, control.b);
      weight += ramp[static_cast<std::size_t>(own_load ? i : j)];
      f += weight * n_ij;
      const double distance = std::sqrt(z.squaredNorm());
      if (control.separation_barrier_mps2 > 0.0 && distance < fleet.min_separation_m) {
        // Exactly coincident UAVs have no direction between them: split them along x by index, which
        // keeps the pair's forces equal and opposite.
        const Eigen::Vector2d unit = distance > 1e-9 ? Eigen::Vector2d(z / distance) : Eigen::Vector2d(j > i ? 1.0 : -1.0, 0.0);
        const double excess = fleet.min_separation_m / std::max(distance, 1e-3) - 1.0;
        f -= control.separation_barrier_mps2 * excess * unit;
      }
      g += a_ij * (s.velocities_mps.col(j) - s.velocities_mps.col(i));
    }
    out.lattice.col(i) = f;
    out.consensus.col(i) = g;
  }
}

}  // namespace uav
