#include "uav/controllers/qos.h"

#include "../check.h"
#include "../parallel.h"
#include "repulsion_candidates.h"
#include "uav/spatial_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace uav {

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

void QosParams::validate() const {
  using namespace detail;
  check_range("control.c2_regular", c2_regular, 0.0, 1e6);
  check_range("control.c2_premium_factor", c2_premium_factor, 0.0, 1e6);
  check_range("control.beta", beta, 1.0, 1e6);
  check_range("control.velocity_damping_per_s", velocity_damping_per_s, 0.0, 1e6);
  check_range("control.seek_speed_mps", seek_speed_mps, 0.0, 200.0);
  check_range("control.seek_gain_per_s", seek_gain_per_s, 0.0, 100.0, true);
}

double attraction_factor(double rate_mbps, double target_mbps, double beta, const ControlParams& control) {
  return bump(rate_mbps / (beta * target_mbps), 0.0) * phi(target_mbps - rate_mbps, control.a, control.b);
}

double repulsion_deficit(double rate_mbps, double target_mbps) {
  return std::max((target_mbps - rate_mbps) / target_mbps, 0.0);
}

namespace {

// The unserved users in two spatial grids: every one (for UAVs on channel 0), and the premium ones (for
// UAVs on a private channel, which only premium users may use).
struct UnservedUsers {
  SpatialGrid any, premium;
  // At the users' anticipated positions (Users::anticipated_positions_m): a seeking UAV flies to where
  // its user will be.
  UnservedUsers(const ControlView& in, double cell_m) {
    const Eigen::Matrix2Xd& at = in.users.anticipated_positions_m();
    std::vector<int> ids, premium_ids;
    std::vector<double> xs, ys, premium_xs, premium_ys;
    for (int k = 0; k < in.users.size(); ++k) {
      const auto u = static_cast<std::size_t>(k);
      if (in.association.serving_uav[u] >= 0) continue;
      ids.push_back(k);
      xs.push_back(at(0, k));
      ys.push_back(at(1, k));
      if (in.users.classes[u] != UserClass::premium) continue;
      premium_ids.push_back(k);
      premium_xs.push_back(at(0, k));
      premium_ys.push_back(at(1, k));
    }
    any.build(xs, ys, ids, cell_m);
    premium.build(premium_xs, premium_ys, premium_ids, cell_m);
  }
};

// The nearest user that `uav` could serve (premium users on any channel, regular ones on channel 0 only)
// and that nobody serves, or -1: least squared distance, ties to the lower user index (as a scan of
// every user in index order gives).
int nearest_unserved_user(const ControlView& in, const UnservedUsers& unserved, int uav) {
  const bool private_channel = in.state.channels[static_cast<std::size_t>(uav)] != 0;
  const SpatialGrid& grid = private_channel ? unserved.premium : unserved.any;
  double best = 0.0;
  const int slot = grid.nearest(in.state.positions_m(0, uav), in.state.positions_m(1, uav), [](int) { return true; }, best);
  return slot < 0 ? -1 : grid.ids()[static_cast<std::size_t>(slot)];
}

}  // namespace

void QosController::incentive(const ControlView& in, ControlTerms& out) const {
  const FleetParams& fleet = in.fleet;
  const ControlParams& control = control_;
  const QosParams& qos = qos_;
  const int threads = in.threads;
  const SwarmState& s = in.state;
  const Users& users = in.users;
  // The user terms are evaluated where each user will be (control.anticipation_s; its present position
  // when there is no prediction); who serves whom and the rates stay those of the present.
  const Eigen::Matrix2Xd& user_at_m = users.anticipated_positions_m();
  const int m = s.size();
  const int n = users.size();
  const double range_sq = fleet.comm_range_m * fleet.comm_range_m - fleet.altitude_m * fleet.altitude_m;
  const double c2_premium = qos.c2_regular * qos.c2_premium_factor;
  const double eps = qos.user_gradient == UserGradient::sigma1 ? 1.0 : control.epsilon;  // σ1 = σ_ε at ε = 1
  const bool co_channel = qos.repulsion_set == RepulsionSet::co_channel;

  // Alive UAVs in a spatial grid (spatial_grid.h): a held-back user pushes only the UAVs within range
  // (with the co_channel set, only those on its serving channel), found in the cells around it; and the
  // alive UAVs with spare capacity in another, for unserved users to pull.
  const double range_m = std::sqrt(std::max(range_sq, 0.0));
  const double cell_m = std::max(range_m, 1.0);
  SpatialGrid alive_grid, spare_grid;
  build_uav_grid(alive_grid, s, cell_m, [](int) { return true; });
  build_uav_grid(spare_grid, s, cell_m,
                 [&](int i) { return in.association.served[static_cast<std::size_t>(i)] < fleet.capacity; });
  std::vector<int> alive;
  for (int i = 0; i < m; ++i)
    if (s.alive[static_cast<std::size_t>(i)]) alive.push_back(i);

  // R_i: a user below target pushes away the UAVs within range that are not connected to it (the
  // paper), or only those on its serving UAV's channel, whose interference holds it back (co_channel).
  const auto repulsion_weight = [&](std::size_t u) {
    return qos.repulsion == RepulsionWeight::deficit
               ? control.c1 * repulsion_deficit(in.qos.rate_mbps[u], users.target_rate_mbps[u])
               : control.c1;
  };
  std::vector<std::uint8_t> pushes(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) {
    const auto u = static_cast<std::size_t>(k);
    pushes[u] = !in.qos.satisfied[u] && repulsion_weight(u) > 0.0 && !(co_channel && in.association.serving_uav[u] < 0);
  }
  // Who may be pushed, once per bin of pushing users (repulsion_candidates.h: the same sets and bits).
  // With the co-channel set, each pushing user pushes its serving UAV's channel only: its list holds that
  // channel's UAVs, and the terms below test it.
  std::vector<int> pushed_channel_of;
  if (co_channel) {
    pushed_channel_of.assign(static_cast<std::size_t>(n), -1);
    for (int k = 0; k < n; ++k) {
      const int serving = in.association.serving_uav[static_cast<std::size_t>(k)];
      if (pushes[static_cast<std::size_t>(k)] && serving >= 0)
        pushed_channel_of[static_cast<std::size_t>(k)] = s.channels[static_cast<std::size_t>(serving)];
    }
  }
  detail::RepulsionCandidates candidates;
  candidates.build(user_at_m, pushes, pushed_channel_of, alive_grid, s, range_m, threads);

  // Per-chunk partial sums, combined in chunk order below (parallel.h: thread-count independent). In a
  // chunk, a UAV's column sums its attraction terms in user order, then the repulsion's sums of the
  // chunk's lists, each summed in user order, lists in the order the chunk's users first reach them:
  // the same order for any thread count.
  struct Partial {
    Eigen::Matrix2Xd pull;
    std::vector<int> count;
  };
  std::vector<Partial> partials(static_cast<std::size_t>(detail::chunk_count(n)));
  detail::for_each_chunk(n, threads, [&](int chunk, int begin, int end) {
    Partial& p = partials[static_cast<std::size_t>(chunk)];
    p.pull = Eigen::Matrix2Xd::Zero(2, m);
    p.count.assign(static_cast<std::size_t>(m), 0);
    // The repulsion's sums per candidate of each list the chunk reaches, in blocks (first reach order).
    std::vector<int> block_of_list(static_cast<std::size_t>(candidates.lists()), -1);
    std::vector<int> reached;               // lists, in first-reach order
    std::vector<std::size_t> block_start;   // each one's block in the sums
    std::vector<double> sum_x, sum_y, sum_count;
    const std::size_t at_most = std::min(candidates.entries(), static_cast<std::size_t>(end - begin) * candidates.longest());
    reached.reserve(static_cast<std::size_t>(std::min(candidates.lists(), end - begin)));
    block_start.reserve(reached.capacity());
    sum_x.reserve(at_most);
    sum_y.reserve(at_most);
    sum_count.reserve(at_most);
    for (int k = begin; k < end; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const Eigen::Vector2d x = user_at_m.col(k);
      const bool premium = users.classes[u] == UserClass::premium;
      const double rate_mbps = in.qos.rate_mbps[u];
      const double target_mbps = users.target_rate_mbps[u];
      const int serving = in.association.serving_uav[u];
      // A_i: the users i serves (and, with attract_unserved, the unserved ones whose nearest eligible
      // UAV with room is i).
      int attractor = serving;
      if (attractor < 0 && qos.attract_unserved) {
        // The nearest spare UAV of an eligible channel, ties to the lower index.
        double best = 0.0;
        const int slot = spare_grid.nearest(
            x.x(), x.y(),
            [&](int a) { return premium || s.channels[static_cast<std::size_t>(spare_grid.ids()[static_cast<std::size_t>(a)])] == 0; },
            best);
        if (slot >= 0) attractor = spare_grid.ids()[static_cast<std::size_t>(slot)];
      }
      if (attractor >= 0) {
        const double c2 = premium ? c2_premium : qos.c2_regular;
        const double weight =
            qos.attraction == AttractionWeight::qos ? c2 * attraction_factor(rate_mbps, target_mbps, qos.beta, control) : c2;
        p.pull.col(attractor) += weight * sigma_gradient(x - s.positions_m.col(attractor), eps);
        ++p.count[static_cast<std::size_t>(attractor)];
      }
      if (!pushes[u]) continue;
      const double weight = repulsion_weight(u);
      const int pushed_channel = co_channel ? pushed_channel_of[u] : -1;  // the serving UAV's channel
      const int l = candidates.list_of(k);
      const detail::CandidateList& list = candidates.list(l);
      int& block = block_of_list[static_cast<std::size_t>(l)];
      if (block < 0) {
        block = static_cast<int>(reached.size());
        reached.push_back(l);
        block_start.push_back(sum_x.size());
        sum_x.resize(sum_x.size() + list.id.size(), 0.0);
        sum_y.resize(sum_y.size() + list.id.size(), 0.0);
        sum_count.resize(sum_count.size() + list.id.size(), 0.0);
      }
      // Every candidate's term where it is in the set, vectorised (repulsion_candidates.h).
      const std::size_t at = block_start[static_cast<std::size_t>(block)];
      detail::repulsion_accumulate(list, x.x(), x.y(), eps, weight, serving, attractor, pushed_channel, range_sq,
                                   sum_x.data() + at, sum_y.data() + at, sum_count.data() + at);
    }
    // Each list's sums into the columns of its UAVs; a candidate no user of the chunk pushed adds nothing.
    for (std::size_t b = 0; b < reached.size(); ++b) {
      const detail::CandidateList& list = candidates.list(reached[b]);
      const std::size_t at = block_start[b];
      for (std::size_t c = 0; c < list.id.size(); ++c) {
        if (sum_count[at + c] == 0.0) continue;
        const int i = list.id[c];
        p.pull(0, i) += sum_x[at + c];
        p.pull(1, i) += sum_y[at + c];
        p.count[static_cast<std::size_t>(i)] += static_cast<int>(sum_count[at + c]);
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
    if (qos.user_terms == UserTermWeighting::mean) w = count[u] > 0 ? 1.0 / count[u] : 0.0;
    out.incentive.col(i) = w * pull.col(i) - qos.velocity_damping_per_s * s.velocities_mps.col(i);
  }

  // Seek (our addition): a UAV that serves nobody takes up a velocity toward the nearest user it could
  // serve and nobody does, at up to seek_speed_mps, slowing within about d of it. The paper's sums run
  // over users within range only, so without this a swarm that starts away from its crowd never finds it.
  if (qos.seek_speed_mps <= 0.0) return;
  const double slow_m = fleet.min_separation_m;
  std::optional<UnservedUsers> unserved;
  for (int i : alive) {
    if (in.association.served[static_cast<std::size_t>(i)] > 0) continue;
    if (!unserved) unserved.emplace(in, cell_m);
    const int target = nearest_unserved_user(in, *unserved, i);
    if (target < 0) continue;
    const Eigen::Vector2d z = user_at_m.col(target) - s.positions_m.col(i);
    const Eigen::Vector2d desired_mps = qos.seek_speed_mps * z / std::sqrt(z.squaredNorm() + slow_m * slow_m);
    out.incentive.col(i) = qos.seek_gain_per_s * (desired_mps - s.velocities_mps.col(i));
    out.seeking[static_cast<std::size_t>(i)] = 1;
  }
}

void QosController::control(const ControlView& view, ControlTerms& out) {
  lattice_and_consensus(view, control_, {/*over_capacity=*/true, qos_.over_capacity}, out);
  incentive(view, out);
  out.total = out.lattice + out.consensus + out.incentive;
}

}  // namespace uav
