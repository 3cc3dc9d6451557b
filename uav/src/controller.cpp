#include "uav/controller.h"

#include "check.h"
#include "parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace uav {

ControlMode parse_control_mode(std::string_view text) {
  if (text == "qos") return ControlMode::qos;
  if (text == "flocking") return ControlMode::flocking;
  if (text == "static") return ControlMode::static_;
  if (text == "kmeans") return ControlMode::kmeans;
  throw std::invalid_argument("control.mode = \"" + std::string(text) +
                              "\": must be \"qos\", \"flocking\", \"static\" or \"kmeans\"");
}

const char* to_string(ControlMode mode) {
  switch (mode) {
    case ControlMode::qos: return "qos";
    case ControlMode::flocking: return "flocking";
    case ControlMode::static_: return "static";
    case ControlMode::kmeans: return "kmeans";
  }
  return "?";
}

Reading parse_reading(std::string_view text) {
  if (text == "paper") return Reading::paper;
  if (text == "robust") return Reading::robust;
  throw std::invalid_argument("control.reading = \"" + std::string(text) +
                              "\": must be \"paper\" (the printed equations) or \"robust\" (the project's departures)");
}

const char* to_string(Reading reading) { return reading == Reading::paper ? "paper" : "robust"; }

OverCapacityReading parse_over_capacity_reading(std::string_view text) {
  if (text == "equation") return OverCapacityReading::own_equation;
  if (text == "text") return OverCapacityReading::neighbour_text;
  throw std::invalid_argument("control.over_capacity_reading = \"" + std::string(text) +
                              "\": must be \"equation\" (the printed |M_i|) or \"text\" (approach an over-capacity neighbour)");
}

const char* to_string(OverCapacityReading reading) {
  return reading == OverCapacityReading::neighbour_text ? "text" : "equation";
}

UserTermWeighting parse_user_term_weighting(std::string_view text) {
  if (text == "sum") return UserTermWeighting::sum;
  if (text == "mean") return UserTermWeighting::mean;
  throw std::invalid_argument("control.user_terms = \"" + std::string(text) + "\": must be \"sum\" or \"mean\"");
}

const char* to_string(UserTermWeighting weighting) {
  return weighting == UserTermWeighting::mean ? "mean" : "sum";
}

UserGradient parse_user_gradient(std::string_view text) {
  if (text == "sigma_epsilon") return UserGradient::sigma_epsilon;
  if (text == "sigma1") return UserGradient::sigma1;
  throw std::invalid_argument("control.user_gradient = \"" + std::string(text) + "\": must be \"sigma_epsilon\" or \"sigma1\"");
}

const char* to_string(UserGradient gradient) {
  return gradient == UserGradient::sigma1 ? "sigma1" : "sigma_epsilon";
}

AttractionWeight parse_attraction_weight(std::string_view text) {
  if (text == "qos") return AttractionWeight::qos;
  if (text == "constant") return AttractionWeight::constant;
  throw std::invalid_argument("control.attraction = \"" + std::string(text) +
                              "\": must be \"qos\" (c2·α_0(C/(βρ))·φ(ρ − C), the paper) or \"constant\" (c2)");
}

const char* to_string(AttractionWeight weight) { return weight == AttractionWeight::qos ? "qos" : "constant"; }

RepulsionWeight parse_repulsion_weight(std::string_view text) {
  if (text == "deficit") return RepulsionWeight::deficit;
  if (text == "constant") return RepulsionWeight::constant;
  throw std::invalid_argument("control.repulsion = \"" + std::string(text) +
                              "\": must be \"deficit\" (c1·((ρ − C)/ρ)^+, the paper) or \"constant\" (c1)");
}

const char* to_string(RepulsionWeight weight) { return weight == RepulsionWeight::deficit ? "deficit" : "constant"; }

RepulsionSet parse_repulsion_set(std::string_view text) {
  if (text == "unconnected") return RepulsionSet::unconnected_in_range;
  if (text == "co_channel") return RepulsionSet::co_channel;
  throw std::invalid_argument("control.repulsion_set = \"" + std::string(text) +
                              "\": must be \"unconnected\" (every user in range not connected to the UAV, the paper) "
                              "or \"co_channel\" (users served by another UAV on its channel)");
}

const char* to_string(RepulsionSet set) { return set == RepulsionSet::co_channel ? "co_channel" : "unconnected"; }

void ControlParams::validate() const {
  using namespace detail;
  check_range("control.epsilon", epsilon, 0.0, 1.0, true);
  check_positive("control.a", a);
  check_positive("control.b", b);
  if (a > b) fail_param("control.a", a, "must be <= control.b = " + std::to_string(b) + " (φ must be repulsive below d)");
  check_range("control.bump_h", bump_h, 0.0, 0.999999, true);
  check_range("control.c1", c1, 0.0, 1e6);
  check_range("control.c2_regular", c2_regular, 0.0, 1e6);
  check_range("control.c2_premium_factor", c2_premium_factor, 0.0, 1e6);
  check_range("control.beta", beta, 1.0, 1e6);
  check_range("control.velocity_damping_per_s", velocity_damping_per_s, 0.0, 1e6);
  check_range("control.gamma_velocity_gain_per_s", gamma_velocity_gain_per_s, 0.0, 1e6);
  check_range("control.separation_barrier_mps2", separation_barrier_mps2, 0.0, 1e6);
  check_range("control.lattice_range_m", lattice_range_m, 0.0, 1e5);
  check_range("control.seek_speed_mps", seek_speed_mps, 0.0, 200.0);
  check_range("control.seek_gain_per_s", seek_gain_per_s, 0.0, 100.0, true);
  check_range("control.replan_interval_s", replan_interval_s, 0.0, 1e6, true);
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

double attraction_factor(double rate_mbps, double target_mbps, const ControlParams& control) {
  return bump(rate_mbps / (control.beta * target_mbps), 0.0) * phi(target_mbps - rate_mbps, control.a, control.b);
}

double repulsion_deficit(double rate_mbps, double target_mbps) {
  return std::max((target_mbps - rate_mbps) / target_mbps, 0.0);
}

namespace {

// f_i and g_i over UAV pairs; the over-capacity weight is applied only when `with_over_capacity`.
void lattice_and_consensus(const ControlInputs& in, const FleetParams& fleet, const ControlParams& control,
                           bool with_over_capacity, ControlTerms& out) {
  const SwarmState& s = in.state;
  const int m = s.size();
  const double eps = control.epsilon;
  // The lattice's interaction range: the communication range r as in the paper, unless set apart.
  const double lattice_range_m = control.lattice_range_m > 0.0 ? control.lattice_range_m : fleet.comm_range_m;
  const double r_sigma = sigma_norm(lattice_range_m, eps);
  const double d_sigma = sigma_norm(fleet.min_separation_m, eps);
  const double range_sq = lattice_range_m * lattice_range_m;
  // o(e) per UAV, from its own |M| (the equation) or read off the neighbour (the text).
  std::vector<double> ramp(static_cast<std::size_t>(m), 0.0);
  if (with_over_capacity)
    for (int i = 0; i < m; ++i)
      ramp[static_cast<std::size_t>(i)] =
          over_capacity_ramp(in.association.candidates[static_cast<std::size_t>(i)], fleet.capacity, control);
  const bool own_load = control.over_capacity == OverCapacityReading::own_equation;
  for (int i = 0; i < m; ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int j = 0; j < m; ++j) {
      if (j == i || !s.alive[static_cast<std::size_t>(j)]) continue;
      const Eigen::Vector2d z = s.positions_m.col(j) - s.positions_m.col(i);
      if (z.squaredNorm() >= range_sq) continue;  // N_i: neighbours within r
      const double z_sigma = sigma_norm(z, eps);
      const Eigen::Vector2d n_ij = sigma_gradient(z, eps);
      double weight = phi_alpha(z_sigma, d_sigma, r_sigma, control);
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
      g += bump(z_sigma / r_sigma, control.bump_h) * (s.velocities_mps.col(j) - s.velocities_mps.col(i));
    }
    out.lattice.col(i) = f;
    out.consensus.col(i) = g;
  }
}

// The nearest user that `uav` could serve (premium users on any channel, regular ones on channel 0 only)
// and that nobody serves, or -1.
int nearest_unserved_user(const ControlInputs& in, int uav) {
  const Eigen::Vector2d q = in.state.positions_m.col(uav);
  const bool private_channel = in.state.channels[static_cast<std::size_t>(uav)] != 0;
  int best_user = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < in.users.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (in.association.serving_uav[u] >= 0) continue;
    if (private_channel && in.users.classes[u] != UserClass::premium) continue;
    const double d2 = (in.users.positions_m.col(k) - q).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_user = k;
    }
  }
  return best_user;
}

void qos_incentive(const ControlInputs& in, const FleetParams& fleet, const ControlParams& control, int threads,
                   ControlTerms& out) {
  const SwarmState& s = in.state;
  const Users& users = in.users;
  const int m = s.size();
  const int n = users.size();
  const double range_sq = fleet.comm_range_m * fleet.comm_range_m - fleet.altitude_m * fleet.altitude_m;
  const double c2_premium = control.c2_regular * control.c2_premium_factor;
  const double eps = control.user_gradient == UserGradient::sigma1 ? 1.0 : control.epsilon;  // σ1 = σ_ε at ε = 1
  const bool co_channel = control.repulsion_set == RepulsionSet::co_channel;

  // Alive UAVs, all of them and grouped by channel (a held-back user pushes only the UAVs on its serving
  // channel with the co_channel set), and the alive UAVs with spare capacity, for unserved users to pull.
  std::vector<int> alive;
  std::vector<std::vector<int>> on_channel;
  std::vector<int> spare;
  for (int i = 0; i < m; ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    alive.push_back(i);
    const auto c = static_cast<std::size_t>(s.channels[static_cast<std::size_t>(i)]);
    if (on_channel.size() <= c) on_channel.resize(c + 1);
    on_channel[c].push_back(i);
    if (in.association.served[static_cast<std::size_t>(i)] < fleet.capacity) spare.push_back(i);
  }

  // Per-chunk partial sums, combined in chunk order below (parallel.h: thread-count independent).
  struct Partial {
    Eigen::Matrix2Xd pull;
    std::vector<int> count;
  };
  std::vector<Partial> partials(static_cast<std::size_t>(detail::chunk_count(n)));
  detail::for_each_chunk(n, threads, [&](int chunk, int begin, int end) {
    Partial& p = partials[static_cast<std::size_t>(chunk)];
    p.pull = Eigen::Matrix2Xd::Zero(2, m);
    p.count.assign(static_cast<std::size_t>(m), 0);
    for (int k = begin; k < end; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const Eigen::Vector2d x = users.positions_m.col(k);
      const bool premium = users.classes[u] == UserClass::premium;
      const double rate_mbps = in.qos.rate_mbps[u];
      const double target_mbps = users.target_rate_mbps[u];
      const int serving = in.association.serving_uav[u];
      // A_i: the users i serves (and, with attract_unserved, the unserved ones whose nearest eligible
      // UAV with room is i).
      int attractor = serving;
      if (attractor < 0 && control.attract_unserved) {
        double best = std::numeric_limits<double>::infinity();
        for (int i : spare) {
          if (!premium && s.channels[static_cast<std::size_t>(i)] != 0) continue;
          const double d2 = (s.positions_m.col(i) - x).squaredNorm();
          if (d2 < best) {
            best = d2;
            attractor = i;
          }
        }
      }
      if (attractor >= 0) {
        const double c2 = premium ? c2_premium : control.c2_regular;
        const double weight =
            control.attraction == AttractionWeight::qos ? c2 * attraction_factor(rate_mbps, target_mbps, control) : c2;
        p.pull.col(attractor) += weight * sigma_gradient(x - s.positions_m.col(attractor), eps);
        ++p.count[static_cast<std::size_t>(attractor)];
      }
      // R_i: a user below target pushes away the UAVs within range that are not connected to it (the
      // paper), or only those on its serving UAV's channel, whose interference holds it back (co_channel).
      if (in.qos.satisfied[u]) continue;
      const double weight =
          control.repulsion == RepulsionWeight::deficit ? control.c1 * repulsion_deficit(rate_mbps, target_mbps) : control.c1;
      if (!(weight > 0.0)) continue;
      if (co_channel && serving < 0) continue;
      const std::vector<int>& pushed =
          co_channel ? on_channel[static_cast<std::size_t>(s.channels[static_cast<std::size_t>(serving)])] : alive;
      for (int i : pushed) {
        if (i == serving || i == attractor) continue;
        const Eigen::Vector2d z = x - s.positions_m.col(i);
        if (z.squaredNorm() > range_sq) continue;
        p.pull.col(i) -= weight * sigma_gradient(z, eps);
        ++p.count[static_cast<std::size_t>(i)];
      }
    }
  });
  Eigen::Matrix2Xd pull = Eigen::Matrix2Xd::Zero(2, m);
  std::vector<int> count(static_cast<std::size_t>(m), 0);
  for (const Partial& p : partials) {
    pull += p.pull;
    for (int i = 0; i < m; ++i) count[static_cast<std::size_t>(i)] += p.count[static_cast<std::size_t>(i)];
  }
  for (int i : alive) {
    const auto u = static_cast<std::size_t>(i);
    double w = 1.0;
    if (control.user_terms == UserTermWeighting::mean) w = count[u] > 0 ? 1.0 / count[u] : 0.0;
    out.incentive.col(i) = w * pull.col(i) - control.velocity_damping_per_s * s.velocities_mps.col(i);
  }

  // Seek (our addition): a UAV that serves nobody takes up a velocity toward the nearest user it could
  // serve and nobody does, at up to seek_speed_mps, slowing within about d of it. The paper's sums run
  // over users within range only, so without this a swarm that starts away from its crowd never finds it.
  if (control.seek_speed_mps <= 0.0) return;
  const double slow_m = fleet.min_separation_m;
  for (int i : alive) {
    if (in.association.served[static_cast<std::size_t>(i)] > 0) continue;
    const int target = nearest_unserved_user(in, i);
    if (target < 0) continue;
    const Eigen::Vector2d z = users.positions_m.col(target) - s.positions_m.col(i);
    const Eigen::Vector2d desired_mps = control.seek_speed_mps * z / std::sqrt(z.squaredNorm() + slow_m * slow_m);
    out.incentive.col(i) = control.seek_gain_per_s * (desired_mps - s.velocities_mps.col(i));
    out.seeking[static_cast<std::size_t>(i)] = 1;
  }
}

// Olfati-Saber's γ-agent: navigation to the users' centroid moving at the crowd's velocity.
void flocking_navigation(const ControlInputs& in, const ControlParams& control, ControlTerms& out) {
  const SwarmState& s = in.state;
  if (in.users.size() == 0) {
    for (int i = 0; i < s.size(); ++i)
      if (s.alive[static_cast<std::size_t>(i)])
        out.incentive.col(i) = -control.gamma_velocity_gain_per_s * s.velocities_mps.col(i);
    return;
  }
  const Eigen::Vector2d centroid = in.users.positions_m.rowwise().mean();
  for (int i = 0; i < s.size(); ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    const Eigen::Vector2d z = s.positions_m.col(i) - centroid;
    out.incentive.col(i) = -control.c1 * z / std::sqrt(1.0 + z.squaredNorm()) -
                           control.gamma_velocity_gain_per_s * (s.velocities_mps.col(i) - in.crowd_velocity_mps);
  }
}

// The kmeans reference's flight: toward the planned target at the speed from which the UAV can still
// brake (sqrt(a·d), a margin of 2 on the stopping distance v²/2a), slowing linearly (1/s) within the
// last few metres; the integrator's limits apply as in every mode.
void kmeans_navigation(const ControlInputs& in, ControlTerms& out) {
  const SwarmState& s = in.state;
  const double v_max = in.dynamics.max_speed_mps, a_max = in.dynamics.max_accel_mps2;
  constexpr double gain_per_s = 2.0;
  for (int i = 0; i < s.size(); ++i) {
    if (!s.alive[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector2d desired_mps = Eigen::Vector2d::Zero();
    if (in.targets_m != nullptr) {
      const Eigen::Vector2d z = in.targets_m->col(i) - s.positions_m.col(i);
      const double d = z.norm();
      if (d > 1e-9) desired_mps = z / d * std::min({v_max, std::sqrt(a_max * d), d * 1.0});
    }
    out.incentive.col(i) = gain_per_s * (desired_mps - s.velocities_mps.col(i));
  }
}

}  // namespace

void compute_controls(const ControlInputs& in, const FleetParams& fleet, const ControlParams& control,
                      ControlTerms& out, int threads) {
  const int m = in.state.size();
  out.lattice.setZero(2, m);
  out.consensus.setZero(2, m);
  out.incentive.setZero(2, m);
  out.total.setZero(2, m);
  out.seeking.assign(static_cast<std::size_t>(m), 0);
  switch (control.mode) {
    case ControlMode::static_:
      return;
    case ControlMode::flocking:
      lattice_and_consensus(in, fleet, control, /*with_over_capacity=*/false, out);
      flocking_navigation(in, control, out);
      break;
    case ControlMode::kmeans:
      kmeans_navigation(in, out);
      break;
    case ControlMode::qos:
      lattice_and_consensus(in, fleet, control, /*with_over_capacity=*/true, out);
      qos_incentive(in, fleet, control, threads, out);
      break;
  }
  out.total = out.lattice + out.consensus + out.incentive;
}

}  // namespace uav
